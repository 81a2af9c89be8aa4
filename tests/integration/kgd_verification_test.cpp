// configs/kgd_verification.toml (1 mm elements along the path) for 0.45 s, about 50 s on 2
// cores (the run 16 s, the comparisons the rest), against the toughness-regime KGD solution at the crack's own volume (PHYSICS §4) and
// the reference's viscous share at the scene's K, and against that reference itself, once the
// crack has grown past the notch by two process-zone lengths. The volume is the solid's
// small-strain crack volume (support/kgd_comparison.hpp says why). The whole scene (1.5 s) and
// the same at 0.5 mm are the verification study tests/study/kgd_verification_study.cpp.
#include <gtest/gtest.h>

#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(KgdVerification, ReducedSceneIsWithinTwoPercentOfTheReferenceInLengthOpeningAndPressure) {
  const std::string scene = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5", "end_time_s = 0.45\nfields = false");
  const double h = 0.001;
  const std::string result = run_to_result(scene, "kgd_verification_reduced", kLongestRunWaitS);
  const KgdComparison c = compare_with_toughness_solution(result, scene);
  // The crack must have grown well past the transient for the comparison to mean anything.
  ASSERT_GE(c.time_s.size(), 20u) << "compared windows";
  ASSERT_GT(c.last_compared_m, c.first_compared_m + 0.005) << "growth after the transient";
  // Per window, the bounds argued in support/kgd_comparison.hpp: the wellbore pressure over the
  // mean pressure within [0, +2.0 %] (the reference's +1.6 % and the cell weighting; measured
  // +0.6..+1.0 %, the source cells' own +4.4..+5.2 %), mean pressure within
  // [-0.1 %, +4.1 %] of the vertex (the reference's +1.6 %, the LB's cell weighting, the
  // criterion's and the mesh's share);
  // l_K(V) between the traction-free half-length and the half span (+-h); the wellbore
  // opening within [-0.8 %, +3.5 %] of the vertex (the reference's +1.3 %, the mesh's and the
  // criterion's share). Measured (2026-12-22, from 0.25 s, n_sc = 2): mean pressure +1.1..+2.0 % (at the
  // fluid's volume +0.4..+1.4 %; the nodal criterion +14..+17 %, a 10x pseudo-density +7 %, a
  // 1 m square +2..+3.4 % by 0.45 s and +7 % by 1.5 s), l_K(V) 4-5 elements beyond the
  // traction-free half-length and 5-6 inside the half span, opening -0.4..-0.2 %, wellbore over
  // mean +0.5..+1.05 %.
  EXPECT_EQ(c.first_bracket_violation(h), "");
  // Against the reference at the scene's K, every window past the same transient: within the
  // issue's goal of 2 % on l, w0 and p. The shares measured apart sum to about that at 1 mm: the
  // mesh's stiffness (1.36 %: l +0.9 %, w0 -0.9 %, p +0.45 %) and the criterion's K error
  // (1.3 %: l and w0 +-0.87 %, p +-1.73 %), 1.8 % on l and w0, 2.2 % on p; the test holds p to
  // 2 % too. Measured (n_sc = 2; n_sc = 16 within 0.05 point): LEFM-equivalent half-length
  // +1.08..+1.32 %, wellbore opening -1.70..-1.49 %, wellbore pressure -1.35..-0.32 %, mean
  // pressure -0.51..+0.38 %.
  const ReferenceComparison r = compare_with_reference(result);
  EXPECT_EQ(r.first_violation(0.02, c.transient_end_m), "");
  // The solid alone, against the exact cohesive crack (same E', PPR law, notch and volume)
  // under this run's own wall pressure, snapshot by snapshot once the crack has failed past the
  // notch: traction-free half-length within [-0.9 % - 0.8 h/l, +1.7 % + 0.2 h/l], wellbore
  // opening within [-1.7 %, +0.9 %], the pressure the crack needs within [-1.7 %, +2.6 %] (the
  // mesh's stiffness, between 0 and its 1.36 % at 1 mm, the criterion's 1.3 % in K, a facet's
  // Gauss points, the LB's cell weighting: scripts/compare_kgd.py), at the solid's volume.
  // Measured on the thinned mesh (2026-12-22, n_sc = 2), 30 snapshots: -0.97..+0.79 % (the
  // insertion sawtooth), -0.99..-0.66 %, +0.66..+1.32 % (at the fluid's volume, n_sc = 16:
  // +0.3..+2.16 % against an upper bound of +2.19 %, -0.2..-0.4 %, +0.2..+0.7 %: the volume's
  // 1.6 % shift in l, w0, p).
  EXPECT_EQ(cohesive_crack_violation(result), "");
}

}  // namespace
}  // namespace hydrofrac::testing
