// Run-to-run determinism of a real coupled scene (all three processes, the LB fluid and the
// DR solid with insertions): kgd_small for 0.1 s twice on one thread per process, and once
// with two OpenMP threads per process — the physical history is the same bit for bit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

std::string run_kgd_small(const std::string& name, const char* threads) {
  ::setenv("OMP_NUM_THREADS", threads, 1);  // inherited by the coupler and the processes it starts
  std::string scene = replace_all(read_config("kgd_small.toml"), "end_time_s = 2.0", "end_time_s = 0.1\nfields = false");
  const std::string path = run_to_result(scene, name, 300);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  return path;
}

TEST(Determinism, ACoupledSceneGivesTheSameHistoryOnEveryRunAndThreadCount) {
  const std::string a = run_kgd_small("determinism_a", "1"), b = run_kgd_small("determinism_b", "1"),
                    c = run_kgd_small("determinism_threads", "2");
  H5Reader ha(a), hb(b), hc(c);
  int grew = 0;
  for (const char* column :
       {"time_s", "step", "fluid/injection_pressure_pa", "fluid/mean_pressure_pa", "fluid/max_mach",
        "fluid/fracture_volume_m2", "fluid/stored_by_compression_m2", "fluid/mass_balance_error_m2",
        "fluid/wetted_cells", "solid/crack_length_m", "solid/wellbore_opening_m", "solid/crack_pressure_pa",
        "solid/residual", "solid/interfaces", "solid/inserted"}) {
    const std::string name = std::string("history/") + column;
    const auto x = ha.column(name), y = hb.column(name), z = hc.column(name);
    ASSERT_EQ(x.size(), y.size()) << column;
    ASSERT_EQ(x.size(), z.size()) << column;
    EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(double) * x.size()), 0) << column << ": run to run";
    EXPECT_EQ(std::memcmp(x.data(), z.data(), sizeof(double) * x.size()), 0) << column << ": 1 against 2 threads";
    if (std::string(column) == "solid/inserted")
      for (double v : x) grew += v > 0;
  }
  EXPECT_GT(grew, 0) << "no insertion in the compared span: the test would not cover topology changes";
}

}  // namespace
}  // namespace hydrofrac::testing
