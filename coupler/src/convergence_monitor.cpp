#include "hydrofrac/coupler/convergence_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hydrofrac::coupler {

void ConvergenceMonitor::check(const ParticipantReport& report, const Window& window) {
  const protocol::Diagnostics& d = report.result.diagnostics;
  const std::string who = "participant '" + report.participant->name() + "'";
  const std::string at = " at step " + std::to_string(window.first_step) + " (t = " + std::to_string(window.t_start_s) + " s)";
  if (!std::isfinite(d.residual))
    throw ConvergenceError(who + " reported a non-finite residual" + at + ": the solver has blown up; reduce the time step");
  for (const protocol::Scalar& s : d.scalars)
    if (!std::isfinite(s.value))
      throw ConvergenceError(who + " reported " + s.name + " = " + std::to_string(s.value) + at +
                             ": the solver has blown up; reduce the time step");
  if (d.residual < 0) return;  // not applicable (e.g. a fluid without iterations)
  max_residual_ = std::max(max_residual_, d.residual);
  const bool over = d.residual > settings_.residual_tolerance;
  std::deque<bool>& recent = recent_[report.participant->name()];
  recent.push_back(over);
  if (recent.size() > kPersistenceWindows) recent.pop_front();
  const auto recent_unconverged = std::count(recent.begin(), recent.end(), true);
  if (static_cast<double>(recent_unconverged) / kPersistenceWindows > settings_.max_unconverged_share) {
    // Found by the stability matrix (case one_cell_across): isolated unconverged windows are
    // growth steps; most of the recent ones unconverged is a run that has stopped converging,
    // whose solid oscillates with growing kinetic energy while the fluid pressure swings sign.
    std::ostringstream msg;
    msg << who << " residual stayed above coupling.residual_tolerance " << settings_.residual_tolerance << " in "
        << recent_unconverged << " of the last " << kPersistenceWindows << " windows" << at
        << " (now " << d.residual << "; limit coupling.max_unconverged_share = " << settings_.max_unconverged_share
        << "): the coupled run is not converging. Its coupling may be unstable or a solver under-resolved: refine "
           "fluid.dx_m (cells across the opening), lower run.dt_s, use coupling.scheme = \"serial-explicit-relaxed\" "
           "or raise coupling.substeps";
    throw ConvergenceError(msg.str());
  }
  if (!over) return;
  ++unconverged_;
  std::ostringstream msg;
  msg << who << " residual " << d.residual << " > coupling.residual_tolerance " << settings_.residual_tolerance << at
      << " after " << d.substeps << " sub-steps";
  if (settings_.on_unconverged == OnUnconverged::Error)
    throw ConvergenceError(msg.str() + (settings_.until_converged
                                            ? "; raise coupling.max_substeps or relax coupling.residual_tolerance"
                                            : "; raise coupling.substeps or set coupling.until_converged = true"));
  if (unconverged_ <= 3)
    std::fprintf(stderr, "[coupler] warning: %s%s\n", msg.str().c_str(),
                 unconverged_ == 3 ? " (further warnings suppressed; the count is in the result file)" : "");
}


void ConvergenceMonitor::save(protocol::StateWriter& w) const {
  w.put_integer("monitor/unconverged", static_cast<std::int64_t>(unconverged_));
  w.put("monitor/max_residual", max_residual_);
  std::string names;
  for (const auto& [name, recent] : recent_) {
    names += name + "\n";
    w.put_integers("monitor/recent/" + name, std::vector<std::int64_t>(recent.begin(), recent.end()));
  }
  w.put_text("monitor/participants", names);
}

void ConvergenceMonitor::load(const protocol::StateReader& r) {
  unconverged_ = static_cast<std::uint64_t>(r.integer("monitor/unconverged"));
  max_residual_ = r.scalar("monitor/max_residual");
  recent_.clear();
  const std::string names = r.text("monitor/participants");
  for (std::size_t at = 0, end; (end = names.find('\n', at)) != std::string::npos; at = end + 1) {
    const std::string name = names.substr(at, end - at);
    auto& recent = recent_[name];
    for (std::int64_t v : r.integers("monitor/recent/" + name)) recent.push_back(v != 0);
  }
}

}  // namespace hydrofrac::coupler
