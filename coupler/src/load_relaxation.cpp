#include "hydrofrac/coupler/load_relaxation.hpp"

#include <stdexcept>
#include <string>

#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::coupler {

protocol::WallLoads LoadRelaxation::apply(const protocol::WallMesh& walls, const protocol::WallLoads& loads) {
  if (loads.segments.size() != walls.segments.size())
    throw std::runtime_error("load relaxation: " + std::to_string(loads.segments.size()) + " segment loads for " +
                             std::to_string(walls.segments.size()) + " wall segments");
  std::vector<double> pressure(walls.segments.size(), 0.0);
  std::vector<char> wetted(walls.segments.size(), 0);
  std::map<std::pair<std::uint32_t, std::uint8_t>, double> next;
  for (std::size_t s = 0; s < walls.segments.size(); ++s) {
    if (!loads.segments[s].wetted) continue;
    const auto key = std::make_pair(walls.segments[s].element, walls.segments[s].side);
    const double p = loads.segments[s].pressure_pa;
    const auto it = relaxed_pa_.find(key);
    pressure[s] = it == relaxed_pa_.end() ? p : it->second + omega_ * (p - it->second);
    wetted[s] = 1;
    next[key] = pressure[s];
  }
  relaxed_pa_ = std::move(next);  // dry segments are forgotten: re-wetting starts afresh
  protocol::WallLoads out = protocol::pressure_loads(walls, pressure, wetted);
  out.topology_version = loads.topology_version;
  return out;
}

}  // namespace hydrofrac::coupler
