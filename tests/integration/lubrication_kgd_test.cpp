// configs/kgd_verification_lubrication.toml — the LB's KGD with the fluid swapped for
// hydrofrac-lubrication by its executable line — as three real processes, reduced to 1 mm
// elements and 0.1 s (about 15 s on 2 cores): the swap runs, the fluid's loads reach the solid,
// the crack grows on both sides, and the lubrication fluid conserves mass to round-off across
// insertions. Its accuracy against the KGD reference is measured in docs/results.md and is not
// asserted here (not yet within the 2 % the lubrication issue asks for).
#include <gtest/gtest.h>

#include <cmath>

#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(LubricationKgd, TheSwappedFluidDrivesTheCrackAndConservesMassToRoundOff) {
  std::string scene = read_config("kgd_verification_lubrication.toml");
  ASSERT_NE(scene.find("executable = \"hydrofrac-lubrication\""), std::string::npos);
  scene = replace_all(scene, "fine_size_m = 0.0005", "fine_size_m = 0.001");
  scene = replace_all(scene, "end_time_s = 0.3 ", "end_time_s = 0.1 ");
  const H5Reader h5(run_to_result(scene, "lubrication_kgd", 300));
  const auto t = h5.column("history/time_s");
  const auto volume = h5.column("history/fluid/fracture_volume_m2");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  const auto injected = h5.column("history/fluid/injected_m2");
  const auto span = h5.column("history/solid/crack_span_m");
  ASSERT_EQ(t.size(), 50u);  // 0.1 s in windows of 2 ms
  // Mass: each window's Newton solve ends at a residual of 1e-12 of the crack's mass, and the
  // hand-over to new elements moves no mass: 50 windows stay below 1e-10 of the volume.
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_LT(std::abs(error[i]) / volume[i], 1e-10) << "t = " << t[i];
  // Injected as scheduled: Q0 t.
  EXPECT_NEAR(injected.back(), 6.0e-4 * t.back(), 1e-12);
  // Growth: the notch (0.1 m) lengthens at both tips — the span is measured tip to tip along
  // the notch, so growth on one side only would leave one end at the notch's.
  EXPECT_GT(span.back(), 0.1 + 2 * 0.002) << "at least two elements per side";
  // The loads reach the solid: the fluid's pressure is what opens the crack, whose volume grows
  // by more than 10 % of the notch's in 0.1 s (Q0 t = 6e-5 m^2 against V0 = 3.4e-4 m^2: 17 %
  // less what compression stores, 2-3 %). (The first windows swing to suction — mean pressure
  // -17.8 kPa at 4 ms — while the relaxed loads settle; docs/results.md.)
  EXPECT_GT(volume.back(), 1.1 * volume.front());
}

}  // namespace
}  // namespace hydrofrac::testing
