#pragma once
// The convergence checks of DESIGN §4 that the coupler enforces after every advance: the
// solid residual against the scene tolerance (warn or stop, per coupling.on_unconverged), and
// for every participant: no non-finite residual or interface scalar ever passes silently; and
// a participant that stays unconverged in most recent windows stops the run under "warn" too.
#include <cstdint>
#include <deque>
#include <map>
#include <string>

#include "hydrofrac/coupler/coupling_scheme.hpp"

namespace hydrofrac::coupler {

class ConvergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConvergenceMonitor {
 public:
  explicit ConvergenceMonitor(const CouplingSettings& settings) : settings_(settings) {}

  // Throws ConvergenceError on a non-finite value, on a residual above tolerance when the
  // policy is "error", or when a participant was unconverged in more than
  // coupling.max_unconverged_share of the last kPersistenceWindows windows; otherwise counts
  // (and warns about the first few) unconverged advances.
  void check(const ParticipantReport& report, const Window& window);

  static constexpr std::size_t kPersistenceWindows = 40;

  std::uint64_t unconverged() const { return unconverged_; }
  double max_residual() const { return max_residual_; }
  // Restart files: the counts and each participant's recent windows.
  void save(protocol::StateWriter& w) const;
  void load(const protocol::StateReader& r);

 private:
  CouplingSettings settings_;
  std::uint64_t unconverged_ = 0;
  double max_residual_ = 0;
  std::map<std::string, std::deque<bool>> recent_;  // per participant: unconverged in the last windows
};

}  // namespace hydrofrac::coupler
