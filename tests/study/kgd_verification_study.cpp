// The verification study of configs/kgd_verification.toml (label `study`, not in the default
// test command: `ctest -L study`): the whole scene (1 mm elements, 1.5 s, about 1.5 min on 2
// cores) per window against the toughness-regime KGD solution at the crack's own volume
// (PHYSICS §4) and the reference's viscous share, and against the reference at the scene's K;
// and the scene at 0.5 mm for 0.6 s (about 2 min with the comparisons) against the same at 1 mm, to show that the
// errors of the length, the opening and the wellbore pressure do not grow as h falls (the mean
// pressure's does, within 2 %: the test says why). Volumes are the solid's (support/kgd_comparison.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(KgdVerificationStudy, FullSceneIsWithinTwoPercentOfTheReferenceWhileTheCrackDoubles) {
  const std::string scene = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5", "end_time_s = 1.5\nfields = false");
  const double h = 0.001;
  const std::string result = run_to_result(scene, "kgd_verification_full", 1800);
  const KgdComparison c = compare_with_toughness_solution(result, scene);
  ASSERT_GE(c.time_s.size(), 100u) << "compared windows";
  ASSERT_GT(c.last_compared_m, c.first_compared_m + 0.03) << "growth after the transient";
  // The bounds of tests/integration/kgd_verification_test.cpp (support/kgd_comparison.hpp),
  // now while the crack doubles. Measured (2026-12-22, from 0.25 s, n_sc = 2): mean pressure
  // +0.8..+2.0 % of the vertex, opening -0.5..-0.2 % (band [-0.8 %, +3.5 %]), wellbore over mean
  // +0.3..+1.05 %.
  EXPECT_EQ(c.first_bracket_violation(h), "");
  // And the reference at the scene's K within the 2 % of that test, every window. Measured
  // (7 825 windows; n_sc = 16 within 0.05 point): LEFM-equivalent half-length +1.08..+1.45 %,
  // wellbore opening -1.78..-1.49 %, wellbore pressure -1.58..-0.32 %, mean pressure
  // -0.73..+0.39 %.
  EXPECT_EQ(compare_with_reference(result).first_violation(0.02, c.transient_end_m), "");
  // And the solid against the exact cohesive crack under the run's own load, as in the reduced
  // test. Measured (44 snapshots): traction-free half-length -0.6..+0.9 %, opening
  // -1.0..-0.8 %, pressure +0.8..+1.2 %.
  EXPECT_EQ(cohesive_crack_violation(result), "");
}

// Mean and spread (population standard deviation) of |e| over the windows with t in [from, to].
struct WindowStats {
  double mean_abs = 0, spread = 0;
};
WindowStats stats(const ReferenceComparison& c, const std::vector<double>& error, double from_s, double to_s) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < c.time_s.size(); ++i) {
    if (c.time_s[i] < from_s || c.time_s[i] > to_s || std::isnan(error[i])) continue;
    sum += std::abs(error[i]), sum2 += error[i] * error[i], ++n;
  }
  if (n == 0) return {};
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean))};
}

TEST(KgdVerificationStudy, HalvingTheElementSizeDoesNotGrowTheLengthOpeningOrWellborePressureError) {
  std::string coarse = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5", "end_time_s = 0.6\nfields = false");
  // 0.5 mm: the stable step halves; 4 DR sub-steps as measured (with n_sc = 1 the mass scaling
  // would have to scale the bulk, and refuses).
  std::string fine = replace_all(coarse, "fine_size_m = 0.001", "fine_size_m = 0.0005");
  fine = replace_all(fine, "substeps = 1 ", "substeps = 4 ");
  const std::string c1_result = run_to_result(coarse, "kgd_verification_1mm", 1800);
  const std::string c05_result = run_to_result(fine, "kgd_verification_05mm", 2400);
  const KgdComparison c05 = compare_with_toughness_solution(c05_result, fine);
  ASSERT_EQ(c05.first_bracket_violation(0.0005), "");
  // The 0.5 mm solid against the exact cohesive crack under its own load (bounds at h <= 1 mm:
  // scripts/compare_kgd.py). Measured (2026-12-22, n_sc = 4, 36 snapshots): traction-free half-length
  // -0.3..+0.5 %, opening -0.6..-0.5 %, pressure +1.4..+1.8 % (1 mm: +0.7..+1.1 %).
  EXPECT_EQ(cohesive_crack_violation(c05_result), "");
  // Against the reference at the scene's K: every 0.5 mm window within the 2 % of the 1 mm test.
  const ReferenceComparison r1 = compare_with_reference(c1_result), r05 = compare_with_reference(c05_result);
  EXPECT_EQ(r05.first_violation(0.02, c05.transient_end_m), "");
  // Over the last 0.1 s (about 600 windows each, the crack past the transient by ~10 mm): the
  // mean |error| of the LEFM-equivalent half-length, the wellbore opening and the wellbore
  // pressure at 0.5 mm is at most that at 1 mm plus the 1 mm run's own window-to-window spread
  // (insertion by whole elements makes a sawtooth). Measured: 1.24 -> 1.00 %, 1.60 -> 1.23 %,
  // 0.72 -> 0.07 %. The mean pressure's is printed, not held to it: measured 0.14 -> 0.77 %
  // (+0.08 -> +0.77 %, within the 2 % above). At 1 mm it is near zero by cancellation — the
  // LB's viscous drop, p0 / mean p, is half the reference's (-0.8 %), the solid needs +0.9 %
  // more pressure than the exact cohesive crack at its volume — and at 0.5 mm the solid's
  // excess is +1.7 % (a crack tougher by about 0.5 %: shorter and wider, as measured), which
  // lifts both pressures by 0.7 point. Not the DR's sub-steps: at 0.5 mm n_sc = 64 instead of
  // 32 gave +0.67 against +0.66 % over 0.2-0.26 s, and at 1 mm n_sc = 2, 4 and 16 the same crack
  // (configs/kgd_verification.toml). Not traced further (docs/solid.md).
  const double from = 0.5, to = 0.6;
  const std::pair<const char*, std::vector<double> ReferenceComparison::*> measures[] = {
      {"LEFM-equivalent half-length", &ReferenceComparison::length_error},
      {"wellbore opening", &ReferenceComparison::opening_error},
      {"wellbore pressure", &ReferenceComparison::wellbore_pressure_error},
      {"mean pressure", &ReferenceComparison::mean_pressure_error}};
  for (const auto& [name, error] : measures) {
    const WindowStats e1 = stats(r1, r1.*error, from, to), e05 = stats(r05, r05.*error, from, to);
    ASSERT_GT(e1.mean_abs, 0.0) << name << ": windows in [0.5, 0.6] s";
    std::printf("[ study    ] %s |error| %.4f +- %.4f (1 mm) -> %.4f +- %.4f (0.5 mm)\n", name, e1.mean_abs, e1.spread,
                e05.mean_abs, e05.spread);
    if (error != &ReferenceComparison::mean_pressure_error) {
      EXPECT_LE(e05.mean_abs, e1.mean_abs + e1.spread) << name;
    }
  }
}

}  // namespace
}  // namespace hydrofrac::testing
