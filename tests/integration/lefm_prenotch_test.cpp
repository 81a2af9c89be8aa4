// configs/lefm_prenotch.toml reduced to its first 12 windows (the notch before and at
// breakdown, about 40 s on 2 cores): the real solid (Newton, quasi-static) and the
// incompressible reference fluid under serial-implicit IQN-ILS, which no explicit scheme can
// couple. The growth phase and the apparent toughness: tests/study/lefm_prenotch_study.cpp.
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

}  // namespace
}  // namespace hydrofrac::testing
