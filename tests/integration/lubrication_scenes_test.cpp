// The coupled scenes with the fluid swapped for hydrofrac-lubrication on the LB scenes' solid and
// schedule, as three real processes:
// * configs/kgd_verification_lubrication.toml as shipped — 1 mm elements, 0.6 s, what the LB's
//   test reduces its scene to (58 s alone on 2 cores): the crack matches the toughness solution at its own volume
//   within the same tolerances as the LB's (kgd_verification_test.cpp: they come from the
//   solid's lengths, which are the same), and the fluid conserves mass to round-off across
//   every insertion;
// * configs/discontinuity_weak_lubrication.toml for 2.2 s (about 27 s): the paper's 5.2 outcome
//   with a fluid in the crack — captured by both weak discontinuities, nothing crosses;
// * configs/kgd_verification_lubrication_implicit.toml (water's bulk modulus, Newton solid,
//   serial-implicit) for its first 0.03 s (~20 s): the fluid anticipating the solid's response
//   couples in a few iterations a window, every window converged, the mass exact and the lag at
//   the tips; without the anticipated response the first window diverges;
// * configs/kgd_rock_lubrication.toml (the paper's 5.1 in rock and water: E 5 GPa, water's K_f
//   and viscosity) for its first 5 ms (~15 s): rock and water couple implicitly, every window
//   converged in a few iterations, the crack on its plane, its cohesive zone growing dry ahead
//   of the fluid, the mass exact;
// * configs/discontinuity_{weak,strong}_rock_lubrication.toml (the paper's 5.2 in rock and
//   water, ~1.5 min each): captured at 10 % of the rock's strength, crossed at 50 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>

#include "support/crack_paths.hpp"
#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {

