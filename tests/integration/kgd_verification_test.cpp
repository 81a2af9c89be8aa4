// configs/kgd_verification.toml, reduced to 1 mm elements along the path and 0.6 s (about
// 1.5 min on 2 cores), against the toughness-regime KGD solution at the crack's own volume
// (PHYSICS §4), once the crack has grown past the notch by two process-zone lengths. The full
// scene (0.5 mm, 1.5 s) is the verification study tests/study/kgd_verification_study.cpp.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(KgdVerification, TipForceRealDensityAndAWideDomainBringTheMeanPressureToTheReference) {
  // The scene with the three changes that remove its pressure excess (tip-force insertion, the
  // real density, a 4 m square; kgd_comparison.hpp), for 0.45 s: about 2 min on 2 cores.
  const std::string scene = accurate_kgd_verification_scene(0.45);
  const double h = 0.001;
  const KgdComparison c = compare_with_toughness_solution(run_to_result(scene, "kgd_verification_accurate", kLongestRunWaitS), scene);
  ASSERT_GE(c.time_s.size(), 20u) << "compared windows";
  ASSERT_GT(c.last_compared_m, c.first_compared_m + 0.005) << "growth after the transient";
  // Mean fluid pressure against the toughness vertex p_K = K_Ic / sqrt(pi l_K(V)), per window.
  // Expected: the reference at this scene's K = 4.12 (scripts/kgd_reference.py, an independent
  // collocation solution, docs/kgd-reference.md) has its mean pressure 1.6 % above the vertex.
  // Allowed about it: the tip-force criterion's apparent toughness at 1 mm, K_V within 1.3 % of
  // K_Ic in the solid alone (LefmPrenotch, docs/solid.md), which at a fixed volume moves p by
  // 4/3 of that (p ~ K^(4/3) V^(-1/3)) either way; and the mesh's stiffness (the T3 mesh opens
  // 1.3 % less than Sneddon's crack, docs/results.md), which raises p at a fixed volume by 1/3
  // of it. Measured +0.4..+1.4 %; the nodal criterion gives +14..+17 %, the 10x pseudo-density
  // +7 %, the 1 m square +2..+7 % growing with the crack.
  const double viscous = 0.016, criterion = 4.0 / 3.0 * 0.013, mesh = 0.013 / 3.0;
  for (std::size_t i = 0; i < c.time_s.size(); ++i) {
    const double l = c.vertex_length_m[i];
    EXPECT_GE(c.mean_pressure_error[i], viscous - criterion) << "t = " << c.time_s[i];
    EXPECT_LE(c.mean_pressure_error[i], viscous + criterion + mesh) << "t = " << c.time_s[i];
    // The LEFM crack of the same volume ends inside the process zone: between the traction-free
    // half-length and the half span, each known to one element (measured: 3 and 5 elements
    // inside).
    EXPECT_GE(l, c.traction_free_half_length_m[i] - h) << "t = " << c.time_s[i];
    EXPECT_LE(l, c.half_span_m[i] + h) << "t = " << c.time_s[i];
    // Wellbore opening: the tolerance of the reduced test above, at this window's length.
    EXPECT_LE(std::abs(c.opening_error[i]), c.process_zone_m / l + KgdComparison::kT3OpeningError) << "t = " << c.time_s[i];
    if (HasFailure()) break;  // one window's message, not thousands
  }
}

}  // namespace
}  // namespace hydrofrac::testing
