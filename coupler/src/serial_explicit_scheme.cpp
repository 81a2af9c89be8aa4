#include "hydrofrac/coupler/serial_explicit_scheme.hpp"

#include <stdexcept>

namespace hydrofrac::coupler {

void SerialExplicitScheme::initialize(const protocol::InterfaceData& solid_initial,
                                      const protocol::InterfaceData& fluid_initial) {
  walls_ = solid_initial;
  loads_ = fluid_initial;
}

namespace {
ParticipantReport run(Participant& p, const protocol::Advance& request) {
  ParticipantReport report{&p, p.advance(request), 0.0};
  report.round_trip_s = p.last_round_trip_s();
  return report;
}
}  // namespace

WindowResult SerialExplicitScheme::advance(const Window& window) {
  WindowResult out;
  protocol::Advance request = advance_request(window, settings_);

  // 1. LB steps on the current walls -> loads.
  if (fluid_) {
    request.input = walls_;
    request.input.wall_loads = loads_.wall_loads;
    try {
      out.reports.push_back(run(*fluid_, request));
    } catch (const std::exception&) {
      watch_.participant_failed(window.first_step, window.t_start_s);
    }
    loads_ = std::move(out.reports.back().result.output);
    out.reports.back().result.output = {};
    if (loads_.wall_loads && solid_) watch_.check(*loads_.wall_loads, window.first_step, window.t_start_s);
    if (relaxation_ && loads_.wall_loads && walls_.wall_mesh)
      loads_.wall_loads = relaxation_->apply(*walls_.wall_mesh, *loads_.wall_loads);
  }
  // 2. n_sc DR sub-steps per fluid step with those loads held fixed -> walls.
  if (solid_) {
    request.input = loads_;
    try {
      out.reports.push_back(run(*solid_, request));
    } catch (const std::exception&) {
      watch_.participant_failed(window.first_step, window.t_start_s);
    }
    walls_ = std::move(out.reports.back().result.output);
    out.reports.back().result.output = {};
  }
  return out;
}


void SerialExplicitScheme::save(protocol::StateWriter& w) const {
  save_accepted(w, name(), walls_, loads_);
  watch_.save(w, "scheme/watch");
  if (relaxation_) relaxation_->save(w, "scheme/relaxation");
}

void SerialExplicitScheme::load(const protocol::StateReader& r) {
  load_accepted(r, name(), walls_, loads_);
  watch_.load(r, "scheme/watch");
  if (relaxation_) relaxation_->load(r, "scheme/relaxation");
}

}  // namespace hydrofrac::coupler
