// configs/kgd_verification_lubrication_implicit.toml as shipped (water's bulk modulus, the Newton
// solid, serial-implicit IQN-ILS, the fluid anticipating the solid and lagging at zero pressure;
// 0.6 s in windows of 1 ms) against the KGD reference at the scene's own K = 4.12
// (scripts/compare_kgd.py at the solid's volume), every window past the cohesive transient
// (l_K(V) >= a0 + 2 l_cz, as the LB's test): the LEFM-equivalent half-length, the wellbore
// opening and the wellbore pressure within 2 % (issue 14's goal; the shares measured apart on
// this solid — mesh stiffness 1.36 %, the tip-force criterion's K 1.3 % — sum to 1.8 % on l and
// w0, 2.2 % on p: tests/integration/kgd_verification_test.cpp), in every window whose coupling
// iteration converged — an accepted unconverged window (max_iterations reached) is not the
// coupled solution; those are bounded instead, at most 5 % of the windows. Measured 2026-12-22
// with the scene's solid.newton.max_iterations = 15 (0.6 s, 368 windows from 0.218 s): l
// -0.61..-0.21 %, w0 +0.15..+0.58 %, p0 +1.11..+1.95 % in the converged windows; the 15
// unconverged ones among them +1.24..+2.04 % in p0; 18 of 600 windows unconverged (3 %). (With
// Newton's default 50: 391 windows from 0.207 s, l -0.84..+0.21 %, w0 -0.29..+0.89 %, p0
// +0.26..+1.89 %, 12 unconverged.)
//
// The mean pressure is printed, not asserted: it is low by about the share of the wetted length
// in lagging cells at zero pressure (2-6 tip cells: 1.7-3.3 %; measured -0.5..-4.7 %), a lag the
// no-lag reference does not have (docs/lubrication.md; measured -5.1..-0.4 %, -7.2..-0.4 % with
// Newton's default 50 iterations).
//
// Slow: 24 min on 2 cores (1 450 s, 2026-12-22, partly beside other runs; 2 372 s alone before
// the scene cut Newton at 15 iterations), most of it the Newton solid stalling inside single
// coupling iterations (docs/lubrication.md). Label `study`.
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
  const auto converged = h5.column("history/coupler/converged");
  const auto time = h5.column("history/time_s");
  const double unconverged = static_cast<double>(std::count(converged.begin(), converged.end(), 0.0));
  std::printf("[ study    ] %.0f of %zu windows unconverged\n", unconverged, converged.size());
  EXPECT_LE(unconverged, 0.05 * static_cast<double>(converged.size()));
  std::printf("[ study    ] %.2f coupling iterations a window, %.0f s\n",
              std::accumulate(iterations.begin(), iterations.end(), 0.0) / iterations.size(),
              h5.number_attribute("wall_s"));
  std::size_t compared = 0;
  double mean_lo = INFINITY, mean_hi = -INFINITY;
  for (std::size_t i = 0; i < r.time_s.size(); ++i) {
    if (r.vertex_length_m[i] < c.transient_end_m) continue;
    const std::size_t row = static_cast<std::size_t>(
        std::min_element(time.begin(), time.end(),
                         [&](double a, double b) { return std::abs(a - r.time_s[i]) < std::abs(b - r.time_s[i]); }) -
        time.begin());
    if (converged[row] == 0) continue;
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
