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


void LoadRelaxation::save(protocol::StateWriter& w, const std::string& key) const {
  std::vector<std::int64_t> keys;
  std::vector<double> values;
  for (const auto& [k, p] : relaxed_pa_) keys.insert(keys.end(), {k.first, k.second}), values.push_back(p);
  w.put_integers(key + "/keys", keys);
  w.put(key + "/pressure_pa", values);
}

void LoadRelaxation::load(const protocol::StateReader& r, const std::string& key) {
  const std::vector<std::int64_t> keys = r.integers(key + "/keys");
  const std::vector<double> values = r.doubles(key + "/pressure_pa");
  if (keys.size() != 2 * values.size())
    throw std::runtime_error("the state file '" + r.path() + "': " + key + " has " + std::to_string(values.size()) +
                             " pressures for " + std::to_string(keys.size() / 2) + " segments");
  relaxed_pa_.clear();
  for (std::size_t i = 0; i < values.size(); ++i)
    relaxed_pa_[{static_cast<std::uint32_t>(keys[2 * i]), static_cast<std::uint8_t>(keys[2 * i + 1])}] = values[i];
}

}  // namespace hydrofrac::coupler
