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
  const double h = 0.002, l_ch = c.e_prime_pa * 20.0 / (4.6e6 * 4.6e6);
  // Before breakdown: the mesh's own compliance (measured +3.8 % at 2 mm, the same as the direct
  // solve), below the T3 bound the coupled test uses at 1 mm plus the coarser grid's share.
  ASSERT_LT(c.pre_breakdown_error, 0.05);
  ASSERT_GE(c.growth_windows, 20u) << "the crack grew in most windows";
  EXPECT_GT(c.growth_half_length_m.back(), c.notch_half_length_m + 10 * h) << "ten elements or more of growth";
  // Each growth window once the process zone has formed (a > a0 + 2 l_ch): K_V = p^(3/4) (E' V
  // / 2)^(1/4) sqrt(pi)^(1/2) carries 3/4 of the mesh's pressure error at a given volume, and
  // between two insertions K rises by 3/4 of the volume's rise while a stays on the grid: at
  // most 3/4 of the LEFM drop 3/2 h / a at one element's growth. Measured: 0.97-1.01; the
  // nodal criterion grows at 1.8 K_Ic on this mesh.
  std::size_t checked = 0;
  for (std::size_t i = 0; i < c.growth_k_volume.size(); ++i) {
    const double a = c.growth_half_length_m[i];
    if (a < c.notch_half_length_m + 2 * l_ch) continue;
    const double bound = 0.75 * c.pre_breakdown_error + 0.75 * 1.5 * h / a;
    EXPECT_NEAR(c.growth_k_volume[i], 1.0, bound) << "growth window " << i << ", a = " << a;
    ++checked;
  }
  EXPECT_GE(checked, 15u);
  // The span's K (the inserted crack including its process zone) over the second half of the
  // growth, within the same bound plus half the zone's share, l_cz / (2 a) <= l_ch / (2 a0).
  EXPECT_NEAR(c.k_app_mean, 1.0, 0.75 * c.pre_breakdown_error + 0.75 * 1.5 * h / c.notch_half_length_m +
                                     0.5 * l_ch / c.notch_half_length_m);
}

}  // namespace
}  // namespace hydrofrac::testing
