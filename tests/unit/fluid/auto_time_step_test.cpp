// run.dt_s = "auto": the step the fluid chooses, checked against the formulas of DESIGN §6
// written out here (K = rho dx^2 / (3 dt^2), c_s = dx / (sqrt 3 dt), tau* = 1/2 + 3 nu dt / dx^2),
// not against the participant's LatticeUnits.
#include "hydrofrac/fluid/auto_time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "hydrofrac/messages/scene_table.hpp"

namespace hydrofrac::fluid {
namespace {

// configs/kgd_rock.toml's fluid: water on a 10 um lattice, Q = 7.6e-5 m^2/s.
LatticeUnits water_on_10_um() {
  LatticeUnits u;
  u.dx_m = 1e-5;
  u.density_kg_per_m3 = 1000;
  u.viscosity_m2_per_s = 1.5e-6;
  return u;
}

AutoStepRequest rock_request() {
  AutoStepRequest r;
  r.starting_pressure_pa = 6.5e5;
  r.injection_rate_m2_per_s = 7.6e-5;
  r.injection_radius_m = 3e-5;
  return r;
}

double bulk_modulus(double dt) { return 1000 * 1e-10 / (3 * dt * dt); }
double sound_speed(double dt) { return 1e-5 / (std::sqrt(3.0) * dt); }

TEST(AutoTimeStep, RockAndWaterDefaultsHoldTheCrackPressureAtATenthOfTheBulkModulusWithTrt) {
  const AutoStepChoice c = choose_time_step(water_on_10_um(), rock_request());
  // p_max defaults to 1.5x the starting pressure; p_max / K = 0.1 (the default target) exactly.
  EXPECT_DOUBLE_EQ(c.expected_pressure_pa, 9.75e5);
  EXPECT_NEAR(9.75e5 / bulk_modulus(c.dt_s), 0.1, 1e-12);
  EXPECT_FALSE(c.mach_binds);
  // The flow's speed from Q through two wings of the default narrowest opening, 4 cells:
  // Q / (2 x 40 um) = 0.95 m/s (the source's rim, Q / (2 pi 30 um) = 0.40 m/s, is slower).
  EXPECT_NEAR(c.expected_velocity_m_per_s, 7.6e-5 / 8e-5, 1e-12);
  EXPECT_LT(c.expected_velocity_m_per_s / sound_speed(c.dt_s), 0.1);
  // tau* = 0.5026 for water at this step: too close to 1/2 for BGK, so TRT is chosen.
  EXPECT_NEAR(c.tau, 0.5 + 3 * 1.5e-6 * c.dt_s / 1e-10, 1e-12);
  EXPECT_LT(c.tau - 0.5, kBgkTauMargin);
  EXPECT_EQ(c.collision, Collision::TRT);
  // The printed line names the choice, what set it and the LB steps per simulated second.
  EXPECT_NE(c.reason.find("LB steps per simulated second"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("p_max / K <= 0.1"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("TRT"), std::string::npos) << c.reason;
}

TEST(AutoTimeStepMach, ANarrowOpeningMakesTheMachLimitBind) {
  AutoStepRequest r = rock_request();
  r.narrowest_opening_m = 2e-7;  // u = Q / (2 x 0.2 um) = 190 m/s: faster than c_s at the stiff step
  const AutoStepChoice c = choose_time_step(water_on_10_um(), r);
  EXPECT_TRUE(c.mach_binds);
  EXPECT_NEAR(c.expected_velocity_m_per_s, 7.6e-5 / 4e-7, 1e-9);
  EXPECT_NEAR(c.expected_velocity_m_per_s / sound_speed(c.dt_s), 0.1, 1e-12);
  EXPECT_LT(9.75e5 / bulk_modulus(c.dt_s), 0.1);
  EXPECT_NE(c.reason.find("Mach 0.1"), std::string::npos) << c.reason;
}

TEST(AutoTimeStepMach, ASmallSourceRimIsTheFastestPlace) {
  AutoStepRequest r = rock_request();
  r.injection_radius_m = 1e-6;  // Q / (2 pi r) = 12 m/s > Q / (2 w_min) = 0.95 m/s
  const AutoStepChoice c = choose_time_step(water_on_10_um(), r);
  EXPECT_NEAR(c.expected_velocity_m_per_s, 7.6e-5 / (2 * std::numbers::pi * 1e-6), 1e-9);
}

TEST(AutoTimeStep, GivenValuesOverrideTheDerivedOnes) {
  AutoStepRequest r = rock_request();
  r.expected_pressure_pa = 2e6;
  r.target_compressibility = 0.05;
  r.expected_velocity_m_per_s = 1e-3;  // slow: the stiffness binds
  const AutoStepChoice c = choose_time_step(water_on_10_um(), r);
  EXPECT_NEAR(2e6 / bulk_modulus(c.dt_s), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(c.expected_velocity_m_per_s, 1e-3);
}

TEST(AutoTimeStep, AViscousFluidKeepsTheScenesBgk) {
  LatticeUnits u = water_on_10_um();
  u.viscosity_m2_per_s = 1e-3;  // tau* - 1/2 = 1.7: far from 1/2
  AutoStepRequest r = rock_request();
  const AutoStepChoice c = choose_time_step(u, r);
  EXPECT_EQ(c.collision, Collision::BGK);
  r.collision_given = true;
  r.collision = Collision::TRT;  // a named collision is kept
  EXPECT_EQ(choose_time_step(u, r).collision, Collision::TRT);
}

TEST(AutoTimeStepGuards, BgkNamedByTheSceneNearOneHalfIsRefusedWithWhatToChange) {
  AutoStepRequest r = rock_request();
  r.collision_given = true;
  r.collision = Collision::BGK;
  try {
    choose_time_step(water_on_10_um(), r);
    FAIL() << "BGK at tau* = 0.5026 was accepted";
  } catch (const protocol::SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("tau* = 0.5026"), std::string::npos) << m;
    EXPECT_NE(m.find("fluid.collision = \"trt\""), std::string::npos) << m;
  }
}

TEST(AutoTimeStepGuards, NoPressureToGoByNamesTheKey) {
  AutoStepRequest r;  // no starting pressure, no expected pressure
  try {
    choose_time_step(water_on_10_um(), r);
    FAIL();
  } catch (const protocol::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid.auto_dt.expected_pressure_pa"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydrofrac::fluid
