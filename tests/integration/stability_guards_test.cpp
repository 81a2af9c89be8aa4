// The stop conditions of the stability matrix (docs/stability.md, scripts/stability_matrix.py),
// each triggered by the matrix's case with the real processes: the run ends early, and the
// message names the quantity out of range and what to change.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

struct Stopped {
  std::optional<int> exit_code;
  std::string output;
};

Stopped run(const std::string& scene, const std::string& name) {
  const std::string dir = scratch_dir(name);
  std::ofstream(dir + "/scene.toml") << scene;
  Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5", "-q"},
                     dir + "/coupler.log");
  Stopped s;
  s.exit_code = coupler.wait_for(120);
  s.output = coupler.output();
  return s;
}

void expect_stop_naming(const Stopped& s, const std::vector<std::string>& fragments) {
  ASSERT_TRUE(s.exit_code.has_value()) << "no answer within 120 s:\n" << s.output;
  EXPECT_NE(*s.exit_code, 0) << s.output;
  for (const std::string& f : fragments) EXPECT_NE(s.output.find(f), std::string::npos) << f << "\n" << s.output;
}

// The sub-step advice follows the rule, whatever the mesh: with dt, the n_sc in use and the
// stable step S the message names, the advised M is the least count whose step dt / M is
// stable — M S >= dt and (M - 1) S < dt, to the 6 digits printed — and it is above n_sc.
void expect_substep_advice_follows_the_rule(const std::string& output) {
  // At Configure: "dt / n_sc = A s / N = B s is above the stable step S s ...";
  // after an insertion: "fell to S s, below dt / n_sc = A s / N = B s ...".
  static const std::regex at_configure(R"(dt / n_sc = ([0-9.e+-]+) s / ([0-9]+) = [0-9.e+-]+ s is above the stable step ([0-9.e+-]+) s)");
  static const std::regex after_insertion(R"(fell to ([0-9.e+-]+) s, below dt / n_sc = ([0-9.e+-]+) s / ([0-9]+))");
  static const std::regex advice(R"(raise coupling.substeps to at least ([0-9]+))");
  std::smatch m, a;
  double stable = 0, dt = 0, n_sc = 0;
  if (std::regex_search(output, m, at_configure)) {
    dt = std::stod(m[1].str()), n_sc = std::stod(m[2].str()), stable = std::stod(m[3].str());
  } else {
    ASSERT_TRUE(std::regex_search(output, m, after_insertion)) << output;
    stable = std::stod(m[1].str()), dt = std::stod(m[2].str()), n_sc = std::stod(m[3].str());
  }
  ASSERT_TRUE(std::regex_search(output, a, advice)) << output;
  const double advised = std::stod(a[1].str());
  EXPECT_GE(advised * stable, dt * (1 - 1e-5)) << output;
  EXPECT_LT((advised - 1) * stable, dt * (1 + 1e-5)) << output;
  EXPECT_GT(advised, n_sc) << output;
}

TEST(StabilityGuards, StiffGraniteOnAFineMeshStopsAtConfigureWithTheSubstepCount) {
  std::string scene = replace_all(read_config("granite.toml"), "element_size_m = 0.0005", "element_size_m = 0.00025");
  scene = replace_all(scene, "end_time_s = 2.4e-3", "end_time_s = 2.0e-4");
  scene = replace_all(scene, "path = \"configs/granite_minerals.png\"",
                      "path = \"" + std::string(HYDROFRAC_CONFIGS_DIR) + "/granite_minerals.png\"");
  const Stopped stopped = run(scene, "StiffGraniteFineMesh");
  expect_stop_naming(stopped, {"is above the stable step", "raise coupling.substeps to at least"});
  expect_substep_advice_follows_the_rule(stopped.output);
}

TEST(StabilityGuards, StiffContactPenaltyStopsAtConfigureNamingThePenalty) {
  const std::string scene =
      replace_all(read_config("notch_growth.toml"), "\n[solid]\n", "\n[solid]\ncontact_stiffness_pa_per_m = 1.0e16\n");
  const Stopped stopped = run(scene, "StiffContactPenalty");
  expect_stop_naming(stopped, {"raise coupling.substeps to at least", "solid.contact_stiffness_pa_per_m = 1e+16"});
  expect_substep_advice_follows_the_rule(stopped.output);
}

