// The verification study of configs/kgd_verification.toml (label `study`, not in the default
// test command: `ctest -L study`): the whole scene (1 mm elements, 1.5 s, about 7-10 min on 2
// cores) per window against the toughness-regime KGD solution at the crack's own volume
// (PHYSICS §4) and the reference's viscous share; and the scene at 0.5 mm for 0.6 s (about
// 13 min) against the same at 1 mm, to show that the error does not grow as h falls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(KgdVerificationStudy, FullSceneHasTheReferenceMeanPressureAndItsLengthInsideTheProcessZone) {
  const std::string scene = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5", "end_time_s = 1.5\nfields = false");
  const double h = 0.001;
  const std::string result = run_to_result(scene, "kgd_verification_full", 1800);
  const KgdComparison c = compare_with_toughness_solution(result, scene);
  ASSERT_GE(c.time_s.size(), 100u) << "compared windows";
  ASSERT_GT(c.last_compared_m, c.first_compared_m + 0.03) << "growth after the transient";
  // The bounds of tests/integration/kgd_verification_test.cpp (support/kgd_comparison.hpp),
  // now while the crack doubles. Measured: mean pressure +0.4..+1.5 % of the vertex, opening
  // -0.0..+0.4 % (band [-0.8 %, +3.5 %]).
  EXPECT_EQ(c.first_bracket_violation(h), "");
  // And the solid against the exact cohesive crack under the run's own load, as in the reduced
  // test. Measured (44 snapshots compared): traction-free half-length +0.5..+2.1 %, opening
  // -0.2..-0.4 %, pressure +0.2..+0.8 %.
  EXPECT_EQ(cohesive_crack_violation(result), "");
}

// Mean and spread (population standard deviation) of |e| over the windows with t in [from, to].
struct WindowStats {
  double mean_abs = 0, spread = 0;
};
WindowStats stats(const KgdComparison& c, const std::vector<double>& error, double shift, double from_s, double to_s) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < c.time_s.size(); ++i) {
    if (c.time_s[i] < from_s || c.time_s[i] > to_s) continue;
    const double e = error[i] - shift;
    sum += std::abs(e), sum2 += e * e, ++n;
  }
  if (n == 0) return {};
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean))};
}

TEST(KgdVerificationStudy, HalvingTheElementSizeDoesNotGrowTheError) {
  std::string coarse = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5", "end_time_s = 0.6\nfields = false");
  // 0.5 mm: twice the DR sub-steps for the halved stable step.
  std::string fine = replace_all(coarse, "fine_size_m = 0.001", "fine_size_m = 0.0005");
  fine = replace_all(fine, "substeps = 16", "substeps = 32");
  const KgdComparison c1 = compare_with_toughness_solution(run_to_result(coarse, "kgd_verification_1mm", 1800), coarse);
  const std::string c05_result = run_to_result(fine, "kgd_verification_05mm", 2400);
  const KgdComparison c05 = compare_with_toughness_solution(c05_result, fine);
  ASSERT_EQ(c05.first_bracket_violation(0.0005), "");
  // The 0.5 mm solid against the exact cohesive crack under its own load (bounds at h <= 1 mm:
  // scripts/compare_kgd.py). Measured: traction-free half-length +0.8..+1.6 %, opening
  // +0.05..+0.17 %, pressure +1.0..+1.3 %.
  EXPECT_EQ(cohesive_crack_violation(c05_result), "");
  // Over the last 0.1 s (about 600 windows each, the crack past the transient by ~10 mm): the
  // mean |error| of the mean pressure and of the wellbore opening (each against the vertex
  // plus the reference's viscous share, i.e. against the reference) at 0.5 mm is at most that at 1 mm plus the 1 mm run's own
  // window-to-window spread (insertion by whole elements makes a sawtooth). Measured: mean
  // pressure 0.44 % -> 0.24 %, opening 1.07 % -> 0.69 % (against the reference at K = 4.12).
  const double from = 0.5, to = 0.6, viscous = KgdComparison::kViscousMeanPressure;
  const WindowStats p1 = stats(c1, c1.mean_pressure_error, viscous, from, to);
  const WindowStats p05 = stats(c05, c05.mean_pressure_error, viscous, from, to);
  const WindowStats w1 = stats(c1, c1.opening_error, KgdComparison::kViscousOpening, from, to);
  const WindowStats w05 = stats(c05, c05.opening_error, KgdComparison::kViscousOpening, from, to);
  ASSERT_GT(p1.mean_abs, 0.0) << "windows in [0.5, 0.6] s";
  std::printf("[ study    ] mean pressure |error| %.4f (1 mm) -> %.4f (0.5 mm); opening %.4f -> %.4f\n", p1.mean_abs,
              p05.mean_abs, w1.mean_abs, w05.mean_abs);
  EXPECT_LE(p05.mean_abs, p1.mean_abs + p1.spread);
  EXPECT_LE(w05.mean_abs, w1.mean_abs + w1.spread);
}

}  // namespace
}  // namespace hydrofrac::testing
