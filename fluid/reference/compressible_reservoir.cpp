#include "fluid/reference/compressible_reservoir.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hydrofrac/messages/scene_table.hpp"
#include "hydrofrac/messages/state_file.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::reference {

using protocol::Bounds;

protocol::Ack CompressibleReservoir::configure(const protocol::Configure& request) {
  const auto scene = protocol::SceneTable::parse(request.scene, "the scene (section sent in Configure)", "fluid");
  params_.bulk_modulus_pa = scene.number("bulk_modulus_pa", Bounds::positive());
  params_.injection_rate_m2_per_s = scene.number("injection_rate_m2_per_s", Bounds::at_least(0.0));
  params_.initial_pressure_pa = scene.number_or("initial_pressure_pa", 0.0, Bounds::at_least(0.0));
  state_ = {params_.initial_pressure_pa, 0.0};
  return {};
}

protocol::AdvanceResult CompressibleReservoir::advance(const protocol::Advance& request) {
  if (!request.input.wall_mesh)
    throw std::runtime_error("compressible reservoir: Advance of step " + std::to_string(request.step) +
                             " carries no wall mesh; this fluid needs a solid participant");
  const protocol::WallMesh& walls = *request.input.wall_mesh;
  const double volume_m2 = protocol::enclosed_area(walls);
  const double rate_m2_per_s = protocol::area_rate(walls);
  if (!(volume_m2 > 0))
    throw std::runtime_error("compressible reservoir: the walls enclose a volume of " + std::to_string(volume_m2) +
                             " m^2 at step " + std::to_string(request.step) +
                             " (must be > 0: are the wall segments counter-clockwise around the fluid?)");
  const double K = params_.bulk_modulus_pa, Q = params_.injection_rate_m2_per_s;
  for (std::uint32_t j = 0; j < request.n_steps; ++j) {
    const double v = volume_m2 + rate_m2_per_s * request.dt_s * j;
    state_.pressure_pa += request.dt_s * K * (Q - rate_m2_per_s) / v;
  }
  state_.injected_m2 += Q * request.dt_s * request.n_steps;
  if (!std::isfinite(state_.pressure_pa))
    throw std::runtime_error("compressible reservoir: the pressure became " + std::to_string(state_.pressure_pa) +
                             " at step " + std::to_string(request.step) + "; reduce dt_s");

  protocol::AdvanceResult result;
  result.t_end_s = request.t_start_s + request.dt_s * request.n_steps;
  result.output.wall_loads = protocol::uniform_pressure_loads(walls, state_.pressure_pa);
  result.diagnostics.substeps = request.n_steps;
  result.diagnostics.scalars = {{"pressure_pa", state_.pressure_pa},
                                {"volume_m2", volume_m2},
                                {"volume_rate_m2_per_s", rate_m2_per_s},
                                {"injected_m2", state_.injected_m2}};
  return result;
}

void CompressibleReservoir::checkpoint(std::uint32_t id) { checkpoints_[id] = state_; }

void CompressibleReservoir::restore(std::uint32_t id) {
  auto it = checkpoints_.find(id);
  if (it == checkpoints_.end())
    throw std::runtime_error("compressible reservoir: no checkpoint with id " + std::to_string(id));
  state_ = it->second;
}

void CompressibleReservoir::write_restart(const std::string& path) {
  protocol::StateWriter w;
  w.put("compressible_reservoir/pressure_pa", state_.pressure_pa);
  w.put("compressible_reservoir/injected_m2", state_.injected_m2);
  w.write(path);
}

void CompressibleReservoir::read_restart(const std::string& path) {
  const protocol::StateReader r(path);
  state_.pressure_pa = r.scalar("compressible_reservoir/pressure_pa");
  state_.injected_m2 = r.scalar("compressible_reservoir/injected_m2");
}

}  // namespace hydrofrac::reference
