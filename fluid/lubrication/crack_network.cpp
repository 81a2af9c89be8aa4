#include "fluid/lubrication/crack_network.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::lubrication {

namespace {

struct Face {
  const protocol::WallNode* a;
  const protocol::WallNode* b;
  double length() const { return std::hypot(b->x - a->x, b->y - a->y); }
  // Unit normal (dy, -dx) / len: into the solid behind this face (protocol orientation).
  void normal(double& nx, double& ny) const {
    const double len = length();
    nx = (b->y - a->y) / len, ny = -(b->x - a->x) / len;
  }
};

}  // namespace

CrackNetwork build_crack_network(const protocol::WallMesh& walls) {
  const auto index = protocol::index_nodes(walls);
  CrackNetwork net;
  std::map<std::uint32_t, std::size_t> cell_of_element;
  for (std::size_t s = 0; s < walls.segments.size(); ++s) {
    const protocol::WallSegment& seg = walls.segments[s];
    if (seg.side > 1)
      throw std::runtime_error("lubrication: wall segment " + std::to_string(s) + " has side " +
                               std::to_string(seg.side) + " (an interface element's faces are sides 0 and 1)");
    auto [it, fresh] = cell_of_element.emplace(seg.element, net.cells.size());
    if (fresh) net.cells.push_back(CrackCell{seg.element});
    CrackCell& c = net.cells[it->second];
    if (c.face[seg.side] >= 0)
      throw std::runtime_error("lubrication: interface element " + std::to_string(seg.element) + " lists side " +
                               std::to_string(seg.side) + " twice (segments " + std::to_string(c.face[seg.side]) +
                               " and " + std::to_string(s) + ")");
    c.face[seg.side] = static_cast<std::int32_t>(s);
  }
  if (net.cells.empty())
    throw std::runtime_error("lubrication: the wall mesh (topology version " + std::to_string(walls.topology_version) +
                             ") has no crack: no interface element to flow in");
  if (walls.injection_points.empty())
    throw std::runtime_error("lubrication: the wall mesh has no injection point");

  auto face = [&](std::int32_t s) {
    const protocol::WallSegment& seg = walls.segments[static_cast<std::size_t>(s)];
    return Face{&walls.nodes[index.at(seg.n1)], &walls.nodes[index.at(seg.n2)]};
  };
  for (CrackCell& c : net.cells) {
    for (int side = 0; side < 2; ++side)
      if (c.face[side] < 0)
        throw std::runtime_error("lubrication: interface element " + std::to_string(c.element) + " has no side-" +
                                 std::to_string(side) + " face in the wall mesh (each element needs both faces)");
    const Face f0 = face(c.face[0]), f1 = face(c.face[1]);
    if (!(f0.length() > 0) || !(f1.length() > 0))
      throw std::runtime_error("lubrication: interface element " + std::to_string(c.element) +
                               " has a face of zero length");
    double n0x, n0y, n1x, n1y;
    f0.normal(n0x, n0y);
    f1.normal(n1x, n1y);
    const double m0x = 0.5 * (f0.a->x + f0.b->x), m0y = 0.5 * (f0.a->y + f0.b->y);
    const double m1x = 0.5 * (f1.a->x + f1.b->x), m1y = 0.5 * (f1.a->y + f1.b->y);
    const double v0x = 0.5 * (f0.a->vx + f0.b->vx), v0y = 0.5 * (f0.a->vy + f0.b->vy);
    const double v1x = 0.5 * (f1.a->vx + f1.b->vx), v1y = 0.5 * (f1.a->vy + f1.b->vy);
    // The fluid lies opposite each face's normal, so the separation along the mean direction
    // from face 0 to face 1, (n1 - n0) / 2, is the opening.
    const double dx = 0.5 * (n1x - n0x), dy = 0.5 * (n1y - n0y);
    c.opening_m = (m1x - m0x) * dx + (m1y - m0y) * dy;
    c.opening_rate_m_per_s = (v1x - v0x) * dx + (v1y - v0y) * dy;
    c.length_m = 0.5 * (f0.length() + f1.length());
    c.x = 0.5 * (m0x + m1x), c.y = 0.5 * (m0y + m1y);
    const double dn = std::hypot(dx, dy);
    if (dn > 0) c.tx = -dy / dn, c.ty = dx / dn;
    if (!std::isfinite(c.opening_m) || !std::isfinite(c.opening_rate_m_per_s))
      throw std::runtime_error("lubrication: interface element " + std::to_string(c.element) +
                               " has a non-finite opening (wall node positions or velocities are not finite)");
  }

  // Neighbours: elements that share a wall node.
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> cells_at_node;
  for (std::uint32_t i = 0; i < net.cells.size(); ++i)
    for (int side = 0; side < 2; ++side) {
      const protocol::WallSegment& seg = walls.segments[static_cast<std::size_t>(net.cells[i].face[side])];
      for (std::uint32_t n : {seg.n1, seg.n2}) {
        auto& list = cells_at_node[n];
        if (std::find(list.begin(), list.end(), i) == list.end()) list.push_back(i);
      }
    }
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& [node, list] : cells_at_node)
    for (std::size_t p = 0; p < list.size(); ++p)
      for (std::size_t q = p + 1; q < list.size(); ++q) {
        const std::uint32_t a = std::min(list[p], list[q]), b = std::max(list[p], list[q]);
        if (seen.emplace(a, b).second) {
          const double d = std::hypot(net.cells[a].x - net.cells[b].x, net.cells[a].y - net.cells[b].y);
          net.connections.push_back({a, b, std::max(d, 1e-3 * std::min(net.cells[a].length_m, net.cells[b].length_m))});
        }
      }

  // The injection cells: the source spread over the cells by the hat function of each cell's
  // length, weight max(0, 1 - d / L) at distance d from its centre, normalised — linear
  // interpolation along the crack: a point on the node between two elements gives each half, a
  // point at a centre gives that cell all. Continuous in the wall positions, so an implicit
  // iteration does not see the source jump between two equally near cells on round-off (it did
  // with "the nearest ones, within 1e-9": a discrete switch that stalled the coupling). A point
  // must lie on the crack: within the nearest element's own length of its centre.
  std::vector<std::uint32_t> sources;
  for (const protocol::Point& p : walls.injection_points) {
    double nearest = INFINITY, nearest_length = 0;
    std::uint32_t nearest_cell = 0;
    for (std::uint32_t i = 0; i < net.cells.size(); ++i) {
      const CrackCell& c = net.cells[i];
      const double d = std::hypot(c.x - p.x, c.y - p.y);
      if (d < nearest) nearest = d, nearest_length = c.length_m, nearest_cell = i;
    }
    if (nearest > nearest_length)
      throw std::runtime_error("lubrication: the injection point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                               ") m is " + std::to_string(nearest) +
                               " m from the nearest crack element: the crack does not reach it");
    std::vector<std::uint32_t> here;
    std::vector<double> weight;
    double total = 0;
    for (std::uint32_t i = 0; i < net.cells.size(); ++i) {
      const double d = std::hypot(net.cells[i].x - p.x, net.cells[i].y - p.y);
      const double w = 1.0 - d / net.cells[i].length_m;
      if (w > 0) here.push_back(i), weight.push_back(w), total += w;
    }
    if (here.empty()) here = {nearest_cell}, weight = {1.0}, total = 1.0;  // exactly one length away
    for (std::size_t k = 0; k < here.size(); ++k)
      net.cells[here[k]].source_share += weight[k] / (total * static_cast<double>(walls.injection_points.size()));
    sources.insert(sources.end(), here.begin(), here.end());
  }

  // Wetted: reachable from a source along connections.
  std::vector<std::vector<std::uint32_t>> adjacent(net.cells.size());
  for (const CrackConnection& k : net.connections) adjacent[k.a].push_back(k.b), adjacent[k.b].push_back(k.a);
  std::vector<std::uint32_t> todo = sources;
  for (std::uint32_t s : sources) net.cells[s].wetted = true;
  while (!todo.empty()) {
    const std::uint32_t i = todo.back();
    todo.pop_back();
    for (std::uint32_t j : adjacent[i])
      if (!net.cells[j].wetted) net.cells[j].wetted = true, todo.push_back(j);
  }
  return net;
}

}  // namespace hydrofrac::lubrication
