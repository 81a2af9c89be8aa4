#pragma once
// Drives one PPR integration point along a straight separation path and integrates the work of
// its tractions; shared by the PPR verification test and the error-against-run-time study.
#include "hydrofrac/solid/ppr_law.hpp"

namespace hydrofrac::solid::testing {

// Penalty 1e4 x sigma / dn: the initial linear branch ends at dn / 1e4, which changes the work
// to failure by about alpha / 2e4 of phi (0.01 %).
inline double ppr_penalty(const FractureProperties& p) { return 1e4 * p.sigma_max_pa / p.normal_final_width_m(); }

// Work of the tractions along a straight path from (0, 0) to (dn_end, dt_end) in `steps`
// increments, trapezoid rule, with the history carried along (accepted at every step).
inline double work_along(const PprLaw& law, double dn_end, double dt_end, int steps = 200000) {
  CohesiveHistory h;
  double work = 0, tn_prev = 0, tt_prev = 0;
  for (int i = 1; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    const CohesiveState st = law.evaluate(s * dn_end, s * dt_end, h);
    work += 0.5 * (st.normal_pa + tn_prev) * dn_end / steps + 0.5 * (st.tangential_pa + tt_prev) * dt_end / steps;
    tn_prev = st.normal_pa;
    tt_prev = st.tangential_pa;
    h = st.history;
  }
  return work;
}

}  // namespace hydrofrac::solid::testing
