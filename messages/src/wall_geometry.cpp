#include "hydrofrac/messages/wall_geometry.hpp"

#include <cmath>
#include <string>

#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {

std::unordered_map<std::uint32_t, std::size_t> index_nodes(const WallMesh& mesh) {
  std::unordered_map<std::uint32_t, std::size_t> index;
  index.reserve(mesh.nodes.size());
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    if (!index.emplace(mesh.nodes[i].id, i).second)
      throw ProtocolError("wall mesh (topology version " + std::to_string(mesh.topology_version) +
                          ") lists node id " + std::to_string(mesh.nodes[i].id) + " twice");
  }
  for (std::size_t s = 0; s < mesh.segments.size(); ++s) {
    for (std::uint32_t id : {mesh.segments[s].n1, mesh.segments[s].n2}) {
      if (!index.count(id))
        throw ProtocolError("wall mesh segment " + std::to_string(s) + " names node id " + std::to_string(id) +
                            ", which is not in the node list");
    }
  }
  return index;
}

double enclosed_area(const WallMesh& mesh) {
  const auto index = index_nodes(mesh);
  double twice_area = 0;
  for (const WallSegment& s : mesh.segments) {
    const WallNode& a = mesh.nodes[index.at(s.n1)];
    const WallNode& b = mesh.nodes[index.at(s.n2)];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice_area;
}

double area_rate(const WallMesh& mesh) {
  const auto index = index_nodes(mesh);
  double rate = 0;
  for (const WallSegment& s : mesh.segments) {
    const WallNode& a = mesh.nodes[index.at(s.n1)];
    const WallNode& b = mesh.nodes[index.at(s.n2)];
    // n len = (dy, -dx); v linear along the segment, so its mean is the nodal mean.
    const double nx = b.y - a.y, ny = -(b.x - a.x);
    rate += 0.5 * ((a.vx + b.vx) * nx + (a.vy + b.vy) * ny);
  }
  return rate;
}

WallLoads pressure_loads(const WallMesh& mesh, const std::vector<double>& pressure_pa, const std::vector<char>& wetted) {
  if (pressure_pa.size() != mesh.segments.size() || wetted.size() != mesh.segments.size())
    throw ProtocolError("pressure_loads: " + std::to_string(pressure_pa.size()) + " pressures for " +
                        std::to_string(mesh.segments.size()) + " segments");
  const auto index = index_nodes(mesh);
  WallLoads loads;
  loads.topology_version = mesh.topology_version;
  loads.segments.resize(mesh.segments.size());
  loads.nodal_forces.resize(mesh.nodes.size());
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) loads.nodal_forces[i].id = mesh.nodes[i].id;
  for (std::size_t k = 0; k < mesh.segments.size(); ++k) {
    const WallSegment& s = mesh.segments[k];
    const double p = wetted[k] ? pressure_pa[k] : 0.0;
    loads.segments[k] = SegmentLoad{p, 0.0, wetted[k] != 0};
    const std::size_t ia = index.at(s.n1), ib = index.at(s.n2);
    const double fx = 0.5 * p * (mesh.nodes[ib].y - mesh.nodes[ia].y);
    const double fy = -0.5 * p * (mesh.nodes[ib].x - mesh.nodes[ia].x);
    for (std::size_t i : {ia, ib}) {
      loads.nodal_forces[i].fx += fx;
      loads.nodal_forces[i].fy += fy;
    }
  }
  return loads;
}

WallLoads uniform_pressure_loads(const WallMesh& mesh, double pressure_pa) {
  return pressure_loads(mesh, std::vector<double>(mesh.segments.size(), pressure_pa),
                        std::vector<char>(mesh.segments.size(), 1));
}

}  // namespace hydrofrac::protocol
