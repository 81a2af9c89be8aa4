#include "hydrofrac/coupler/explicit_stability_watch.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "hydrofrac/coupler/convergence_monitor.hpp"

namespace hydrofrac::coupler {

void ExplicitStabilityWatch::check(const protocol::WallLoads& loads, std::uint64_t step, double t_s) {
  double sum = 0;
  std::size_t wetted = 0;
  for (const protocol::SegmentLoad& s : loads.segments)
    if (s.wetted) sum += s.pressure_pa, ++wetted;
  if (wetted == 0) return;
  const double mean = sum / static_cast<double>(wetted);
  if (have_mean_) {
    const double change = mean - mean_pa_;
    // Against the larger of the two means: the first window's swing is from zero.
    const double relative = std::abs(change) / std::max(std::abs(mean), std::abs(mean_pa_));
    const bool significant = relative >= kSignificantChange;
    if (have_change_ && change * change_pa_ < 0 && std::abs(change) >= kGrowth * std::abs(change_pa_)) {
      ++growing_;
      if (significant) since_growth_ = 0, last_growth_relative_ = relative;
      else ++since_growth_;
    } else
      growing_ = 0, ++since_growth_;
    change_pa_ = change;
    have_change_ = true;
    mean_pa_ = mean;
    if (growing_ >= kWindows && significant) throw ConvergenceError(explain(step, t_s));
  }
  mean_pa_ = mean;
  have_mean_ = true;
}

std::string ExplicitStabilityWatch::explain(std::uint64_t step, double t_s) const {
  std::ostringstream os;
  os << "coupling.scheme = \"" << scheme_ << "\" is unstable at step " << step << " (t = " << t_s
     << " s): the mean wall pressure swings with alternating sign and growing amplitude (" << growing_
     << " successive growing swings; last change " << change_pa_ << " Pa, now " << mean_pa_
     << " Pa). This is the explicit coupling's added-compliance instability: the fluid is stiffer than the "
        "crack is compliant (r = K C / V > 1, i.e. its bulk modulus above the crack pressure; docs/coupling.md). "
        "Use coupling.scheme = \"serial-implicit\" with coupling.acceleration = \"iqn-ils\", or a softer fluid";
  return os.str();
}

void ExplicitStabilityWatch::participant_failed(std::uint64_t step, double t_s) const {
  const std::exception_ptr failure = std::current_exception();
  // The instability's symptom: a significant growing swing in the last three windows that was
  // either one of a run (two or more in a row at the failure) or violent (a tenth of the
  // pressure). One growing swing of a few per cent followed by calm is a step response — a
  // breakdown, an insertion — and the participant's own error is the one to see.
  if (since_growth_ >= 3 || (growing_ < 2 && last_growth_relative_ < kViolentSwing)) std::rethrow_exception(failure);
  std::string what = "(unknown error)";
  try {
    std::rethrow_exception(failure);
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
  }
  throw ConvergenceError(explain(step, t_s) + ". Then a participant failed: " + what);
}


void ExplicitStabilityWatch::save(protocol::StateWriter& w, const std::string& key) const {
  w.put(key + "/numbers", std::vector<double>{have_mean_ ? 1.0 : 0.0, have_change_ ? 1.0 : 0.0, mean_pa_, change_pa_,
                                              static_cast<double>(growing_), static_cast<double>(since_growth_),
                                              last_growth_relative_});
}

void ExplicitStabilityWatch::load(const protocol::StateReader& r, const std::string& key) {
  const std::vector<double> v = r.doubles(key + "/numbers");
  if (v.size() != 6 && v.size() != 7) throw std::runtime_error("the state file '" + r.path() + "': " + key + " is not a stability watch");
  have_mean_ = v[0] != 0;
  have_change_ = v[1] != 0;
  mean_pa_ = v[2];
  change_pa_ = v[3];
  growing_ = static_cast<int>(v[4]);
  since_growth_ = static_cast<int>(v[5]);
  last_growth_relative_ = v.size() == 7 ? v[6] : 1.0;  // a file from before it was kept: the old rule
}

}  // namespace hydrofrac::coupler
