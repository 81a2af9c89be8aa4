#include "hydrofrac/coupler/parallel_explicit_scheme.hpp"

#include <stdexcept>

#include "hydrofrac/coupler/interface_vector.hpp"

namespace hydrofrac::coupler {

ParallelExplicitScheme::ParallelExplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid)
    : settings_(settings), solid_(solid), fluid_(fluid) {
  if (!solid_ || !fluid_)
    throw std::invalid_argument("coupling.scheme = \"parallel-explicit\" couples a solid and a fluid; the scene has " +
                                std::string(solid_ ? "no [fluid]" : "no [solid]") + " (use \"serial-explicit\")");
}

void ParallelExplicitScheme::initialize(const protocol::InterfaceData& solid_initial,
                                        const protocol::InterfaceData& fluid_initial) {
  if (!solid_initial.wall_mesh)
    throw std::runtime_error("parallel-explicit: the solid published no wall mesh at Configure");
  walls_ = solid_initial;
  loads_ = fluid_initial;
}

WindowResult ParallelExplicitScheme::advance(const Window& window) {
  const protocol::Advance base = advance_request(window, settings_);
  const protocol::WallMesh& walls = *walls_.wall_mesh;
  protocol::Advance to_solid = base, to_fluid = base;
  // The loads were computed on the walls of one window earlier: an insertion since then added
  // segments, which carry no load yet (moved by key to the solid's current layout).
  if (loads_.wall_loads && fluid_walls_ && loads_.wall_loads->segments.size() == fluid_walls_->segments.size()) {
    const InterfaceLayout layout = segment_layout(walls);
    std::vector<char> wetted;
    const Eigen::VectorXd values = load_values(*loads_.wall_loads, *fluid_walls_, layout, &wetted);
    to_solid.input.wall_loads = loads_from_values(walls, values, wetted);
  }
  to_fluid.input.wall_mesh = walls;
  to_fluid.input.wall_loads = to_solid.input.wall_loads;
  WindowResult out;
  try {
    solid_->start_advance(to_solid);
    fluid_->start_advance(to_fluid);
    out.reports.push_back({fluid_, fluid_->finish_advance(), 0.0});
    out.reports.back().round_trip_s = fluid_->last_round_trip_s();
    out.reports.push_back({solid_, solid_->finish_advance(), 0.0});
    out.reports.back().round_trip_s = solid_->last_round_trip_s();
  } catch (const std::exception&) {
    watch_.participant_failed(window.first_step, window.t_start_s);
  }
  fluid_walls_ = walls;
  loads_ = std::move(out.reports[0].result.output);
  walls_ = std::move(out.reports[1].result.output);
  out.reports[0].result.output = {};
  out.reports[1].result.output = {};
  if (!walls_.wall_mesh) throw std::runtime_error("parallel-explicit: the solid answered without a wall mesh");
  if (loads_.wall_loads) watch_.check(*loads_.wall_loads, window.first_step, window.t_start_s);
  return out;
}


void ParallelExplicitScheme::save(protocol::StateWriter& w) const {
  save_accepted(w, name(), walls_, loads_);
  save_walls(w, "scheme/fluid_walls", fluid_walls_);
}

void ParallelExplicitScheme::load(const protocol::StateReader& r) {
  load_accepted(r, name(), walls_, loads_);
  fluid_walls_ = load_walls(r, "scheme/fluid_walls");
}

}  // namespace hydrofrac::coupler
