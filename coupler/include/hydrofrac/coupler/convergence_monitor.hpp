#pragma once
// The convergence checks of DESIGN §4 that the coupler enforces after every advance: the
// solid residual against the scene tolerance (warn or stop, per coupling.on_unconverged), and
// for every participant: no non-finite residual or interface scalar ever passes silently.
#include <cstdint>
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

  // Throws ConvergenceError on a non-finite value, or on a residual above tolerance when the
  // policy is "error"; otherwise counts (and warns about the first few) unconverged advances.
  void check(const ParticipantReport& report, const Window& window);

  std::uint64_t unconverged() const { return unconverged_; }
  double max_residual() const { return max_residual_; }

 private:
  CouplingSettings settings_;
  std::uint64_t unconverged_ = 0;
  double max_residual_ = 0;
};

}  // namespace hydrofrac::coupler
