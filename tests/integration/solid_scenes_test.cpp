// Solid-only scenes through the real coupler and hydrofrac-solid processes: no fluid process
// is started, Sneddon's crack opens as the analytic solution says, a notch grows under a
// rising pressure.
#include <gtest/gtest.h>

#include <cmath>

#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

struct SceneRun {
  int exit_code = -1;
  std::string output, result;
};

SceneRun run_scene(const std::string& scene, const std::string& name, double timeout_s = 120) {
  const std::string dir = scratch_dir(name);
  SceneRun r;
  r.result = dir + "/run.h5";
  Subprocess coupler({bin("hydrofrac-coupler"), std::string(HYDROFRAC_SOURCE_DIR) + "/configs/" + scene, "--output", r.result},
                     dir + "/coupler.log");
  const auto code = coupler.wait_for(timeout_s);
  r.output = coupler.output();
  EXPECT_TRUE(code.has_value()) << "no result within " << timeout_s << " s:\n" << r.output;
  r.exit_code = code.value_or(-1);
  return r;
}

TEST(SolidScenes, SneddonOpeningMatchesTheAnalyticSolution) {
  const SceneRun run = run_scene("sneddon.toml", "scene_sneddon");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("configured fluid"), std::string::npos) << "a fluid process was started";
  H5Reader h5(run.result);
  EXPECT_FALSE(h5.exists("history/fluid"));
  // The reported wellbore opening is the separation at the mid-point of the interface element
  // nearest x = 0, i.e. at x = h/2 = 0.005 m.
  const double e_prime = 5e9 / (1 - 0.2 * 0.2), a = 0.1, x = 0.005;
  const double exact = 4 * 1e6 * std::sqrt(a * a - x * x) / e_prime;
  const double w = h5.column("history/solid/wellbore_opening_m").back();
  // h = a/10: the centre opening is 3.9 % low on this mesh family (tests/unit/solid/
  // sneddon_test.cpp, direct solve); DR converged to 1e-5 adds nothing visible. 5 % bound.
  EXPECT_NEAR(w, exact, 0.05 * exact) << "FEM " << w << " m, analytic " << exact << " m";
  EXPECT_LT(w, exact) << "linear triangles are stiffer than the continuum";
}

TEST(SolidScenes, NotchGrowsUnderRisingPressure) {
  const SceneRun run = run_scene("notch_growth.toml", "scene_notch");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result);
  const auto length = h5.column("history/solid/crack_length_m");
  const auto pressure = h5.column("history/solid/crack_pressure_pa");
  ASSERT_GT(length.size(), 10u);
  for (std::size_t i = 1; i < length.size(); ++i) {
    EXPECT_GE(length[i], length[i - 1] - 1e-12) << "window " << i;
    EXPECT_GT(pressure[i], pressure[i - 1]) << "window " << i;
  }
  EXPECT_DOUBLE_EQ(length.front(), 0.2);
  EXPECT_GT(length.back(), 0.4);
}

}  // namespace
}  // namespace hydrofrac::testing
