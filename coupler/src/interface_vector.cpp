#include "hydrofrac/coupler/interface_vector.hpp"

#include <stdexcept>
#include <string>
#include <unordered_map>

#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::coupler {

namespace {

// Segments of an interface element: 2 * element + side. Those without one (a reference
// solid's end caps) take keys above every element's, by position.
constexpr std::uint64_t kPositionalKeys = std::uint64_t{1} << 40;

std::unordered_map<std::uint64_t, std::size_t> index_of(const InterfaceLayout& layout) {
  std::unordered_map<std::uint64_t, std::size_t> at;
  at.reserve(layout.keys.size());
  for (std::size_t i = 0; i < layout.keys.size(); ++i) at.emplace(layout.keys[i], i);
  return at;
}

}  // namespace

InterfaceLayout segment_layout(const protocol::WallMesh& walls) {
  InterfaceLayout layout;
  layout.width = 2;
  layout.keys.reserve(walls.segments.size());
  for (std::size_t s = 0; s < walls.segments.size(); ++s) {
    const protocol::WallSegment& seg = walls.segments[s];
    layout.keys.push_back(seg.element == protocol::kNoElement ? kPositionalKeys + s
                                                              : 2 * std::uint64_t{seg.element} + seg.side);
  }
  return layout;
}

Eigen::VectorXd load_values(const protocol::WallLoads& loads, const protocol::WallMesh& loads_walls,
                            const InterfaceLayout& layout, std::vector<char>* wetted) {
  if (loads.segments.size() != loads_walls.segments.size())
    throw std::runtime_error("coupler: " + std::to_string(loads.segments.size()) + " segment loads for a wall mesh of " +
                             std::to_string(loads_walls.segments.size()) + " segments");
  const InterfaceLayout from = segment_layout(loads_walls);
  const auto at = index_of(layout);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(layout.size()));
  if (wetted) wetted->assign(layout.keys.size(), 0);
  for (std::size_t s = 0; s < from.keys.size(); ++s) {
    auto it = at.find(from.keys[s]);
    if (it == at.end()) continue;
    const auto i = static_cast<Eigen::Index>(2 * it->second);
    v[i] = loads.segments[s].pressure_pa;
    v[i + 1] = loads.segments[s].shear_pa;
    if (wetted) (*wetted)[it->second] = loads.segments[s].wetted;
  }
  return v;
}

protocol::WallLoads loads_from_values(const protocol::WallMesh& walls, const Eigen::VectorXd& values,
                                      const std::vector<char>& wetted) {
  const std::size_t n = walls.segments.size();
  if (static_cast<std::size_t>(values.size()) != 2 * n || wetted.size() != n)
    throw std::logic_error("loads_from_values: layout mismatch");
  std::vector<double> pressure(n);
  for (std::size_t s = 0; s < n; ++s) pressure[s] = values[static_cast<Eigen::Index>(2 * s)];
  protocol::WallLoads loads = protocol::pressure_loads(walls, pressure, wetted);
  for (std::size_t s = 0; s < n; ++s)
    if (wetted[s]) loads.segments[s].shear_pa = values[static_cast<Eigen::Index>(2 * s + 1)];
  return loads;
}

InterfaceLayout node_layout(const protocol::WallMesh& walls) {
  InterfaceLayout layout;
  layout.width = 4;
  layout.keys.reserve(walls.nodes.size());
  for (const protocol::WallNode& n : walls.nodes) layout.keys.push_back(n.id);
  return layout;
}

Eigen::VectorXd wall_values(const protocol::WallMesh& walls) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(4 * walls.nodes.size()));
  for (std::size_t i = 0; i < walls.nodes.size(); ++i) {
    const protocol::WallNode& n = walls.nodes[i];
    v.segment<4>(static_cast<Eigen::Index>(4 * i)) << n.x, n.y, n.vx, n.vy;
  }
  return v;
}

protocol::WallMesh walls_from_values(const protocol::WallMesh& walls, const Eigen::VectorXd& values) {
  if (static_cast<std::size_t>(values.size()) != 4 * walls.nodes.size())
    throw std::logic_error("walls_from_values: layout mismatch");
  protocol::WallMesh out = walls;
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(4 * i);
    out.nodes[i].x = values[k];
    out.nodes[i].y = values[k + 1];
    out.nodes[i].vx = values[k + 2];
    out.nodes[i].vy = values[k + 3];
  }
  return out;
}

Eigen::VectorXd remap(const Eigen::VectorXd& values, const InterfaceLayout& from, const InterfaceLayout& to,
                      const Eigen::VectorXd& fill) {
  if (from == to) return values;
  if (from.width != to.width || static_cast<std::size_t>(fill.size()) != to.size())
    throw std::logic_error("remap: layout mismatch");
  const auto at = index_of(from);
  Eigen::VectorXd out = fill;
  const int w = to.width;
  for (std::size_t i = 0; i < to.keys.size(); ++i)
    if (auto it = at.find(to.keys[i]); it != at.end())
      out.segment(static_cast<Eigen::Index>(w * i), w) = values.segment(static_cast<Eigen::Index>(w * it->second), w);
  return out;
}

void save_layout(protocol::StateWriter& w, const std::string& key, const InterfaceLayout& layout) {
  w.put_integers(key + "/keys", std::vector<std::int64_t>(layout.keys.begin(), layout.keys.end()));
  w.put_integer(key + "/width", layout.width);
}

InterfaceLayout load_layout(const protocol::StateReader& r, const std::string& key) {
  InterfaceLayout layout;
  for (std::int64_t k : r.integers(key + "/keys")) layout.keys.push_back(static_cast<std::uint64_t>(k));
  layout.width = static_cast<int>(r.integer(key + "/width"));
  return layout;
}

}  // namespace hydrofrac::coupler
