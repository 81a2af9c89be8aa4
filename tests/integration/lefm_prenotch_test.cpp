// configs/lefm_prenotch.toml reduced to its first 12 windows (the notch before and at
// breakdown, about 40 s on 2 cores): the real solid (Newton, quasi-static) and the
// incompressible reference fluid under serial-implicit IQN-ILS, which no explicit scheme can
// couple. The growth phase and the apparent toughness: tests/study/lefm_prenotch_study.cpp.
// And the solid alone under volume control (configs/lefm_prenotch_solid.toml, reduced): the
// apparent toughness of the tip-force criterion against LEFM.
#include <gtest/gtest.h>

#include "support/kgd_comparison.hpp"
#include "support/lefm_prenotch.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(LefmPrenotch, ImplicitCouplingHoldsTheVolumeAndTheNotchFollowsItsCompliance) {
  const std::string scene = replace_all(read_config("lefm_prenotch.toml"), "end_time_s = 1.0e-3", "end_time_s = 1.2e-4");
  const LefmComparison c = compare_with_lefm(run_to_result(scene, "lefm_prenotch_reduced", 300), scene);
  ASSERT_EQ(c.windows, 12u);
  // The constraint: the fixed point is V = V0 + Q t exactly; the iteration stops at a
  // relative loads residual |y - x| <= 1e-5 |y|, which leaves the volume off by |y - x| / K_c
  // <= 1e-5 x 7.5e5 Pa / 1e6 Pa = 7.5e-6 at most (p stays below 7.5e5 Pa; measured 8e-15).
  EXPECT_LT(c.max_volume_error, 7.5e-6);
  // Linear elastic notch: p / V is constant up to the coupling's tolerance (loads_limit 1e-5,
  // accumulated over the windows: measured 8.5e-6 after 8).
  EXPECT_LT(c.compliance_drift, 2e-5);
  // Against LEFM, p = E' V / (2 pi a0^2): the mesh's own compliance error (the T3 mesh graded
  // from 1 mm away from the notch; measured +2.7 %, the same in the direct solve of the first
  // window) — 3 % bounds the discretisation, not the coupling.
  EXPECT_LT(c.pre_breakdown_error, 0.03);
  // Goal of the implicit-coupling issue: at most 8 iterations per window (measured 4.0).
  EXPECT_LE(c.mean_iterations, 8.0);
}

TEST(LefmPrenotch, TipForceCrackGrowsAtTheToughnessUnderVolumeControlInTheSolid) {
  // configs/lefm_prenotch_solid.toml (the solid alone, its crack volume rising at Q by volume
  // control inside its Newton solve; tip-force insertion, 2 mm elements) for its first 50
  // windows: growth from a0 = 0.1 m to ~0.14 m, a0 / l_ch = 20. LEFM: K = K_Ic while it grows.
  const std::string scene =
      replace_all(read_config("lefm_prenotch_solid.toml"), "end_time_s = 1.0e-3", "end_time_s = 5.0e-4");
  const LefmComparison c = compare_with_lefm(run_to_result(scene, "lefm_prenotch_solid_reduced", 600), scene);
  ASSERT_EQ(c.windows, 50u);
  // The mesh's own compliance, from the same scene with insertion off for 3 windows (the
  // tip-force crack grows from the first window, so the run itself has no window before growth).
  std::string elastic = replace_all(scene, "end_time_s = 5.0e-4", "end_time_s = 3.0e-5");
  elastic = replace_all(elastic, "[solid.insertion]", "[solid.insertion]\nenabled = false");
  const double compliance_error =
      compare_with_lefm(run_to_result(elastic, "lefm_prenotch_solid_elastic", 120), elastic).pre_breakdown_error;
  ASSERT_GT(compliance_error, 0.0);
  ASSERT_LT(compliance_error, 0.05) << "the T3 mesh at 2 mm (measured +3.8 %)";
  const double h = 0.002, l_ch = c.e_prime_pa * 20.0 / (4.6e6 * 4.6e6);
  ASSERT_GE(c.growth_windows, 40u) << "the crack grew in most windows";
  EXPECT_GT(c.growth_half_length_m.back(), c.notch_half_length_m + 10 * h) << "ten elements or more of growth";
  // Each growth window once the process zone has formed (a > a0 + 2 l_ch), K_V = p^(3/4) (E' V
  // / 2)^(1/4) pi^(1/4) against K_Ic, within the sum of: 3/4 of the mesh's pressure error at a
  // given volume; the sawtooth of growth on a grid (between insertions K rises while a stays,
  // by at most 3/4 of the LEFM drop 3/2 h / a of one element's growth at fixed volume); and
  // 1/4 of the volume the process zone's closing tractions take from an LEFM crack of the same
  // pressure, at most l_ch / a. Measured 0.975-1.01; the nodal criterion grows at 1.8 K_Ic here.
  ASSERT_EQ(c.growth_traction_free_half_length_m.size(), c.growth_half_length_m.size()) << "no traction-free span";
  std::size_t checked = 0;
  for (std::size_t i = 0; i < c.growth_k_volume.size(); ++i) {
    const double a = c.growth_half_length_m[i];
    if (a < c.notch_half_length_m + 2 * l_ch) continue;
    const double bound = 0.75 * compliance_error + 0.75 * 1.5 * h / a + 0.25 * l_ch / a;
    EXPECT_NEAR(c.growth_k_volume[i], 1.0, bound) << "growth window " << i << ", a = " << a;
    // The LEFM crack of the same volume and pressure ends inside the process zone: between the
    // traction-free half-length (the zone's inner end) and the half span (its outer end), each
    // known to one element.
    EXPECT_GE(c.growth_traction_free_half_length_m[i], c.notch_half_length_m * (1 - 1e-9)) << "the notch is traction-free";
    EXPECT_GE(c.growth_volume_half_length_m[i], c.growth_traction_free_half_length_m[i] - h) << "growth window " << i;
    EXPECT_LE(c.growth_volume_half_length_m[i], a + h) << "growth window " << i;
    ++checked;
  }
  EXPECT_GE(checked, 30u);
}

}  // namespace
}  // namespace hydrofrac::testing
