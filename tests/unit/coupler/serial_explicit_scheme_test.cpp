// The serial explicit scheme with the real reference solvers in-process (no sockets): the
// pressure follows the closed-form answer, and the error falls as n_sc and the number of
// steps grow, at the rates the scheme predicts.
#include "hydrofrac/coupler/serial_explicit_scheme.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fluid/reference/compressible_reservoir.hpp"
#include "solid/reference/compliant_slot.hpp"
#include "support/reference_problem.hpp"

namespace hydrofrac::coupler {
namespace {

struct Case {
  std::uint64_t steps = 500;
  std::uint32_t substeps = 8;
  std::uint32_t window = 1;
  double end_time_s = 1.0;
  double relaxation = 0.5;
};

// Runs the reference problem and returns the largest relative pressure error over all windows.
double max_relative_error(const Case& c, const testing::ReferenceProblem& ref = {}) {
  InProcessParticipant solid(std::make_unique<reference::CompliantSlot>(), "solid");
  InProcessParticipant fluid(std::make_unique<reference::CompressibleReservoir>(), "fluid");
  const double dt = c.end_time_s / static_cast<double>(c.steps);
  protocol::Configure conf{"", 0, dt, c.substeps, c.window, 0.1, 1};
  conf.scene = "length_m = " + std::to_string(ref.length_m) + "\nopening_m = " + std::to_string(ref.opening_m) +
               "\ncompliance_m_per_pa = 5e-10\nrelaxation = " + std::to_string(c.relaxation) +
               "\nwall_nodes = 5\n";
  const auto walls = solid.configure(conf).output;
  conf.scene = "bulk_modulus_pa = 1e6\ninjection_rate_m2_per_s = 1e-3\n";
  const auto loads = fluid.configure(conf).output;

  CouplingSettings settings;
  settings.substeps = c.substeps;
  SerialExplicitScheme scheme(settings, &solid, &fluid);
  scheme.initialize(walls, loads);
  double worst = 0;
  for (std::uint64_t step = 0; step < c.steps; step += c.window) {
    const WindowResult r = scheme.advance({step, step * dt, dt, c.window});
    EXPECT_EQ(r.reports.size(), 2u);
    EXPECT_EQ(r.reports[0].participant, &fluid);  // the fluid goes first (fig. 6)
    const double t = (step + c.window) * dt;
    const double p = r.reports[0].result.diagnostics.scalars.at(0).value;
    worst = std::max(worst, std::abs(p - ref.pressure_pa(t)) / ref.pressure_pa(c.end_time_s));
  }
  return worst;
}

TEST(SerialExplicitScheme, FollowsTheClosedFormPressure) {
  // First-order scheme: the error is about (K C / V0 + 1) dt / T ~ 1e-3 here; 3e-3 leaves room
  // for the relaxation lag of n_sc = 8 sub-steps (0.5^8).
  EXPECT_LT(max_relative_error({}), 3e-3);
}

TEST(SerialExplicitScheme, ErrorFallsFirstOrderWithTheNumberOfSteps) {
  const double coarse = max_relative_error({250, 16});
  const double fine = max_relative_error({1000, 16});
  // 4x the steps: a first-order scheme gives 4x less error; accept 3x.
  EXPECT_GT(coarse / fine, 3.0) << coarse << " vs " << fine;
}

TEST(SerialExplicitScheme, ErrorFallsWithMoreSubsteps) {
  // A slowly relaxing solid (omega = 0.2) leaves 0.8^n_sc of its pending change to the next
  // step; once that lag is gone only the first-order time error is left. Measured in this
  // set-up: 4.1e-3, 2.2e-3, 1.3e-3, 1.1e-3 for n_sc = 1, 2, 4, 16.
  double previous = 1.0;
  for (std::uint32_t n : {1u, 2u, 4u, 16u}) {
    const double e = max_relative_error({500, n, 1, 1.0, 0.2});
    EXPECT_LT(e, previous) << "n_sc = " << n;
    previous = e;
  }
  const double one = max_relative_error({500, 1, 1, 1.0, 0.2});
  const double many = max_relative_error({500, 16, 1, 1.0, 0.2});
  EXPECT_GT(one / many, 3.0) << one << " vs " << many;
}

TEST(SerialExplicitScheme, LargerWindowsCostAccuracy) {
  const double k1 = max_relative_error({1000, 8, 1});
  const double k4 = max_relative_error({1000, 8, 4});
  EXPECT_GT(k4, k1);
}

TEST(SerialExplicitScheme, RunsASolidAlone) {
  InProcessParticipant solid(std::make_unique<reference::CompliantSlot>(), "solid");
  protocol::Configure conf{"length_m = 1.0\nopening_m = 1e-3\ncompliance_m_per_pa = 1e-9\nprescribed_pressure_pa = 1e5\n",
                           0, 1e-3, 40, 1, 0.1, 1};
  const auto walls = solid.configure(conf).output;
  CouplingSettings settings;
  settings.substeps = 40;
  SerialExplicitScheme scheme(settings, &solid, nullptr);
  scheme.initialize(walls, {});
  const WindowResult r = scheme.advance({0, 0, 1e-3, 1});
  ASSERT_EQ(r.reports.size(), 1u);
  // 40 sub-steps of omega = 0.5 leave 0.5^40 of the pending change.
  EXPECT_LT(r.reports[0].result.diagnostics.residual, 1e-10);
  EXPECT_NEAR(r.reports[0].result.diagnostics.scalars[0].value, 1e-3 + 1e-9 * 1e5, 1e-15);
}

// One window of a solid alone under a prescribed pressure, with the given controls.
protocol::Diagnostics solid_window(const CouplingSettings& settings) {
  InProcessParticipant solid(std::make_unique<reference::CompliantSlot>(), "solid");
  protocol::Configure conf{"length_m = 1.0\nopening_m = 1e-3\ncompliance_m_per_pa = 1e-9\n"
                           "relaxation = 0.5\nprescribed_pressure_pa = 1e5\n",
                           0, 1e-3, settings.substeps, 1, 0.1, 1};
  const auto walls = solid.configure(conf).output;
  SerialExplicitScheme scheme(settings, &solid, nullptr);
  scheme.initialize(walls, {});
  return scheme.advance({0, 0, 1e-3, 1}).reports.at(0).result.diagnostics;
}

TEST(SerialExplicitScheme, UntilConvergedIteratesPastNscToTheTolerance) {
  CouplingSettings s;
  s.substeps = 2;
  s.residual_tolerance = 1e-6;
  s.until_converged = true;
  s.max_substeps = 1000;
  const protocol::Diagnostics d = solid_window(s);
  // The residual halves per sub-step (omega = 0.5): 1e-6 needs ceil(log2(1e6)) = 20.
  EXPECT_EQ(d.substeps, 20u);
  EXPECT_LE(d.residual, 1e-6);
  EXPECT_TRUE(d.converged);
}

TEST(SerialExplicitScheme, UntilConvergedStopsAtTheCapAndSaysSo) {
  CouplingSettings s;
  s.substeps = 2;
  s.residual_tolerance = 1e-6;
  s.until_converged = true;
  s.max_substeps = 10;
  const protocol::Diagnostics d = solid_window(s);
  EXPECT_EQ(d.substeps, 10u);
  EXPECT_GT(d.residual, 1e-6);
  EXPECT_FALSE(d.converged);
}

TEST(SerialExplicitScheme, FixedSubstepsAreTakenExactly) {
  CouplingSettings s;
  s.substeps = 3;
  s.residual_tolerance = 1e-6;
  EXPECT_EQ(solid_window(s).substeps, 3u);
}

TEST(InProcessParticipant, RestoreReturnsToTheCheckpointedState) {
  InProcessParticipant fluid(std::make_unique<reference::CompressibleReservoir>(), "fluid");
  InProcessParticipant solid(std::make_unique<reference::CompliantSlot>(), "solid");
  protocol::Configure conf{"length_m = 1.0\nopening_m = 1e-3\ncompliance_m_per_pa = 5e-10\n", 0, 1e-3, 2, 1, 0.1, 1};
  const auto walls = solid.configure(conf).output;
  conf.scene = "bulk_modulus_pa = 1e6\ninjection_rate_m2_per_s = 1e-3\n";
  fluid.configure(conf);
  protocol::Advance a{0, 0, 1e-3, 1, 2, false, 0, 1e-3, walls};
  fluid.advance(a);
  fluid.checkpoint(1);
  const double first = fluid.advance(a).diagnostics.scalars[0].value;
  fluid.advance(a);
  fluid.restore(1);
  EXPECT_EQ(fluid.advance(a).diagnostics.scalars[0].value, first);
  EXPECT_THROW(fluid.restore(99), std::runtime_error);
}

}  // namespace
}  // namespace hydrofrac::coupler
