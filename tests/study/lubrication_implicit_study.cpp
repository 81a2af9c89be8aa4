// configs/kgd_verification_lubrication_implicit.toml as shipped (water's bulk modulus, the Newton
// solid, serial-implicit IQN-ILS, the fluid anticipating the solid and lagging at zero pressure;
// 0.6 s in windows of 1 ms) against the KGD reference at the scene's own K = 4.12
// (scripts/compare_kgd.py at the solid's volume), every window past the cohesive transient
// (l_K(V) >= a0 + 2 l_cz, as the LB's test): the LEFM-equivalent half-length, the wellbore
// opening and the wellbore pressure within 2 % (issue 14's goal; the shares measured apart on
// this solid — mesh stiffness 1.36 %, the tip-force criterion's K 1.3 % — sum to 1.8 % on l and
// w0, 2.2 % on p: tests/integration/kgd_verification_test.cpp). Measured 2026-12-22 from
// breakdown to 0.38 s on windows sampled every 10-20: l -0.55..-0.10 %, w0 +0.00..+0.51 %, p0
// +0.84..+1.81 %.
//
// The mean pressure is printed, not asserted: it is low by about the share of the wetted length
// in lagging cells at zero pressure (2-6 tip cells: 1.7-3.3 %; measured -0.5..-4.7 %), a lag the
// no-lag reference does not have (docs/lubrication.md). Every window converged is not asserted
// either: a few accept at the 30-iteration cap (measured 2 of the first 250).
//
// Slow: ~40 min on 2 cores alone, most of it the Newton solid stalling inside single coupling
// iterations (docs/lubrication.md). Label `study`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(LubricationImplicitStudy, WaterInTheGelKgdIsWithinTwoPercentOfTheReferenceInLengthOpeningAndWellborePressure) {
  const std::string scene = read_config("kgd_verification_lubrication_implicit.toml");
  const std::string result = run_to_result(scene, "lubrication_implicit_study", 4800);
  const KgdComparison c = compare_with_toughness_solution(result, scene);
  const ReferenceComparison r = compare_with_reference(result);
  const H5Reader h5(result);
  const auto iterations = h5.column("history/coupler/iterations");
  std::printf("[ study    ] %.2f coupling iterations a window, %.0f s\n",
              std::accumulate(iterations.begin(), iterations.end(), 0.0) / iterations.size(),
              h5.number_attribute("wall_s"));
  std::size_t compared = 0;
  double mean_lo = INFINITY, mean_hi = -INFINITY;
  for (std::size_t i = 0; i < r.time_s.size(); ++i) {
    if (r.vertex_length_m[i] < c.transient_end_m) continue;
    ++compared;
    EXPECT_LE(std::abs(r.length_error[i]), 0.02) << "t = " << r.time_s[i];
    EXPECT_LE(std::abs(r.opening_error[i]), 0.02) << "t = " << r.time_s[i];
    EXPECT_LE(std::abs(r.wellbore_pressure_error[i]), 0.02) << "t = " << r.time_s[i];
    mean_lo = std::min(mean_lo, r.mean_pressure_error[i]), mean_hi = std::max(mean_hi, r.mean_pressure_error[i]);
  }
  std::printf("[ study    ] %zu windows compared; mean pressure %+.2f..%+.2f %% (printed: the lag)\n", compared,
              100 * mean_lo, 100 * mean_hi);
  EXPECT_GE(compared, 100u);
}

}  // namespace
}  // namespace hydrofrac::testing
