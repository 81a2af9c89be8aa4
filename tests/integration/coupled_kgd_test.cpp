// A small KGD with three real processes (configs/kgd_small.toml, started closer to breakdown
// and cut to 1 s so that it takes ~30 s): the crack grows symmetrically along the notch axis,
// the injection pressure peaks at each growth episode and falls after it by the fixed-mass
// drop, the crack length never shrinks, and the fluid's mass balance closes. The result file's
// crack snapshots and XDMF are read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(CoupledKgd, CrackGrowsSymmetricallyWithPressurePeaksAndClosedMassBalance) {
  const std::string dir = scratch_dir("coupled_kgd");
  std::string scene = replace_all(read_config("kgd_small.toml"), "initial_pressure_pa = 3200.0", "initial_pressure_pa = 3500.0");
  scene = replace_all(scene, "end_time_s = 2.0", "end_time_s = 1.0");
  std::ofstream(dir + "/scene.toml") << scene;
  Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5", "-q"},
                     dir + "/coupler.log");
  const auto code = coupler.wait_for(kLongestRunWaitS);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  ASSERT_EQ(*code, 0) << coupler.output();

  H5Reader h5(dir + "/run.h5");
  const auto length = h5.column("history/solid/crack_length_m");
  const auto p = h5.column("history/fluid/injection_pressure_pa");
  const auto injected = h5.column("history/fluid/injected_m2");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  ASSERT_GT(length.size(), 100u);

  // Growth, never shrinking.
  EXPECT_GT(length.back(), length.front() + 0.005) << "the crack grew past the notch";
  for (std::size_t i = 1; i < length.size(); ++i) ASSERT_GE(length[i], length[i - 1] - 1e-12) << "window " << i;

  // The pressure peaks at each growth episode (growth windows less than 10 windows apart) and
  // falls after it. At fixed fluid mass a crack growing from a to a + da drops the pressure by
  //   dp / p = -2 (da / a) (K + p) / (K + 2 p)
  // (V = 2 pi p a^2 / E' for the toughness crack; the He-Luo lattice's mass is
  // rho0 (1 + p / K) V with K = rho dx^2 / (3 dt^2) = 853 Pa here). The test asks for at least
  // half that drop within 40 windows of the episode — the injection over those windows and the
  // cohesive zone's compliance take some of it (measured 82-88 % of it) — and for the peak to
  // lie within the 5 windows before the episode's first growth or during it.
  const double K = 1000 * 4e-4 * 4e-4 / (3 * 2.5e-4 * 2.5e-4);
  std::vector<std::pair<std::size_t, std::size_t>> episodes;  // first and last growth window
  for (std::size_t i = 1; i < length.size(); ++i)
    if (length[i] > length[i - 1] + 1e-9) {
      if (!episodes.empty() && i - episodes.back().second < 10) episodes.back().second = i;
      else episodes.push_back({i, i});
    }
  ASSERT_GE(episodes.size(), 2u) << "two growth episodes in 1 s (measured at 5 ms and 0.92 s)";
  std::size_t since = 0;
  for (const auto& [first, last] : episodes) {
    const auto peak_at = std::max_element(p.begin() + static_cast<long>(since), p.begin() + static_cast<long>(last) + 1);
    const std::size_t k = static_cast<std::size_t>(peak_at - p.begin());
    EXPECT_GE(k + 5, first) << "the pressure peaks at the growth episode from window " << first << ", not at " << k;
    const double a0 = 0.5 * length[first - 1], da = 0.5 * (length[last] - length[first - 1]), peak = *peak_at;
    const double drop = 2 * (da / a0) * (K + peak) / (K + 2 * peak);
    const double after = *std::min_element(p.begin() + static_cast<long>(last), std::min(p.end(), p.begin() + static_cast<long>(last) + 40));
    EXPECT_LT(after, peak * (1 - 0.5 * drop)) << "episode at window " << first << ": fixed-mass drop " << drop;
    since = last + 1;
  }

  // Mass balance: injected = fracture volume change + stored by compression + error. The
  // lattice keeps the fluid's volume in partially saturated cells by their fluid fraction and
  // what compression stores in every fluid cell (lattice.cpp, refresh_geometry): the balance
  // is exact but for round-off, while cracks grow too. Bound: 1e-9 of the injected volume plus
  // the lattice's fluid volume (round-off of sums over ~5000 cells in 4000 windows); measured
  // 1.5e-12 of the injected volume over the full 2 s scene. (Before, the hand-over counted a
  // partial cell as a whole one: up to 2.1 % of the fluid volume.)
  const auto cells = h5.column("history/fluid/wetted_cells");
  const double dx = 4.0e-4;
  for (std::size_t i = 0; i < error.size(); ++i)
    ASSERT_LT(std::abs(error[i]), 1e-9 * (injected[i] + cells[i] * dx * dx)) << "window " << i << ", injected " << injected[i];

  // The last crack snapshot: symmetric about the injection point, along the notch axis.
  std::vector<std::string> groups;
  for (int n = 0; h5.exists("fields/walls/" + std::string(6 - std::to_string(n).size(), '0') + std::to_string(n)); ++n)
    groups.push_back("fields/walls/" + std::string(6 - std::to_string(n).size(), '0') + std::to_string(n));
  ASSERT_GE(groups.size(), 10u);
  const auto xy = h5.column(groups.back() + "/xy");
  double x_min = 0, x_max = 0, y_abs = 0;
  for (std::size_t i = 0; i < xy.size(); i += 2) {
    x_min = std::min(x_min, xy[i]);
    x_max = std::max(x_max, xy[i]);
    y_abs = std::max(y_abs, std::abs(xy[i + 1]));
  }
  EXPECT_NEAR(x_max, -x_min, 0.0026) << "both tips within one element (2.5 mm) of each other";
  EXPECT_GT(x_max, 0.05 + 0.002) << "grown past the notch tip at 0.05 m";
  EXPECT_LT(y_abs, 0.01) << "along the notch axis (the opening is ~7 mm)";
  const auto wetted = h5.column(groups.back() + "/wetted");
  EXPECT_GT(std::count(wetted.begin(), wetted.end(), 1.0), static_cast<long>(wetted.size() / 2)) << "mostly wetted";
  EXPECT_TRUE(std::filesystem::exists(dir + "/run.xdmf"));

  // Each solver wrote its fields beside the result file, at the snapshot times.
  for (const char* file : {"run.solid.xdmf", "run.fluid.xdmf"}) EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  H5Reader solid(dir + "/run.solid.h5");
  ASSERT_TRUE(solid.exists("fields/000010/displacement"));
  const auto u = solid.column("fields/000010/displacement");
  const double u_max = std::abs(*std::max_element(u.begin(), u.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }));
  EXPECT_GT(u_max, 1e-3) << "the crack faces have opened (mm)";
  EXPECT_LT(u_max, 1e-2);
  const auto opening = solid.column("fields/000010/opening_m");
  EXPECT_FALSE(opening.empty());
  H5Reader fluid(dir + "/run.fluid.h5");
  const auto p_field = fluid.column("fields/000010/pressure_pa");
  EXPECT_EQ(p_field.size(), 1500u * 40u) << "the whole window, nx x ny";
  const double p_max = *std::max_element(p_field.begin(), p_field.end());
  EXPECT_GT(p_max, 0.9 * p.front());
  // The injection pressure is the mean over the source's cells; a single cell there may exceed
  // it by the source's own pressure rise: 10 % (measured: the snapshot's largest pressure is
  // 0.91 of the history's peak — the snapshot is taken between peaks).
  EXPECT_LT(p_max, 1.1 * *std::max_element(p.begin(), p.end())) << "the field holds the pressures of the history";

  // The three XDMF files parse, and every array they name is in its HDF5 file with that shape.
  Subprocess xdmf({"/usr/bin/python3", std::string(HYDROFRAC_SOURCE_DIR) + "/scripts/check_xdmf.py", dir + "/run.xdmf",
                   dir + "/run.solid.xdmf", dir + "/run.fluid.xdmf"},
                  dir + "/xdmf.log");
  const auto checked = xdmf.wait_for(120);
  EXPECT_TRUE(checked.has_value() && *checked == 0) << xdmf.output();

  // The plot command turns the file into non-empty PNGs.
  Subprocess plot({"/usr/bin/python3", std::string(HYDROFRAC_SOURCE_DIR) + "/scripts/plot_results.py", dir + "/run.h5", dir},
                  dir + "/plot.log");
  const auto plotted = plot.wait_for(120);
  ASSERT_TRUE(plotted.has_value() && *plotted == 0) << plot.output();
  Subprocess history({"/usr/bin/python3", std::string(HYDROFRAC_SOURCE_DIR) + "/scripts/plot_history.py", dir + "/run.h5", dir},
                     dir + "/plot_history.log");
  const auto drawn = history.wait_for(120);
  ASSERT_TRUE(drawn.has_value() && *drawn == 0) << history.output();
  for (const char* png : {"run_pressure.png", "run_growth.png", "run_crack_path.png", "run_solid.png", "run_fluid.png"}) {
    ASSERT_TRUE(std::filesystem::exists(dir + "/" + png)) << png;
    EXPECT_GT(std::filesystem::file_size(dir + "/" + png), 10000u) << png;
  }
}

}  // namespace
}  // namespace hydrofrac::testing