namespace {

TEST(LubricationScenes, TheKgdMatchesTheToughnessSolutionAndConservesMass) {
  std::string scene = read_config("kgd_verification_lubrication.toml");
  ASSERT_NE(scene.find("executable = \"hydrofrac-lubrication\""), std::string::npos);
  scene = replace_all(scene, "[run]\n", "[run]\nfields = false\n");  // otherwise the scene as shipped: 1 mm, 0.6 s
  const double h = 0.001;
  const std::string result = run_to_result(scene, "lubrication_kgd", kLongestRunWaitS);

  const H5Reader h5(result);
  const auto t = h5.column("history/time_s");
  const auto volume = h5.column("history/fluid/fracture_volume_m2");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  const auto injected = h5.column("history/fluid/injected_m2");
  ASSERT_EQ(t.size(), 3750u);  // 0.6 s in windows of 4 x 40 us
  // Mass: each window's Newton solve ends at a residual of 1e-12 of the crack's mass and new
  // elements start empty, so no mass is made or lost; over 3750 windows the error stays below
  // 1e-10 of the volume (measured 2.8e-14).
  for (std::size_t i = 0; i < t.size(); ++i)
    ASSERT_LT(std::abs(error[i]) / volume[i], 1e-10) << "t = " << t[i];
  EXPECT_NEAR(injected.back(), 6.0e-4 * t.back(), 1e-12);

  // The crack against the toughness solution at its own volume, once past the cohesive
  // transient: the tolerances of the LB's test, argued there — half-length (l_cz + h) / l,
  // opening l_cz / l + the T3 opening error (8.5 % and 9.2 % here), at the solid's volume
  // (support/kgd_comparison.hpp). Measured (2026-12-22): half-length -3.5..-0.3 %, opening
  // +4.3..+6.3 % (at the fluid's volume -2.3..+0.9 %, +4.9..+7.0 %).
  const KgdComparison c = compare_with_toughness_solution(result, scene);
  ASSERT_GE(c.time_s.size(), 20u) << "compared windows";
  ASSERT_GT(c.last_compared_m, c.first_compared_m + 0.005) << "growth after the transient";
  EXPECT_EQ(c.first_violation(h), "") << "tolerances " << c.length_tolerance(h) << " / " << c.opening_tolerance();
}

TEST(LubricationScenes, AWeakDiscontinuityCapturesTheFluidDrivenCrack) {
  std::string scene = read_config("discontinuity_weak_lubrication.toml");
  ASSERT_NE(scene.find("executable = \"hydrofrac-lubrication\""), std::string::npos);
  scene = replace_all(scene, "end_time_s = 3.0", "end_time_s = 2.2\nfields = false");
  const H5Reader h5(run_to_result(scene, "lubrication_discontinuity_weak", kLongestRunWaitS));
  expect_capture_by_both_weak_discontinuities(h5);
  // Mass: round-off (measured 7e-14 of the volume), through the branching into the
  // discontinuities, where the network's junctions join three elements.
  const auto volume = h5.column("history/fluid/fracture_volume_m2");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  for (std::size_t i = 0; i < volume.size(); ++i) ASSERT_LT(std::abs(error[i]) / volume[i], 1e-10) << "window " << i;
}

// What every implicit lubrication scene here holds at every window: its coupling iteration
// converged to the scene's limits, and the fluid's mass the initial plus the injected to 1e-12 of
// the fracture volume (the cells' masses are old mass + inflow: measured 1e-15). Returns the mean
// coupling iterations a window, printed.
double expect_converged_windows_with_exact_mass(const H5Reader& h5) {
  const auto iterations = h5.column("history/coupler/iterations");
  const auto converged = h5.column("history/coupler/converged");
  for (std::size_t i = 0; i < converged.size(); ++i) EXPECT_EQ(converged[i], 1.0) << "window " << i;
  const auto volume = h5.column("history/fluid/fracture_volume_m2");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  for (std::size_t i = 0; i < volume.size(); ++i) EXPECT_LT(std::abs(error[i]) / volume[i], 1e-12) << "window " << i;
  const double mean = std::accumulate(iterations.begin(), iterations.end(), 0.0) / iterations.size();
  std::printf("[ measured ] %.2f coupling iterations a window\n", mean);
  return mean;
}

// Water in the gel KGD under serial-implicit IQN-ILS (K_f / p ~ 1e6). The fluid's answer holds
// its mass in w(p) = W + C (p - p_solid) (crack_compliance.hpp); the iteration converges to the
// coupled solution if C over-estimates the solid's compliance by less than 2x in every mode.
// Asserted over the first 30 windows (notch at rest, cohesive zone forming, first insertions):
// every window converged to the scene's limits (1e-6), at most 8 iterations a window on average
// (measured 6.1; the goal for a stiff fluid), the fluid's mass the initial plus the
// injected to 1e-12 of the fracture volume (the cells' masses are old mass + inflow: measured
// 1e-15), and the lag only at the crack's ends: at most 3 cells a tip, at the cavitation
// pressure. And the same scene without fluid.coupling_plane_modulus_pa stops at the first
// window as diverging (residual x1e4 at the second iteration, measured) — the stop names it.
TEST(LubricationScenes, WaterCouplesImplicitlyInAFewIterationsWhenTheFluidAnticipatesTheSolid) {
  std::string scene = read_config("kgd_verification_lubrication_implicit.toml");
  scene = replace_all(scene, "end_time_s = 0.6", "end_time_s = 0.03");
  const H5Reader h5(run_to_result(scene, "lubrication_kgd_implicit", kLongestRunWaitS));
  ASSERT_EQ(h5.column("history/coupler/iterations").size(), 30u);
  EXPECT_LE(expect_converged_windows_with_exact_mass(h5), 8.0);
  const auto lagging = h5.column("history/fluid/lagging_cells");
  for (std::size_t i = 0; i < lagging.size(); ++i) EXPECT_LE(lagging[i], 6.0) << "window " << i;
  EXPECT_GT(*std::max_element(lagging.begin(), lagging.end()), 0.0) << "new tip elements lag";

  const std::string dir = scratch_dir("lubrication_kgd_implicit_plain");
  std::ofstream(dir + "/scene.toml") << replace_all(scene, "coupling_plane_modulus_pa = 1.0e5", "");
  Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5", "-q"},
                     dir + "/coupler.log");
  const auto code = coupler.wait_for(kLongestRunWaitS);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  EXPECT_NE(*code, 0);
  EXPECT_NE(coupler.output().find("window at step 0 (t = 0 s): the coupling iteration diverges"), std::string::npos)
      << coupler.output();
}

