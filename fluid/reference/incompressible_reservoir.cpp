#include "fluid/reference/incompressible_reservoir.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hydrofrac/messages/errors.hpp"
#include "hydrofrac/messages/scene_table.hpp"
#include "hydrofrac/messages/state_file.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::reference {

using protocol::Bounds;

protocol::Ack IncompressibleReservoir::configure(const protocol::Configure& request) {
  const auto scene = protocol::SceneTable::parse(request.scene, "the scene (section sent in Configure)", "fluid");
  constraint_modulus_pa_ = scene.number_or("constraint_modulus_pa", constraint_modulus_pa_, Bounds::positive());
  initial_pressure_pa_ = scene.number_or("initial_pressure_pa", 0.0, Bounds::at_least(0.0));
  volume_history_.clear();
  if (scene.has("volume_history")) {
    if (scene.has("injection_rate_m2_per_s"))
      throw protocol::SceneError("scene: give either 'fluid.injection_rate_m2_per_s' or 'fluid.volume_history', not both");
    const std::vector<double> flat = scene.numbers("volume_history");
    if (flat.size() < 4 || flat.size() % 2 != 0)
      throw protocol::SceneError("scene: key 'fluid.volume_history' must be pairs [t_s, volume_m2, t_s, volume_m2, ...] "
                                 "with at least two points; it has " + std::to_string(flat.size()) + " numbers");
    for (std::size_t i = 0; i < flat.size(); i += 2) {
      if (i > 0 && !(flat[i] > flat[i - 2]))
        throw protocol::SceneError("scene: key 'fluid.volume_history': times must increase (" + std::to_string(flat[i]) +
                                   " s after " + std::to_string(flat[i - 2]) + " s)");
      if (!(flat[i + 1] > 0))
        throw protocol::SceneError("scene: key 'fluid.volume_history': volume " + std::to_string(flat[i + 1]) +
                                   " m^2 at t = " + std::to_string(flat[i]) + " s must be > 0");
      volume_history_.emplace_back(flat[i], flat[i + 1]);
    }
  } else {
    injection_rate_m2_per_s_ = scene.number("injection_rate_m2_per_s", Bounds::at_least(0.0));
  }
  state_ = {};
  return {};
}

double IncompressibleReservoir::target_volume_m2(double t_s, double initial_volume_m2) const {
  if (volume_history_.empty()) return initial_volume_m2 + injection_rate_m2_per_s_ * t_s;
  if (t_s <= volume_history_.front().first) return volume_history_.front().second;
  for (std::size_t i = 1; i < volume_history_.size(); ++i)
    if (t_s <= volume_history_[i].first) {
      const auto [t0, v0] = volume_history_[i - 1];
      const auto [t1, v1] = volume_history_[i];
      return v0 + (v1 - v0) * (t_s - t0) / (t1 - t0);
    }
  return volume_history_.back().second;
}

protocol::AdvanceResult IncompressibleReservoir::advance(const protocol::Advance& request) {
  if (!request.input.wall_mesh)
    throw std::runtime_error("incompressible reservoir: Advance of step " + std::to_string(request.step) +
                             " carries no wall mesh; this fluid needs a solid participant");
  const protocol::WallMesh& walls = *request.input.wall_mesh;
  const double window_s = request.dt_s * request.n_steps;
  const double volume_m2 = protocol::enclosed_area(walls);
  if (!(volume_m2 > 0))
    throw std::runtime_error("incompressible reservoir: the walls enclose a volume of " + std::to_string(volume_m2) +
                             " m^2 at step " + std::to_string(request.step) +
                             " (must be > 0: are the wall segments counter-clockwise around the fluid?)");
  if (!state_.have_initial) {
    // The walls at the window's start: moved back along their (window-mean) velocities.
    protocol::WallMesh start = walls;
    for (protocol::WallNode& n : start.nodes) n.x -= n.vx * window_s, n.y -= n.vy * window_s;
    state_.initial_volume_m2 = protocol::enclosed_area(start);
    state_.have_initial = true;
  }
  // The pressure the solid was given: the mean over its wetted segments.
  double p_in = initial_pressure_pa_;
  if (request.input.wall_loads) {
    double sum = 0;
    std::size_t wetted = 0;
    for (const protocol::SegmentLoad& s : request.input.wall_loads->segments)
      if (s.wetted) sum += s.pressure_pa, ++wetted;
    if (wetted) p_in = sum / static_cast<double>(wetted);
  }
  const double t_end = request.t_start_s + window_s;
  const double target = target_volume_m2(t_end, state_.initial_volume_m2);
  const double pressure = p_in + constraint_modulus_pa_ * (target - volume_m2) / target;
  if (!std::isfinite(pressure))
    throw std::runtime_error("incompressible reservoir: the pressure became " + std::to_string(pressure) +
                             " Pa at step " + std::to_string(request.step));

  protocol::AdvanceResult result;
  result.t_end_s = t_end;
  result.output.wall_loads = protocol::uniform_pressure_loads(walls, pressure);
  result.diagnostics.substeps = request.n_steps;
  result.diagnostics.scalars = {{"pressure_pa", pressure},
                                {"volume_m2", volume_m2},
                                {"target_volume_m2", target},
                                {"volume_error", (volume_m2 - target) / target},
                                {"injected_m2", target - state_.initial_volume_m2}};
  return result;
}

void IncompressibleReservoir::checkpoint(std::uint32_t id) { checkpoints_[id] = state_; }

void IncompressibleReservoir::restore(std::uint32_t id) {
  auto it = checkpoints_.find(id);
  if (it == checkpoints_.end())
    throw std::runtime_error("incompressible reservoir: no checkpoint with id " + std::to_string(id));
  state_ = it->second;
}

void IncompressibleReservoir::write_restart(const std::string& path) {
  protocol::StateWriter w;
  w.put("incompressible_reservoir/have_initial", state_.have_initial ? 1.0 : 0.0);
  w.put("incompressible_reservoir/initial_volume_m2", state_.initial_volume_m2);
  w.write(path);
}

void IncompressibleReservoir::read_restart(const std::string& path) {
  const protocol::StateReader r(path);
  state_.have_initial = r.scalar("incompressible_reservoir/have_initial") != 0;
  state_.initial_volume_m2 = r.scalar("incompressible_reservoir/initial_volume_m2");
}

}  // namespace hydrofrac::reference
