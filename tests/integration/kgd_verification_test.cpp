// configs/kgd_verification.toml, reduced to 1 mm elements along the path and 0.6 s (about
// 1.5 min on 2 cores), against the toughness-regime KGD solution at the crack's own volume
// (PHYSICS §4), once the crack has grown past the notch by two process-zone lengths. The full
// scene (0.5 mm, 1.5 s) is the verification study tests/study/kgd_verification_study.cpp.
#include <gtest/gtest.h>

#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(KgdVerification, ReducedSceneMatchesTheToughnessSolutionAfterTheCohesiveTransient) {
  std::string scene = replace_all(read_config("kgd_verification.toml"), "fine_size_m = 0.0005", "fine_size_m = 0.001");
  scene = replace_all(scene, "end_time_s = 1.5", "end_time_s = 0.6\nfields = false");
  const double h = 0.001;
  const KgdComparison c = compare_with_toughness_solution(run_to_result(scene, "kgd_verification_reduced", kLongestRunWaitS), scene);
  // The crack must have grown well past the transient for the comparison to mean anything.
  ASSERT_GE(c.time_s.size(), 20u) << "compared windows";
  ASSERT_GT(c.last_compared_m, c.first_compared_m + 0.005) << "growth after the transient";
  // Tolerances, from the scene's lengths at the smallest crack compared (l ~ 58 mm):
  // * half-length = half the tip-to-tip span of the inserted elements, which contains the
  //   process zone (up to l_cz = 3.9 mm longer than the LEFM crack) and advances one element
  //   at a time (h): (l_cz + h) / l = 8.5 %;
  // * wellbore opening: the cohesive tractions near the tip shift the volume towards the mouth
  //   by O(l_cz / l) = 6.8 %, plus the T3 opening error next to a crack tip (Sneddon, 20
  //   elements per half-length: 2.4 %, docs/error-vs-runtime.md; here >= 58): 9.2 %.
  // Measured: half-length -1.6..+0.7 %, opening +4.6..+6.5 %.
  EXPECT_EQ(c.first_violation(h), "") << "tolerances " << c.length_tolerance(h) << " / " << c.opening_tolerance();
}

}  // namespace
}  // namespace hydrofrac::testing