TEST(LubricationScenes, RockAndWaterCoupleImplicitlyWithTheCohesiveZoneGrowingAheadOfTheFluid) {
  std::string scene = read_config("kgd_rock_lubrication.toml");
  scene = replace_all(scene, "end_time_s = 0.25", "end_time_s = 0.005");
  const H5Reader h5(run_to_result(scene, "lubrication_kgd_rock", kLongestRunWaitS));
  ASSERT_EQ(h5.column("history/coupler/iterations").size(), 50u);
  // Measured 5.14 over these windows, 7 at most (the gel's water scene: 6.1).
  EXPECT_LE(expect_converged_windows_with_exact_mass(h5), 8.0);
  const auto lagging = h5.column("history/fluid/lagging_cells");
  const auto wetted_length = h5.column("history/fluid/wetted_length_m");
  const auto span = h5.column("history/solid/crack_span_m");
  const auto free_span = h5.column("history/solid/traction_free_span_m");
  for (std::size_t i = 0; i < span.size(); ++i) {
    // On its line: the fluid's network is the crack's span, no branch beside it (measured
    // within 1e-5 m; the bound half a 1 mm cell, so that one wetted element off the line fails
    // it). With every facet at the crack a candidate (neither front-only insertion nor the
    // plane of weakness the scene had before) a pair of branches formed in the first
    // millisecond (the wetted length 10 mm above the span by window 10, measured on kgd_rock's
    // 0.4 m square).
    EXPECT_NEAR(wetted_length[i], span[i], 0.5e-3) << "window " << i;
  }
  // The sharp notch's cohesive zone forms at once and grows (one element per tip and window at
  // first), dry: its openings, below delta_c = 40 um, take in water slower than the zone grows,
  // and the cells ahead lag at 0 Pa. Nothing has broken through yet (traction-free = notch).
  EXPECT_GT(span.back(), span.front() + 0.01);
  EXPECT_NEAR(free_span.back(), 0.1, 1e-9);
  EXPECT_GE(lagging.back(), 10.0);
}

// What both rock discontinuity scenes hold at every window: converged, the mass exact through
// the junctions, and the crack on its plane up to the discontinuity (no parallel crack in the
// rows beside it: the scenes insert at the crack's front only; with every facet at the crack a
// candidate and no plane of weakness the crossing crack ran as three parallel cracks at y = 0,
// +-2.5 mm).
void expect_rock_discontinuity_run(const H5Reader& h5) {
  expect_converged_windows_with_exact_mass(h5);  // measured 5.6 iterations a window in both
  const auto xy = last_crack_nodes(h5);
  for (double side : {1.0, -1.0})
    EXPECT_EQ(count_nodes(xy, side, 0.05, 0.0775, 0.002, 0.015), 0) << "a crack beside the plane, side " << side;
}

TEST(LubricationScenes, RockAndWaterAWeakDiscontinuityCapturesTheCrack) {
  const std::string scene = read_config("discontinuity_weak_rock_lubrication.toml");
  const H5Reader h5(run_to_result(scene, "lubrication_discontinuity_weak_rock", kLongestRunWaitS));
  expect_rock_discontinuity_run(h5);
  expect_capture_by_both_weak_discontinuities(h5);  // crack_paths.hpp, as the gel scenes
}

TEST(LubricationScenes, RockAndWaterAStrongDiscontinuityIsCrossed) {
  std::string scene = read_config("discontinuity_strong_rock_lubrication.toml");
  scene = replace_all(scene, "end_time_s = 0.03", "end_time_s = 0.024");  // crossed at 19.4 ms, two elements past it by 20.9 ms
  const H5Reader h5(run_to_result(scene, "lubrication_discontinuity_strong_rock", kLongestRunWaitS));
  expect_rock_discontinuity_run(h5);
  expect_crossing_of_both_strong_discontinuities(h5);
  // And on its plane past the discontinuity too.
  const auto xy = last_crack_nodes(h5);
  for (double side : {1.0, -1.0})
    EXPECT_EQ(count_nodes(xy, side, 0.0825, 1.0, 0.002, 0.015), 0) << "a parallel crack past it, side " << side;
}

}  // namespace
}  // namespace hydrofrac::testing
