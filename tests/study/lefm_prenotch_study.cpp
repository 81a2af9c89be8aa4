// The study of configs/lefm_prenotch.toml as it stands (100 windows, about 8 min on 2 cores;
// label `study`): the volume-controlled pre-notch in rock past breakdown, against LEFM. It
// measures the apparent toughness of the cohesive crack on this mesh, K_app = p sqrt(pi a)
// over the growth windows, which LEFM says is K_Ic (docs/solid.md, "Apparent toughness").
#include <gtest/gtest.h>

#include <cstdio>

#include "support/kgd_comparison.hpp"
#include "support/lefm_prenotch.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(LefmPrenotchStudy, GrowsAtAConstantApparentToughness) {
  const std::string scene = read_config("lefm_prenotch.toml");
  const LefmComparison c = compare_with_lefm(run_to_result(scene, "lefm_prenotch_full", 1800), scene);
  std::printf("[measured] K_app / K_Ic = %.4f (spread %.4f over %zu growth windows), growth from V = %.3f Vc, "
              "pre-breakdown error %.4f, %.2f iterations per window\n",
              c.k_app_mean, c.k_app_spread, c.growth_windows, c.growth_volume_ratio, c.pre_breakdown_error,
              c.mean_iterations);
  ASSERT_GE(c.growth_windows, 40u) << "the crack must grow well past the notch";
  // As in the reduced test: at most 1e-5 x p_max / K_c = 7.5e-6 (measured 8.5e-15).
  EXPECT_LT(c.max_volume_error, 7.5e-6);
  EXPECT_LE(c.mean_iterations, 8.0);
  // LEFM growth: K = p sqrt(pi a) is constant while the crack grows (a quasi-static crack at
  // its toughness). Constant to 2 % (one element of growth is 1 mm of ~130 mm: p sqrt(a) moves
  // by 0.4 % per insertion; measured 0.6 %).
  EXPECT_LT(c.k_app_spread, 0.02);
  // Not asserted equal to K_Ic: measured 1.27 (G_app / G_c = 1.61) at a0 / l_ch = 20 with
  // 2-4 elements in the cohesive zone — the gap the KGD-accuracy issue is about. Asserted: it
  // is above K_Ic (a cohesive crack cannot be weaker than its LEFM limit) and below 1.4.
  EXPECT_GT(c.k_app_mean, 1.0);
  EXPECT_LT(c.k_app_mean, 1.4);
}

}  // namespace
}  // namespace hydrofrac::testing
