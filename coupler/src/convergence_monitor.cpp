#include "hydrofrac/coupler/convergence_monitor.hpp"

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
  if (d.residual <= settings_.residual_tolerance) return;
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

}  // namespace hydrofrac::coupler
