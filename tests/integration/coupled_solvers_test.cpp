// The real solid and the real fluid coupled through the coupler, three processes: the fluid
// fills the primed notch, its wall pressures open the crack, and the run stays stable and
// finite. (A smoke test of the whole chain — walls, rasterisation, loads, insertion-free DR —
// not a verification: see configs/coupled_sneddon.toml for why it does not reach Sneddon yet.)
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(CoupledSolvers, FluidFillsAndOpensTheCrackStably) {
  const std::string dir = scratch_dir("coupled_solvers");
  const std::string scene = replace_all(read_config("coupled_sneddon.toml"), "end_time_s = 2.0", "end_time_s = 0.5");
  std::ofstream(dir + "/scene.toml") << scene;
  Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5"}, dir + "/coupler.log");
  const auto code = coupler.wait_for(120);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  ASSERT_EQ(*code, 0) << coupler.output();
  H5Reader h5(dir + "/run.h5");
  const auto w = h5.column("history/solid/wellbore_opening_m");
  const auto cells = h5.column("history/fluid/wetted_cells");
  const auto p_wall = h5.column("history/solid/crack_pressure_pa");
  const auto p_mean = h5.column("history/fluid/mean_pressure_pa");
  ASSERT_EQ(w.size(), 2000u);
  EXPECT_EQ(cells.front(), 0.0) << "the notch starts closed";
  EXPECT_GT(cells.back(), 500.0) << "the fluid entered the crack";
  EXPECT_GT(w.back(), 5 * w[10]) << "the fluid's pressure opened the crack";
  for (std::size_t i = 1; i < w.size(); ++i) {
    ASSERT_TRUE(std::isfinite(w[i]) && std::isfinite(p_mean[i])) << "window " << i;
    // Stable: the pressures stay between zero and the held injection pressure (an explicit-
    // coupling instability swings them far outside, see the scene file).
    EXPECT_GT(p_mean[i], -50.0) << i;
    EXPECT_LT(p_mean[i], 1050.0) << i;
    EXPECT_LT(p_wall[i], 1050.0) << i;
  }
  EXPECT_LT(w.back(), 4 * 1e3 * 0.1 / 1e5) << "never past Sneddon's opening";
}

}  // namespace
}  // namespace hydrofrac::testing
