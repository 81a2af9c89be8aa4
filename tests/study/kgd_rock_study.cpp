// configs/kgd_rock.toml as it stands: the paper's 5.1 in rock with water, 5 ms simulated
// (862 windows of 100 LB steps) under serial-implicit IQN-ILS. Stable throughout: every window
// converged, the injection pressure positive, the crack on the notch axis and symmetric, the
// fluid's mass balance exact. Prints iterations per window, run time and the pressure and
// crack history (docs/coupling.md, "Rock and water"). About 7 min on 2 cores: label `study`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(KgdRockStudy, RockAndWaterStayStableForFiveMillisecondsUnderSerialIqnIls) {
  const std::string scene = replace_all(read_config("kgd_rock.toml"), "end_time_s = 5.0e-3          # 86 603 LB steps, 867 windows",
                                        "end_time_s = 5.0e-3\nfields = false");
  H5Reader h5(run_to_result(scene, "kgd_rock_study", 7200));
  const auto t = h5.column("history/time_s");
  const auto iterations = h5.column("history/coupler/iterations");
  const auto converged = h5.column("history/coupler/converged");
  const auto pressure = h5.column("history/fluid/injection_pressure_pa");
  const auto span = h5.column("history/solid/crack_span_m");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  const auto injected = h5.column("history/fluid/injected_m2");
  const auto volume = h5.column("history/fluid/fracture_volume_m2");
  ASSERT_GE(t.size(), 860u);
  const double mean_iterations = std::accumulate(iterations.begin(), iterations.end(), 0.0) / iterations.size();
  std::printf("[ study    ] %zu windows, %.2f iterations per window, %.0f s\n", t.size(), mean_iterations,
              h5.number_attribute("wall_s"));
  for (std::size_t i = 0; i < t.size(); i += t.size() / 10)
    std::printf("[ study    ] t = %.3g ms: injection pressure %.4g MPa, crack span %.4g m\n", 1e3 * t[i], 1e-6 * pressure[i], span[i]);
  EXPECT_LE(mean_iterations, 8.0);
  EXPECT_EQ(std::count(converged.begin(), converged.end(), 0.0), 0) << "unconverged windows";
  EXPECT_GT(*std::min_element(pressure.begin(), pressure.end()), 0.0);
  // The crack on the axis and symmetric: the last crack snapshot's nodes within 0.1 mm of
  // y = 0, its ends symmetric about the injection point to one element.
  const CrackExtent crack = last_crack_extent(h5);
  std::printf("[ study    ] crack from x = %.4g to %.4g m, |y| <= %.3g m\n", crack.x_min, crack.x_max, crack.y_abs);
  EXPECT_LT(crack.y_abs, 1e-4);
  EXPECT_NEAR(crack.x_max, -crack.x_min, 1e-3);
  for (std::size_t i = 0; i < error.size(); ++i)
    EXPECT_LT(std::abs(error[i]), 1e-9 * (injected[i] + volume[i])) << "window " << i;
}

}  // namespace
}  // namespace hydrofrac::testing
