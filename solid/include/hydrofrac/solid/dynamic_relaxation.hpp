#pragma once
// Dynamic relaxation (paper eqs. 1-2; Underwood 1983; PHYSICS §3): the static problem
// K u = f solved as the damped motion M a + c M v + f_int = f_ext by central differences,
//
//   v^{n+1/2} = ((2 - c h) v^{n-1/2} + 2 h M^-1 r^n) / (2 + c h),   u^{n+1} = u^n + h v^{n+1/2},
//
// with lumped masses and mass-proportional damping c. Two damping modes:
//   * Fixed: c given (or estimated once from the Rayleigh quotient of the first response);
//   * Adaptive (Underwood): c = 2 omega_min re-estimated every iteration from the Rayleigh
//     quotient of the current displacement, omega^2 ~ u.f_int(u) / u.M u, which converges in
//     far fewer iterations when the load or the stiffness changes.
// The step h must not exceed SolidModel::stable_time_step(): a larger one is an error that
// names both numbers.
#include <cstdint>

#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

enum class Damping { Fixed, Adaptive };

struct RelaxationSettings {
  double dt_s = 0;              // DR step; 0 = the stable step
  Damping damping = Damping::Adaptive;
  double damping_per_s = 0;     // Fixed mode: c; 0 = estimate once from the first iterations
  double tolerance = 1e-4;      // on ||r|| / max(||f_ext||, ||f_int||)
};

struct RelaxationResult {
  std::uint64_t iterations = 0;
  double residual = 0;          // relative, after the last iteration
  bool converged = false;
  double damping_per_s = 0;     // last c used
};

class DynamicRelaxation {
 public:
  DynamicRelaxation(SolidModel& model, RelaxationSettings settings);

  // Exactly `steps` iterations (the coupled schedule's n_sc), then the residual.
  RelaxationResult run(std::uint64_t steps);
  // Until the residual is at most `tolerance` (default: the settings'), at most `max_steps`.
  RelaxationResult run_until_converged(std::uint64_t max_steps, double tolerance = -1);

  double time_step() const { return dt_; }
  // The damping c in use (carried through checkpoints and restarts: the next estimate may
  // fall back on it).
  double damping_per_s() const { return damping_; }
  void set_damping_per_s(double c) { damping_ = c; }
  // The model's topology or masses changed (insertion): re-check the step, keep velocities.
  void model_changed();

 private:
  RelaxationResult iterate(std::uint64_t max_steps, bool stop_at_tolerance, double tolerance);
  double estimate_damping(const Forces& f) const;

  SolidModel& model_;
  RelaxationSettings settings_;
  double dt_ = 0;
  double damping_ = 0;
  Forces forces_;
};

}  // namespace hydrofrac::solid
