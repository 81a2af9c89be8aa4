#pragma once
// Detects the explicit schemes' instability from interface data alone. With a fluid stiffer
// than the crack is compliant (r = K C / V > 1; docs/reference-problem.md) the loads the
// fluid returns overshoot by a factor of about r each window, alternating in sign: the mean
// wall pressure's window-to-window change flips sign and grows. A run in which it does so in
// kWindows successive windows, each by at least kGrowth, is stopped with the cause named
// instead of running on to a blow-up; a strongly unstable run (r >> 1) breaks a solver within
// a few windows (walls cross), and that failure is then reported with the instability as its
// cause. Acoustic ringing of an LB fluid alternates too, but decays or stays bounded.
//
// A swing counts towards the verdict only once it is at least kSignificantChange of the mean
// pressure: the window-to-window noise of a stable run (the LB's ringing, insertions; 1e-4 of
// the mean in kgd_verification) forms four alternating swings each 1.5x the last by chance
// (measured: a stable 0.54 s run stopped at a 0.67 Pa swing of 2154 Pa), while an unstable run's
// swing grows by about r per window and passes the floor a few windows later.
#include <cstdint>
#include <string>

#include "hydrofrac/messages/protocol.hpp"
#include "hydrofrac/messages/state_file.hpp"

namespace hydrofrac::coupler {

class ExplicitStabilityWatch {
 public:
  static constexpr int kWindows = 4;
  static constexpr double kGrowth = 1.5;
  static constexpr double kSignificantChange = 0.01;  // of |mean pressure|
  static constexpr double kViolentSwing = 0.1;        // of |mean pressure|

  explicit ExplicitStabilityWatch(std::string scheme) : scheme_(std::move(scheme)) {}
  // After each window, with the loads the fluid returned; throws ConvergenceError.
  void check(const protocol::WallLoads& loads, std::uint64_t step, double t_s);
  // A participant failed (threw) in a window: if the pressure swung with growing amplitude in
  // one of the last three windows — two or more such swings in a row up to the failure, or one
  // of at least kViolentSwing of the pressure — the failure is the instability's symptom —
  // throws a ConvergenceError naming it and quoting the participant; otherwise rethrows.
  [[noreturn]] void participant_failed(std::uint64_t step, double t_s) const;
  // Restart files.
  void save(protocol::StateWriter& w, const std::string& key) const;
  void load(const protocol::StateReader& r, const std::string& key);

 private:
  std::string explain(std::uint64_t step, double t_s) const;
  std::string scheme_;
  // The pressure before the first window counts as zero: a first answer that overshoots
  // (an incompressible fluid under an explicit scheme) is then already a swing.
  bool have_mean_ = true, have_change_ = false;
  double mean_pa_ = 0, change_pa_ = 0;
  int growing_ = 0;
  int since_growth_ = 1000;  // windows since the last significant growing swing
  double last_growth_relative_ = 0;  // that swing over the mean pressure
};

}  // namespace hydrofrac::coupler
