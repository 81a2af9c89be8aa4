#include "hydrofrac/coupler/serial_implicit_scheme.hpp"

#include <optional>
#include <stdexcept>

namespace hydrofrac::coupler {

SerialImplicitScheme::SerialImplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid)
    : settings_(settings), solid_(solid), fluid_(fluid), acceleration_(make_acceleration(settings.acceleration)) {
  if (!solid_ || !fluid_)
    throw std::invalid_argument("coupling.scheme = \"serial-implicit\" couples a solid and a fluid; the scene has " +
                                std::string(solid_ ? "no [fluid]" : "no [solid]") + " (use \"serial-explicit\")");
}

void SerialImplicitScheme::initialize(const protocol::InterfaceData& solid_initial,
                                      const protocol::InterfaceData& fluid_initial) {
  if (!solid_initial.wall_mesh)
    throw std::runtime_error("serial-implicit: the solid published no wall mesh at Configure");
  walls_ = solid_initial;
  loads_ = fluid_initial;
}

WindowResult SerialImplicitScheme::advance(const Window& window) {
  const protocol::WallMesh start_walls = *walls_.wall_mesh;
  const InterfaceLayout layout = segment_layout(start_walls);
  const bool layout_changed = !(layout == layout_);
  layout_ = layout;
  acceleration_->start_window(layout_changed);

  // First iterate: the fluid's last answer (on these walls), or dry walls before it has one.
  std::vector<char> wetted(layout.keys.size(), 0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(layout.size()));
  if (loads_.wall_loads && loads_.wall_loads->segments.size() == start_walls.segments.size())
    x = load_values(*loads_.wall_loads, start_walls, layout, &wetted);

  solid_->checkpoint(kWindowCheckpoint);
  fluid_->checkpoint(kWindowCheckpoint);
  CouplingIteration iteration(settings_, window, std::string(name()));
  const protocol::Advance base = advance_request(window, settings_);
  protocol::WallMesh previous_walls = start_walls;
  IterationMeasures m;
  for (std::uint32_t k = 1;; ++k) {
    if (k > 1) {
      solid_->restore(kWindowCheckpoint);
      fluid_->restore(kWindowCheckpoint);
    }
    protocol::Advance to_solid = base;
    to_solid.input.wall_loads = loads_from_values(start_walls, x, wetted);
    std::optional<ParticipantReport> solid_report, fluid_report;
    try {
      solid_report.emplace(ParticipantReport{solid_, solid_->advance(to_solid), solid_->last_round_trip_s()});
    } catch (const std::exception&) {
      iteration.participant_failed(k);
    }
    ParticipantReport& solid = *solid_report;
    if (!solid.result.output.wall_mesh)
      throw std::runtime_error("serial-implicit: the solid answered Advance of step " + std::to_string(window.first_step) +
                               " without a wall mesh");
    const protocol::WallMesh walls = *solid.result.output.wall_mesh;

    // The fluid gets the new walls and the loads the solid was given, moved onto those walls'
    // segments by key (an insertion in this window added segments, dry here): an
    // incompressible fluid corrects that pressure, the lubrication fluid anticipates the
    // solid's response from it (crack_compliance.hpp); others ignore it.
    protocol::Advance to_fluid = base;
    to_fluid.input.wall_mesh = walls;
    const InterfaceLayout walls_layout = segment_layout(walls);
    if (walls_layout == layout) {
      to_fluid.input.wall_loads = to_solid.input.wall_loads;
    } else {
      Eigen::VectorXd flags(static_cast<Eigen::Index>(layout.keys.size()));
      for (std::size_t i = 0; i < wetted.size(); ++i) flags[static_cast<Eigen::Index>(i)] = wetted[i];
      const InterfaceLayout flag_from{layout.keys, 1}, flag_to{walls_layout.keys, 1};
      const Eigen::VectorXd moved_flags =
          remap(flags, flag_from, flag_to, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(walls_layout.keys.size())));
      std::vector<char> moved_wetted(walls_layout.keys.size());
      for (std::size_t i = 0; i < moved_wetted.size(); ++i) moved_wetted[i] = moved_flags[static_cast<Eigen::Index>(i)] != 0;
      to_fluid.input.wall_loads = loads_from_values(
          walls, remap(x, layout, walls_layout, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(walls_layout.size()))),
          moved_wetted);
    }
    try {
      fluid_report.emplace(ParticipantReport{fluid_, fluid_->advance(to_fluid), fluid_->last_round_trip_s()});
    } catch (const std::exception&) {
      iteration.participant_failed(k);
    }
    ParticipantReport& fluid = *fluid_report;
    if (!fluid.result.output.wall_loads)
      throw std::runtime_error("serial-implicit: the fluid answered Advance of step " + std::to_string(window.first_step) +
                               " without wall loads");
    std::vector<char> wetted_y;
    const Eigen::VectorXd y = load_values(*fluid.result.output.wall_loads, walls, layout, &wetted_y);

    m.walls = wall_change_.relative(walls, previous_walls);
    m.loads = relative_pressure_change(y, x);
    m.residual_norm = (y - x).norm();
    previous_walls = walls;
    protocol::InterfaceData accepted_walls = solid.result.output, accepted_loads = fluid.result.output;
    iteration.add(std::move(solid));
    iteration.add(std::move(fluid));
    // At k = 1 the walls measure compares with the last window's walls (as preCICE does).
    const bool done = iteration.converged(m);
    iteration.trace(m, k);
    if (!done) iteration.check_divergence(m, k);
    if (done || k >= settings_.max_iterations) {
      if (!done) iteration.unconverged(m, unconverged_windows_);
      walls_ = std::move(accepted_walls);
      loads_ = std::move(accepted_loads);
      acceleration_->end_window();
      return iteration.result(k, m, acceleration_->last_relaxation(), acceleration_->columns_used());
    }
    x = acceleration_->next(x, y);
    wetted = wetted_y;
  }
}


void SerialImplicitScheme::save(protocol::StateWriter& w) const {
  save_accepted(w, name(), walls_, loads_);
  acceleration_->save(w, "scheme/acceleration/");
  save_layout(w, "scheme/layout", layout_);
  wall_change_.save(w, "scheme/wall_change");
  w.put_integer("scheme/unconverged_windows", static_cast<std::int64_t>(unconverged_windows_));
}

void SerialImplicitScheme::load(const protocol::StateReader& r) {
  load_accepted(r, name(), walls_, loads_);
  acceleration_->load(r, "scheme/acceleration/");
  layout_ = load_layout(r, "scheme/layout");
  wall_change_.load(r, "scheme/wall_change");
  unconverged_windows_ = static_cast<std::uint64_t>(r.integer("scheme/unconverged_windows"));
}

}  // namespace hydrofrac::coupler
