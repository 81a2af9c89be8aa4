// The coupler's convergence checks: residual over tolerance warns or stops per policy; a
// non-finite residual or scalar always stops with the participant's name.
#include "hydrofrac/coupler/convergence_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "solid/reference/compliant_slot.hpp"

namespace hydrofrac::coupler {
namespace {

struct Fixture : ::testing::Test {
  InProcessParticipant solid{std::make_unique<reference::CompliantSlot>(), "solid"};
  Window window{12, 0.5, 1e-3, 1};
  ParticipantReport report(double residual, double scalar = 1.0) {
    ParticipantReport r{&solid, {}, 0};
    r.result.diagnostics.residual = residual;
    r.result.diagnostics.scalars = {{"opening_m", scalar}};
    return r;
  }
};

using ConvergenceMonitorTest = Fixture;

TEST_F(ConvergenceMonitorTest, WarnPolicyCountsUnconvergedAdvances) {
  CouplingSettings s;
  s.residual_tolerance = 1e-3;
  ConvergenceMonitor m(s);
  m.check(report(1e-4), window);
  m.check(report(2e-3), window);
  m.check(report(5e-3), window);
  EXPECT_EQ(m.unconverged(), 2u);
  EXPECT_EQ(m.max_residual(), 5e-3);
}

TEST_F(ConvergenceMonitorTest, ErrorPolicyStopsWithTheResidualAndTheStep) {
  CouplingSettings s;
  s.residual_tolerance = 1e-3;
  s.on_unconverged = OnUnconverged::Error;
  ConvergenceMonitor m(s);
  try {
    m.check(report(2e-3), window);
    FAIL();
  } catch (const ConvergenceError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'solid'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("step 12"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.002"), std::string::npos) << msg;
  }
}

TEST_F(ConvergenceMonitorTest, WarnPolicyStopsWhenMostRecentWindowsAreUnconverged) {
  CouplingSettings s;
  s.residual_tolerance = 1e-3;  // warn policy, share limit 0.75 of the last 40 windows
  ConvergenceMonitor m(s);
  // Isolated unconverged windows (growth steps) never stop, however many there are in all.
  for (int k = 0; k < 400; ++k) m.check(report(k % 2 ? 2e-3 : 1e-4), window);
  // 30 of the last 40 unconverged is at the limit, not over it...
  ConvergenceMonitor at_limit(s);
  for (int k = 0; k < 40; ++k) at_limit.check(report(k < 10 ? 1e-4 : 2e-3), window);
  // ...the 31st stops the run, naming the count, the participant and what to change.
  try {
    at_limit.check(report(3e-3), window);
    FAIL() << "no stop";
  } catch (const ConvergenceError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'solid' residual stayed above coupling.residual_tolerance 0.001 in 31 of the last 40 windows"),
              std::string::npos) << msg;
    EXPECT_NE(msg.find("step 12"), std::string::npos) << msg;
    EXPECT_NE(msg.find("coupling.max_unconverged_share = 0.75"), std::string::npos) << msg;
  }
  // A share above 1 turns the check off.
  s.max_unconverged_share = 2;
  ConvergenceMonitor off(s);
  for (int k = 0; k < 100; ++k) off.check(report(2e-3), window);
  EXPECT_EQ(off.unconverged(), 100u);
}

TEST_F(ConvergenceMonitorTest, NonFiniteValuesAlwaysStop) {
  ConvergenceMonitor m(CouplingSettings{});
  EXPECT_THROW(m.check(report(std::nan("")), window), ConvergenceError);
  EXPECT_THROW(m.check(report(1e-9, INFINITY), window), ConvergenceError);
}

TEST_F(ConvergenceMonitorTest, NegativeResidualMeansNotApplicable) {
  CouplingSettings s;
  s.on_unconverged = OnUnconverged::Error;
  ConvergenceMonitor m(s);
  EXPECT_NO_THROW(m.check(report(-1), window));
}

}  // namespace
}  // namespace hydrofrac::coupler
