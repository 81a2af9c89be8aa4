#include "hydrofrac/coupler/parallel_implicit_scheme.hpp"

#include <optional>
#include <stdexcept>


namespace hydrofrac::coupler {

ParallelImplicitScheme::ParallelImplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid)
    : settings_(settings), solid_(solid), fluid_(fluid), acceleration_(make_acceleration(settings.acceleration)) {
  if (!solid_ || !fluid_)
    throw std::invalid_argument("coupling.scheme = \"parallel-implicit\" couples a solid and a fluid; the scene has " +
                                std::string(solid_ ? "no [fluid]" : "no [solid]") + " (use \"serial-explicit\")");
  // Linearised, the Jacobi iteration's map has the eigenvalues +-i sqrt(r): a scalar secant
  // factor cannot follow them (measured: no convergence within 200 iterations even at r = 0.5).
  if (settings.acceleration.kind == "aitken")
    throw std::invalid_argument("coupling.acceleration = \"aitken\" does not converge under coupling.scheme = "
                                "\"parallel-implicit\" (the Jacobi iteration's eigenvalues are complex); use \"iqn-ils\", "
                                "\"constant\" with coupling.initial_relaxation below 1 / (1 + r), or \"serial-implicit\"");
}

void ParallelImplicitScheme::initialize(const protocol::InterfaceData& solid_initial,
                                        const protocol::InterfaceData& fluid_initial) {
  if (!solid_initial.wall_mesh)
    throw std::runtime_error("parallel-implicit: the solid published no wall mesh at Configure");
  walls_ = solid_initial;
  loads_ = fluid_initial;
}

namespace {

// Inverse norm of each block's residual, entry by entry; false while a block's is still zero
// (the first iteration of a run starts with the walls at rest: their residual appears only in
// the second).
bool block_weights(const Eigen::VectorXd& r, Eigen::Index walls_size, Eigen::VectorXd& w) {
  w.resize(r.size());
  const double nw = r.head(walls_size).norm(), nl = r.tail(r.size() - walls_size).norm();
  w.head(walls_size).setConstant(nw > 0 ? 1.0 / nw : 1.0);
  w.tail(r.size() - walls_size).setConstant(nl > 0 ? 1.0 / nl : 1.0);
  return nw > 0 && nl > 0;
}

}  // namespace