TEST(StabilityGuards, InsertionNextToAHundredTimesStifferInclusionStopsWithTheSubstepCount) {
  std::string scene = read_config("inclusions.toml");
  scene = scene.substr(0, scene.find("\n[fluid]"));  // dry: a rising pressure in the notch
  scene = replace_all(scene, "start_in_equilibrium = true", "start_in_equilibrium = true\npressure_rate_pa_per_s = 4000.0");
  scene = replace_all(scene, "youngs_modulus_pa = 9.6e5", "youngs_modulus_pa = 9.6e6");
  scene = replace_all(scene, "end_time_s = 3.0", "end_time_s = 0.2");
  const Stopped stopped = run(scene, "StiffInclusionInsertion");
  expect_stop_naming(stopped, {"after inserting", "the stable DR step of the mesh fell to", "raise coupling.substeps to at least"});
  expect_substep_advice_follows_the_rule(stopped.output);
}

TEST(StabilityGuards, InjectionFarAboveTheLatticeSoundSpeedStopsAtTheMachLimit) {
  const std::string scene =
      replace_all(read_config("slot_injection.toml"), "injection_rate_m2_per_s = 1.0e-9", "injection_rate_m2_per_s = 1.0e-5");
  expect_stop_naming(run(scene, "MachLimit"), {"Mach number", "is above the limit 0.3", "lower run.dt_s"});
}

TEST(StabilityGuards, FlowAtTauNearOneHalfStopsAtTheMachLimitNamingTau) {
  std::string scene =
      replace_all(read_config("slot_injection.toml"), "injection_rate_m2_per_s = 1.0e-9", "injection_rate_m2_per_s = 2.0e-6");
  scene = replace_all(scene, "viscosity_m2_per_s = 1.0e-6", "viscosity_m2_per_s = 1.0e-9");
  expect_stop_naming(run(scene, "TauNearOneHalf"), {"Mach number", "tau* - 1/2 = 0.0003 is below 0.01", "raise tau*"});
}

TEST(StabilityGuards, OneLatticeCellAcrossTheOpeningWarnsThatTheFlowIsNotResolved) {
  // About one LB cell across the opening. Before the fluid's mass followed the walls through
  // partial cells (lattice.cpp), such a run chattered — whole cells switching at each wall
  // step — until the solid stayed unconverged and the monitor below stopped it; now it runs,
  // and the user is told that the flow across the opening is not resolved.
  std::string scene = replace_all(read_config("kgd_small.toml"), "dx_m = 4.0e-4", "dx_m = 4.0e-3");
  scene = replace_all(scene, "injection_radius_m = 1.2e-3", "injection_radius_m = 4.0e-3");
  scene = replace_all(scene, "end_time_s = 2.0", "end_time_s = 0.5");
  const Stopped s = run(scene, "OneCellAcross");
  ASSERT_TRUE(s.exit_code.has_value()) << s.output;
  for (const char* f : {"the largest opening spans", "cells of fluid.dx_m", "the flow across it is not resolved; refine fluid.dx_m"})
    EXPECT_NE(s.output.find(f), std::string::npos) << f << "\n" << s.output;
}

TEST(StabilityGuards, ASolidThatStaysUnconvergedStopsTheRunWithTheShareAndTheAdvice) {
  // kgd_small asking its DR solid for a residual of 1e-3 in 4 sub-steps per fluid step: it
  // cannot, window after window, and the coupler stops the run instead of counting.
  std::string scene = replace_all(read_config("kgd_small.toml"), "residual_tolerance = 1.0", "residual_tolerance = 1.0e-3");
  scene = replace_all(scene, "end_time_s = 2.0", "end_time_s = 0.5");
  expect_stop_naming(run(scene, "SolidStaysUnconverged"),
                     {"residual stayed above coupling.residual_tolerance 0.001 in", "of the last 40 windows",
                      "the coupled run is not converging", "raise coupling.substeps"});
}

}  // namespace
}  // namespace hydrofrac::testing
