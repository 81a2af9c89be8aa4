#include "solid/reference/compliant_slot.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hydrofrac/messages/scene_table.hpp"
#include "hydrofrac/messages/state_file.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::reference {

using protocol::Bounds;

protocol::Ack CompliantSlot::configure(const protocol::Configure& request) {
  const auto scene = protocol::SceneTable::parse(request.scene, "the scene (section sent in Configure)", "solid");
  CompliantSlotParameters p;
  p.length_m = scene.number("length_m", Bounds::positive());
  p.opening_m = scene.number("opening_m", Bounds::positive());
  p.compliance_m_per_pa = scene.number("compliance_m_per_pa", Bounds::positive());
  p.relaxation = scene.number_or("relaxation", p.relaxation, {0.0, 1.0, true});
  p.wall_nodes = static_cast<std::uint32_t>(scene.integer_or("wall_nodes", p.wall_nodes, {2, 1e7}));
  p.prescribed_pressure_pa = scene.number_or("prescribed_pressure_pa", 0.0, Bounds::at_least(0.0));
  set_parameters(p);
  protocol::Ack ack;
  ack.output.wall_mesh = wall_mesh();
  ack.diagnostics.residual = 0;
  return ack;
}

double CompliantSlot::pressure_from(const protocol::InterfaceData& input) const {
  if (!input.wall_loads) return params_.prescribed_pressure_pa;
  // Length-weighted mean pressure on the two long walls (the end caps carry no compliance).
  const protocol::WallLoads& loads = *input.wall_loads;
  const std::uint32_t n = params_.wall_nodes;
  const std::size_t long_segments = 2 * static_cast<std::size_t>(n - 1);
  if (loads.segments.size() != long_segments + 2)
    throw std::runtime_error("compliant slot: received loads for " + std::to_string(loads.segments.size()) +
                             " wall segments, but its wall mesh has " + std::to_string(long_segments + 2));
  double sum = 0;
  std::size_t wetted = 0;
  for (std::size_t s = 0; s < loads.segments.size(); ++s) {
    if (s == n - 1 || s == 2 * static_cast<std::size_t>(n) - 1) continue;  // end caps
    if (!loads.segments[s].wetted) continue;
    sum += loads.segments[s].pressure_pa;
    ++wetted;
  }
  return wetted ? sum / static_cast<double>(wetted) : 0.0;  // equal segment lengths
}

double CompliantSlot::residual(double pressure_pa) const {
  // ||applied - internal|| / ||applied||, per unit length of wall: applied force p, internal
  // force (w - w0) / c_w.
  const double internal = (state_.opening_m - params_.opening_m) / params_.compliance_m_per_pa;
  const double scale = std::max(std::abs(pressure_pa), std::abs(internal));
  return scale > 0 ? std::abs(pressure_pa - internal) / scale : 0.0;
}

protocol::AdvanceResult CompliantSlot::advance(const protocol::Advance& request) {
  const double pressure_pa = pressure_from(request.input);
  if (!std::isfinite(pressure_pa))
    throw std::runtime_error("compliant slot: the wall pressure at step " + std::to_string(request.step) +
                             " is not finite (" + std::to_string(pressure_pa) + " Pa)");
  const double target = params_.opening_m + params_.compliance_m_per_pa * pressure_pa;
  const double start = state_.opening_m;
  const std::uint32_t fixed = request.n_steps * request.substeps;
  const std::uint32_t cap = request.until_converged ? std::max(request.max_substeps, fixed) : fixed;
  std::uint32_t taken = 0;
  while (taken < cap) {
    state_.opening_m += params_.relaxation * (target - state_.opening_m);
    ++taken;
    if (request.until_converged && taken >= fixed && residual(pressure_pa) <= request.tolerance) break;
  }
  const double window_s = request.dt_s * request.n_steps;
  state_.opening_rate_m_per_s = (state_.opening_m - start) / window_s;

  protocol::AdvanceResult result;
  result.t_end_s = request.t_start_s + window_s;
  result.output.wall_mesh = wall_mesh();
  result.diagnostics.residual = residual(pressure_pa);
  result.diagnostics.converged = result.diagnostics.residual <= request.tolerance;
  result.diagnostics.substeps = taken;
  result.diagnostics.scalars = {{"opening_m", state_.opening_m},
                                {"wall_pressure_pa", pressure_pa}};
  return result;
}

protocol::WallMesh CompliantSlot::wall_mesh() const {
  const std::uint32_t n = params_.wall_nodes;
  const double half = 0.5 * state_.opening_m, half_rate = 0.5 * state_.opening_rate_m_per_s;
  protocol::WallMesh mesh;
  mesh.topology_version = 1;
  mesh.nodes.reserve(2 * n);
  for (std::uint32_t i = 0; i < n; ++i) {  // bottom wall, ids 0..n-1
    const double x = params_.length_m * i / (n - 1);
    mesh.nodes.push_back({i, x, -half, 0.0, -half_rate});
  }
  for (std::uint32_t i = 0; i < n; ++i) {  // top wall, ids n..2n-1
    const double x = params_.length_m * i / (n - 1);
    mesh.nodes.push_back({n + i, x, half, 0.0, half_rate});
  }
  // Counter-clockwise around the fluid: bottom left->right, right end, top right->left, left end.
  mesh.segments.reserve(2 * n);
  for (std::uint32_t i = 0; i + 1 < n; ++i) mesh.segments.push_back({i, i + 1, i, 0});
  mesh.segments.push_back({n - 1, 2 * n - 1, protocol::kNoElement, 0});
  for (std::uint32_t i = n - 1; i > 0; --i) mesh.segments.push_back({n + i, n + i - 1, i - 1, 1});
  mesh.segments.push_back({n, 0, protocol::kNoElement, 0});
  mesh.injection_points.push_back({0.5 * params_.length_m, 0.0});
  return mesh;
}

void CompliantSlot::checkpoint(std::uint32_t id) { checkpoints_[id] = state_; }

void CompliantSlot::restore(std::uint32_t id) {
  auto it = checkpoints_.find(id);
  if (it == checkpoints_.end())
    throw std::runtime_error("compliant slot: no checkpoint with id " + std::to_string(id));
  state_ = it->second;
}

void CompliantSlot::write_restart(const std::string& path) {
  protocol::StateWriter w;
  w.put("compliant_slot/opening_m", state_.opening_m);
  w.put("compliant_slot/opening_rate_m_per_s", state_.opening_rate_m_per_s);
  w.write(path);
}

void CompliantSlot::read_restart(const std::string& path) {
  const protocol::StateReader r(path);
  state_.opening_m = r.scalar("compliant_slot/opening_m");
  state_.opening_rate_m_per_s = r.scalar("compliant_slot/opening_rate_m_per_s");
}

}  // namespace hydrofrac::reference
