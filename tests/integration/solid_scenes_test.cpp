// Solid-only scenes through the real coupler and hydrofrac-solid processes: no fluid process
// is started, Sneddon's crack opens as the analytic solution says, a notch grows under a
// rising pressure once the tip stress reaches the strength, and runs symmetrically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "support/crack_paths.hpp"
#include "support/h5_reader.hpp"
#include "support/notch_growth_bounds.hpp"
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

// configs/sneddon.toml at another element size without a sub-step count: an until_converged
// scene takes it from the solid's stable step ("auto"), which scales with the smallest element.
// At h = a/20 (half the shipped size) the count is twice the shipped mesh's, to the rounding of
// the two ceilings (2 at most; measured 823 against 2 x 412), and the opening is closer to Sneddon
// than the shipped mesh's 3.9 %: measured -2.3 %, held to 3 % and below the exact value (the
// T3 mesh is stiffer than the continuum).
TEST(SolidScenes, SneddonAtAnotherSizeTakesItsSubStepCountFromTheStableStep) {
  auto chosen = [](const std::string& output) {
    const auto at = output.find("sub-steps chosen by solid: n_sc = ");
    return at == std::string::npos ? -1 : std::stoi(output.substr(at + 34));
  };
  auto scene_of = [](const std::string& size) {
    std::string s = replace_all(read_config("sneddon.toml"), "substeps = 500 ", "# substeps: auto ");
    return replace_all(s, "fine_size_m = 0.01", "fine_size_m = " + size);
  };
  auto run = [](const std::string& scene, const std::string& name) {
    const std::string dir = scratch_dir(name);
    std::ofstream(dir + "/scene.toml") << scene;
    Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5"}, dir + "/coupler.log");
    const auto code = coupler.wait_for(300);
    EXPECT_EQ(code.value_or(-1), 0) << coupler.output();
    return std::make_pair(coupler.output(), dir + "/run.h5");
  };
  const auto [coarse_out, coarse_file] = run(scene_of("0.01"), "scene_sneddon_auto_coarse");
  const auto [fine_out, fine_file] = run(scene_of("0.005"), "scene_sneddon_auto_fine");
  const int n_coarse = chosen(coarse_out), n_fine = chosen(fine_out);
  std::printf("[ measured ] n_sc chosen: %d at h = a/10, %d at h = a/20\n", n_coarse, n_fine);
  ASSERT_GT(n_coarse, 1) << coarse_out;
  EXPECT_NEAR(n_fine, 2.0 * n_coarse, 2.0);
  const double e_prime = 5e9 / (1 - 0.2 * 0.2), a = 0.1, x = 0.0025;  // the element nearest x = 0 at h = a/20
  const double exact = 4 * 1e6 * std::sqrt(a * a - x * x) / e_prime;
  const double w = H5Reader(fine_file).column("history/solid/wellbore_opening_m").back();
  EXPECT_NEAR(w, exact, 0.03 * exact) << "FEM " << w << " m, analytic " << exact << " m";
  EXPECT_LT(w, exact);
}

TEST(SolidScenes, NotchStartsGrowingBetweenTheTipStressBoundsAndGrowsSymmetrically) {
  // configs/notch_growth.toml: a notch of half-length a = 0.1 m, h = 0.01 m along the path,
  // sigma_max 1 MPa, pressure ramp 20 kPa per window.
  const SceneRun run = run_scene("notch_growth.toml", "scene_notch");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result);
  const auto length = h5.column("history/solid/crack_length_m");
  const auto pressure = h5.column("history/solid/crack_pressure_pa");
  const auto inserted = h5.column("history/solid/inserted");
  ASSERT_GT(length.size(), 10u);
  for (std::size_t i = 1; i < length.size(); ++i) EXPECT_GE(length[i], length[i - 1] - 1e-12) << "window " << i;
  EXPECT_DOUBLE_EQ(length.front(), 0.2);

  // When the first facet breaks: between the exact elastic tip stress's bound (0.28 MPa) and
  // the strength (tests/support/notch_growth_bounds.hpp). Measured: 0.60 MPa, above the LEFM
  // breakdown K_Ic / sqrt(pi a) = 0.58 MPa — the insertion lag of the KGD-accuracy issue.
  const double a = 0.1, h = 0.01;
  const PressureBracket bracket = first_break_pressure(a, h, 1e6);
  const auto first = std::find_if(inserted.begin(), inserted.end(), [](double n) { return n > 0; });
  ASSERT_NE(first, inserted.end()) << "no facet broke up to " << pressure.back() << " Pa";
  const double p_first = pressure[static_cast<std::size_t>(first - inserted.begin())];
  EXPECT_GT(p_first, bracket.lower_pa);
  EXPECT_LE(p_first, bracket.upper_pa);

  // Past the peak the pressure-controlled crack runs (PHYSICS §5 trap 8), as fast as insertion
  // lets it: far beyond the notch by the end, symmetrically — both tips of the last snapshot
  // within one element of each other, on the notch's axis (openings ~0.1 mm).
  EXPECT_GT(length.back(), 2 * (2 * a));
  const auto xy = last_crack_nodes(h5);
  double x_min = 0, x_max = 0, y_abs = 0;
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
    x_min = std::min(x_min, xy[i]);
    x_max = std::max(x_max, xy[i]);
    y_abs = std::max(y_abs, std::abs(xy[i + 1]));
  }
  EXPECT_NEAR(x_max, -x_min, h);
  EXPECT_NEAR(x_max - x_min, length.back(), h) << "the crack is the span between its tips";
  EXPECT_LT(y_abs, 1e-3);
}

}  // namespace
}  // namespace hydrofrac::testing
