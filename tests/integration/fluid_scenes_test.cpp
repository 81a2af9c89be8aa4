// Fluid-only scenes through the real coupler and hydrofrac-fluid processes: no solid process is
// started, and injection into a closed slot raises the mean pressure at K Q / V.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(FluidScenes, SlotInjectionStoresTheInjectedVolumeByCompression) {
  const std::string dir = scratch_dir("scene_slot_injection");
  Subprocess coupler({bin("hydrofrac-coupler"), std::string(HYDROFRAC_SOURCE_DIR) + "/configs/slot_injection.toml",
                      "--output", dir + "/run.h5"},
                     dir + "/coupler.log");
  const auto code = coupler.wait_for(60);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  ASSERT_EQ(*code, 0) << coupler.output();
  EXPECT_EQ(coupler.output().find("configured solid"), std::string::npos) << "a solid process was started";
  H5Reader h5(dir + "/run.h5");
  EXPECT_FALSE(h5.exists("history/solid"));
  const auto t = h5.column("history/time_s");
  const auto p = h5.column("history/fluid/mean_pressure_pa");
  const double K = 1000 * 4e-10 / (3 * 1.6e-9), Q = 1e-9, V = 2e-3 * 2e-4;
  // Static walls on cell boundaries: the lattice conserves sum p exactly, so the mean pressure
  // is K Q t / V to round-off, at every window.
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(p[i], K * Q * t[i] / V, 1e-9 * K * Q * t.back() / V) << i;
  EXPECT_NEAR(h5.column("history/fluid/mass_balance_error_m2").back(), 0.0, 1e-9 * Q * t.back());
}

TEST(FluidScenes, AutoTimeStepIsChosenByTheFluidAndUsedByTheCoupler) {
  const std::string dir = scratch_dir("scene_auto_dt");
  std::string scene = replace_all(read_config("slot_injection.toml"), "dt_s = 4.0e-5", "dt_s = \"auto\"");
  scene += "\n[fluid.auto_dt]\nexpected_pressure_pa = 0.5\ntarget_compressibility = 0.01\n";
  std::ofstream(dir + "/scene.toml") << scene;
  Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5"}, dir + "/coupler.log");
  const auto code = coupler.wait_for(60);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  ASSERT_EQ(*code, 0) << coupler.output();
  EXPECT_NE(coupler.output().find("time step chosen by fluid"), std::string::npos) << coupler.output();
  H5Reader h5(dir + "/run.h5");
  // p / K = 0.01 at 0.5 Pa: K = 50 Pa = rho dx^2 / (3 dt^2), dx = 2e-5 m.
  const double dt = 2e-5 * std::sqrt(1000 * 0.01 / (3 * 0.5));
  EXPECT_NEAR(h5.number_attribute("dt_s"), dt, 1e-12 * dt);
  const auto t = h5.column("history/time_s");
  ASSERT_GE(t.size(), 2u);
  EXPECT_NEAR(t[1] - t[0], 100 * dt, 1e-9 * dt);  // coupling_window = 100 steps
}

}  // namespace
}  // namespace hydrofrac::testing
