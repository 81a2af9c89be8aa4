#pragma once
// The closed-form answer of the reference coupled problem (configs/reference_slot.toml):
//   V = V0 + C p,  dp/dt = K (Q - dV/dt) / V   =>   (V0 + K C) p + C p^2 / 2 = K Q t.
#include <cmath>

namespace hydrofrac::testing {

struct ReferenceProblem {
  double length_m = 1.0;
  double opening_m = 1e-3;
  double compliance_m_per_pa = 5e-10;
  double bulk_modulus_pa = 1e6;
  double injection_rate_m2_per_s = 1e-3;

  double pressure_pa(double t_s) const {
    const double V0 = length_m * opening_m, C = length_m * compliance_m_per_pa;
    const double b = V0 + bulk_modulus_pa * C;
    // Root of C/2 p^2 + b p - K Q t = 0, written to avoid cancellation for small t.
    const double c = bulk_modulus_pa * injection_rate_m2_per_s * t_s;
    return 2.0 * c / (b + std::sqrt(b * b + 2.0 * C * c));
  }

  // Leading-order global error of a first-order implicit step of dt over [0, T], relative to
  // p(T): the pressure is concave, and a backward step's error accumulates to
  // (dt / 2) (p'(0) - p'(T)), with p' = K Q / (V0 + K C + C p) from the closed form.
  double implicit_time_error(double dt_s, double end_time_s) const {
    const double V0 = length_m * opening_m, C = length_m * compliance_m_per_pa;
    const double b = V0 + bulk_modulus_pa * C, KQ = bulk_modulus_pa * injection_rate_m2_per_s;
    const double rate_start = KQ / b, rate_end = KQ / (b + C * pressure_pa(end_time_s));
    return 0.5 * dt_s * (rate_start - rate_end) / pressure_pa(end_time_s);
  }
};

}  // namespace hydrofrac::testing
