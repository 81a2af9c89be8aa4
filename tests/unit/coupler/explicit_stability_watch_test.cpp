// The explicit schemes' instability watch on hand-made pressure histories: the noise of a
// stable run does not stop it, however its swings line up; an overshoot that grows by r per
// window does, soon after it passes the watch's floor; and a participant's failure is blamed on
// the instability only after swings that mattered.
#include "hydrofrac/coupler/explicit_stability_watch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hydrofrac/coupler/convergence_monitor.hpp"

namespace hydrofrac::coupler {
namespace {

protocol::WallLoads uniform(double pressure_pa) {
  protocol::WallLoads loads;
  loads.segments.assign(8, protocol::SegmentLoad{pressure_pa, 0.0, true});
  return loads;
}

// Feeds `mean + swing_k` with swings alternating in sign and each `growth` times the last,
// from `first` Pa, for `windows` windows after `settle` windows at the mean.
void feed(ExplicitStabilityWatch& w, double mean, double first, double growth, int windows, int settle = 3) {
  std::uint64_t step = 0;
  for (int k = 0; k < settle; ++k, ++step) w.check(uniform(mean), step, 1e-3 * static_cast<double>(step));
  double level = mean, swing = first;
  for (int k = 0; k < windows; ++k, ++step, swing *= -growth) {
    level += swing;
    w.check(uniform(level), step, 1e-3 * static_cast<double>(step));
  }
}

TEST(ExplicitStabilityWatch, AlternatingSwingsBelowOnePercentOfThePressureDoNotStopTheRun) {
  // As in a stable kgd_verification run that the watch stopped before it had a floor: swings
  // of 0.1 Pa growing 1.6x per window for 8 windows (to 2.7 Pa) on 2154 Pa.
  ExplicitStabilityWatch w("serial-explicit-relaxed");
  EXPECT_NO_THROW(feed(w, 2154.0, 0.1, 1.6, 8));
}

TEST(ExplicitStabilityWatch, AnOvershootGrowingTwofoldIsStoppedWithinAFewWindowsOfPassingOnePercent) {
  // r = 2: each window's swing is twice the last, from 1e-3 of the pressure. Four growing
  // swings in a row are already there when it passes 1 % (at 1.6 %); the watch stops it then,
  // long before the walls could cross.
  ExplicitStabilityWatch w("serial-explicit");
  const double mean = 1000.0;
  try {
    feed(w, mean, 1.0, 2.0, 30);
    FAIL() << "not stopped";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("added-compliance instability"), std::string::npos);
    // The swing that stopped it: 1 Pa x 2^k, the first at or above 10 Pa.
    EXPECT_NE(std::string(e.what()).find("last change 16 Pa"), std::string::npos) << e.what();
  }
}

TEST(ExplicitStabilityWatch, AParticipantFailureIsBlamedOnTheInstabilityOnlyAfterSwingsThatMattered) {
  auto fail_after = [](double first_swing) {
    ExplicitStabilityWatch w("serial-explicit");
    feed(w, 1000.0, first_swing, 1.6, 3);
    try {
      throw std::runtime_error("solid: the walls crossed");
    } catch (...) {
      w.participant_failed(100, 0.1);
    }
  };
  // Noise-sized swings (0.1 .. 0.26 Pa): the participant's own error is what the user sees.
  EXPECT_THROW(fail_after(0.1), std::runtime_error);
  try {
    fail_after(0.1);
  } catch (const ConvergenceError&) {
    FAIL() << "noise blamed on the instability";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "solid: the walls crossed");
  }
  // Swings of 20 .. 51 Pa (2-5 % of the pressure): the instability, quoting the participant.
  try {
    fail_after(20.0);
    FAIL() << "not blamed on the instability";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("Then a participant failed: solid: the walls crossed"), std::string::npos) << e.what();
  }
}

TEST(ExplicitStabilityWatch, AParticipantFailureAfterASingleGrowingSwingIsThatParticipantsOwn) {
  // As kgd_verification with n_sc = 1 measured: the breakdown's step response gave one growing
  // swing of 2 % and the next window a small one; then the solid refused its step. The user must
  // see the solid's error, not "the coupling is unstable (0 successive growing swings)".
  ExplicitStabilityWatch w("serial-explicit-relaxed");
  feed(w, 2000.0, 20.0, 1.6, 2);  // swings +20, -32: one growing swing, significant
  w.check(uniform(2000.0 + 20.0 - 32.0 + 1.0), 5, 5e-3);  // +1: not growing
  try {
    throw std::runtime_error("solid: the stable DR step fell below dt / n_sc");
  } catch (...) {
    try {
      w.participant_failed(6, 6e-3);
    } catch (const ConvergenceError& e) {
      FAIL() << "a single swing blamed on the instability: " << e.what();
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "solid: the stable DR step fell below dt / n_sc");
    }
  }
}

}  // namespace
}  // namespace hydrofrac::coupler