WindowResult ParallelImplicitScheme::advance(const Window& window) {
  const protocol::WallMesh start_walls = *walls_.wall_mesh;
  const InterfaceLayout segments = segment_layout(start_walls);
  protocol::WallMesh walls_template = start_walls;  // layout of the walls block
  InterfaceLayout nodes = node_layout(start_walls);
  acceleration_->start_window(!(segments == segments_ && nodes == nodes_));
  segments_ = segments;
  nodes_ = nodes;

  std::vector<char> wetted(segments.keys.size(), 0);
  Eigen::VectorXd xl = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(segments.size()));
  // The last loads were computed on the walls the fluid saw, which may be older than the
  // solid's (an insertion in the last window): moved to this layout by key.
  if (loads_.wall_loads && fluid_walls_ && loads_.wall_loads->segments.size() == fluid_walls_->segments.size())
    xl = load_values(*loads_.wall_loads, *fluid_walls_, segments, &wetted);
  Eigen::VectorXd xw = wall_values(start_walls);

  solid_->checkpoint(kWindowCheckpoint);
  fluid_->checkpoint(kWindowCheckpoint);
  CouplingIteration iteration(settings_, window, std::string(name()));
  const protocol::Advance base = advance_request(window, settings_);
  protocol::WallMesh previous_walls = start_walls;
  IterationMeasures m;
  Eigen::VectorXd weights;  // fixed by the first residual (again after a layout change)
  bool weights_fixed = false;
  for (std::uint32_t k = 1;; ++k) {
    if (k > 1) {
      solid_->restore(kWindowCheckpoint);
      fluid_->restore(kWindowCheckpoint);
    }
    protocol::Advance to_solid = base, to_fluid = base;
    to_solid.input.wall_loads = loads_from_values(start_walls, xl, wetted);
    const protocol::WallMesh fluid_walls = walls_from_values(walls_template, xw);
    to_fluid.input.wall_mesh = fluid_walls;
    to_fluid.input.wall_loads = to_solid.input.wall_loads;
    std::optional<ParticipantReport> solid_report, fluid_report;
    try {
      solid_->start_advance(to_solid);
      fluid_->start_advance(to_fluid);
      solid_report.emplace(ParticipantReport{solid_, solid_->finish_advance(), solid_->last_round_trip_s()});
      fluid_report.emplace(ParticipantReport{fluid_, fluid_->finish_advance(), fluid_->last_round_trip_s()});
    } catch (const std::exception&) {
      iteration.participant_failed(k);
    }
    ParticipantReport& solid = *solid_report;
    ParticipantReport& fluid = *fluid_report;
    if (!solid.result.output.wall_mesh || !fluid.result.output.wall_loads)
      throw std::runtime_error("parallel-implicit: at step " + std::to_string(window.first_step) +
                               (solid.result.output.wall_mesh ? " the fluid answered without wall loads"
                                                              : " the solid answered without a wall mesh"));
    const protocol::WallMesh walls = *solid.result.output.wall_mesh;
    const InterfaceLayout out_nodes = node_layout(walls);
    if (!(out_nodes == nodes)) {
      // An insertion inside the window: the walls block follows the solid's new layout.
      xw = remap(xw, nodes, out_nodes, wall_values(walls));
      nodes = out_nodes;
      walls_template = walls;
      acceleration_->start_window(true);
      weights_fixed = false;
    }
    std::vector<char> wetted_y;
    const Eigen::VectorXd yl = load_values(*fluid.result.output.wall_loads, fluid_walls, segments, &wetted_y);
    const Eigen::VectorXd yw = wall_values(walls);

    m.walls = wall_change_.relative(walls, previous_walls);
    m.loads = relative_pressure_change(yl, xl);
    previous_walls = walls;
    Eigen::VectorXd x(xw.size() + xl.size()), y(yw.size() + yl.size());
    x << xw, xl;
    y << yw, yl;
    if (!weights_fixed || weights.size() != x.size()) {
      weights_fixed = block_weights(y - x, xw.size(), weights);
      acceleration_->set_weights(weights);
    }
    m.residual_norm = (y - x).cwiseProduct(weights).norm();
    protocol::InterfaceData accepted_walls = solid.result.output, accepted_loads = fluid.result.output;
    iteration.add(std::move(solid));
    iteration.add(std::move(fluid));
    const bool done = iteration.converged(m);
    iteration.trace(m, k);
    if (!done) iteration.check_divergence(m, k);
    if (done || k >= settings_.max_iterations) {
      if (!done) iteration.unconverged(m, unconverged_windows_);
      walls_ = std::move(accepted_walls);
      loads_ = std::move(accepted_loads);
      fluid_walls_ = fluid_walls;
      acceleration_->end_window();
      return iteration.result(k, m, acceleration_->last_relaxation(), acceleration_->columns_used());
    }
    const Eigen::VectorXd next = acceleration_->next(x, y);
    xw = next.head(xw.size());
    xl = next.tail(xl.size());
    wetted = wetted_y;
  }
}


void ParallelImplicitScheme::save(protocol::StateWriter& w) const {
  save_accepted(w, name(), walls_, loads_);
  save_walls(w, "scheme/fluid_walls", fluid_walls_);
  acceleration_->save(w, "scheme/acceleration/");
  save_layout(w, "scheme/node_layout", nodes_);
  save_layout(w, "scheme/segment_layout", segments_);
  wall_change_.save(w, "scheme/wall_change");
  w.put_integer("scheme/unconverged_windows", static_cast<std::int64_t>(unconverged_windows_));
}

void ParallelImplicitScheme::load(const protocol::StateReader& r) {
  load_accepted(r, name(), walls_, loads_);
  fluid_walls_ = load_walls(r, "scheme/fluid_walls");
  acceleration_->load(r, "scheme/acceleration/");
  nodes_ = load_layout(r, "scheme/node_layout");
  segments_ = load_layout(r, "scheme/segment_layout");
  wall_change_.load(r, "scheme/wall_change");
  unconverged_windows_ = static_cast<std::uint64_t>(r.integer("scheme/unconverged_windows"));
}

}  // namespace hydrofrac::coupler
