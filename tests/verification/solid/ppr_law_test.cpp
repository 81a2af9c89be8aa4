// The extrinsic PPR law on a single integration point: strength at insertion, dissipated energy
// equal to phi_n / phi_t less the penalty branch's closed-form share (to 1e-6 of phi), the
// potential's values that define the energy constants, consistency with its potential,
// conjugate widths, unloading/reloading, contact and complete failure.
#include "hydrofrac/solid/ppr_law.hpp"

#include <gtest/gtest.h>

#include "support/ppr_paths.hpp"

#include <cmath>

namespace hydrofrac::solid {
namespace {

FractureProperties props(double phi_n, double phi_t, double alpha = 2, double beta = 2) {
  return {1.0e6, 0.8e6, phi_n, phi_t, alpha, beta};
}

using testing::work_along;
using testing::ppr_penalty;

struct EnergyCase {
  double phi_n, phi_t, alpha, beta;
};

class PprEnergy : public ::testing::TestWithParam<EnergyCase> {};

// The work to failure in one mode, in closed form. In pure mode I (or II) the softening
// traction is T = (alpha phi / dc)(1 - d/dc)^(alpha-1) in all three energy-constant cases
// (eq. 5 with Gamma_t + <phi_t - phi_n> = -phi_n / Gamma_n), whose integral to dc is phi. Below
// the floor d0 = strength / k_p the law is the secant to T(d0) instead (ppr_law.cpp), so
//   W = phi (1 - d0/dc)^alpha + T(d0) d0 / 2 = phi - alpha d0 / (2 dc) phi + O((d0/dc)^2) phi,
// i.e. 1e-4 .. 2e-4 of phi below phi for alpha = 2 .. 4 with the test's penalty.
double single_mode_work(double phi, double exponent, double final_width, double floor) {
  const double a0 = floor / final_width;
  const double t0 = exponent * phi / final_width * std::pow(1 - a0, exponent - 1);
  return phi * std::pow(1 - a0, exponent) + 0.5 * t0 * floor;
}

// The trapezoid rule's error on 200 000 increments of 1.01 dc (h = 5e-6 dc): the slope jump
// at d0 (about k_p = 1e4 sigma / dn_c) contributes at most h^2 k_p / 8 — 3e-8 sigma dn_c =
// 1.3e-7 phi_n in mode I (phi_n >= sigma dn_c / 4), up to ~3x that in mode II where k_p is
// larger against tau / dt_c — the smooth parts (b - a) h^2 max|T''| / 12 < 1e-9 phi. Bound
// 1e-6 phi (measured 4e-8 .. 2.7e-7 phi).
constexpr double kTrapezoidBound = 1e-6;

TEST_P(PprEnergy, ModeIWorkToFailureEqualsPhiNLessThePenaltyBranch) {
  const auto c = GetParam();
  const auto p = props(c.phi_n, c.phi_t, c.alpha, c.beta);
  const PprLaw law(p, ppr_penalty(p));
  const double expected =
      single_mode_work(c.phi_n, c.alpha, law.normal_width_m(), p.sigma_max_pa / ppr_penalty(p));
  EXPECT_NEAR(work_along(law, 1.01 * law.normal_width_m(), 0.0), expected, kTrapezoidBound * c.phi_n);
  EXPECT_NEAR(expected, c.phi_n, c.alpha / 2e4 * c.phi_n * 1.01);  // the penalty's share, stated above
}

TEST_P(PprEnergy, ModeIIWorkToFailureEqualsPhiTLessThePenaltyBranch) {
  const auto c = GetParam();
  const auto p = props(c.phi_n, c.phi_t, c.alpha, c.beta);
  const PprLaw law(p, ppr_penalty(p));
  const double expected =
      single_mode_work(c.phi_t, c.beta, law.tangential_width_m(), p.tau_max_pa / ppr_penalty(p));
  EXPECT_NEAR(work_along(law, 0.0, 1.01 * law.tangential_width_m()), expected, kTrapezoidBound * c.phi_t);
  EXPECT_NEAR(work_along(law, 0.0, -1.01 * law.tangential_width_m()), expected, kTrapezoidBound * c.phi_t);
}

TEST_P(PprEnergy, PotentialIsZeroAtTheOriginAndTractionsAreItsGradient) {
  const auto c = GetParam();
  const auto p = props(c.phi_n, c.phi_t, c.alpha, c.beta);
  const PprLaw law(p, ppr_penalty(p));
  EXPECT_NEAR(law.potential(0, 0), 0.0, 1e-12 * c.phi_n);
  // Inside the softening region and away from the conjugate cut-offs, T = grad Psi (eqs. 4-6).
  const double dn = law.normal_width_m(), dt = law.tangential_width_m();
  for (double a : {0.1, 0.3}) {
    for (double b : {0.05, 0.2}) {
      const double x = a * std::min(dn, law.normal_conjugate_width_m());
      const double y = b * std::min(dt, law.tangential_conjugate_width_m());
      const CohesiveState st = law.evaluate(x, y, CohesiveHistory{});
      const double hx = 1e-7 * dn, hy = 1e-7 * dt;
      const double dpsi_dn = (law.potential(x + hx, y) - law.potential(x - hx, y)) / (2 * hx);
      const double dpsi_dt = (law.potential(x, y + hy) - law.potential(x, y - hy)) / (2 * hy);
      EXPECT_NEAR(st.normal_pa, dpsi_dn, 1e-5 * p.sigma_max_pa) << a << " " << b;
      EXPECT_NEAR(st.tangential_pa, dpsi_dt, 1e-5 * p.tau_max_pa) << a << " " << b;
    }
  }
}

TEST_P(PprEnergy, NoTractionChangesSignAnywhere) {
  const auto c = GetParam();
  const auto p = props(c.phi_n, c.phi_t, c.alpha, c.beta);
  const PprLaw law(p, ppr_penalty(p));
  for (int i = 0; i <= 40; ++i) {
    for (int j = -40; j <= 40; ++j) {
      const double x = 1.05 * law.normal_width_m() * i / 40, y = 1.05 * law.tangential_width_m() * j / 40;
      const CohesiveState st = law.evaluate(x, y, CohesiveHistory{});
      EXPECT_GE(st.normal_pa, 0.0) << x << " " << y;
      EXPECT_GE(st.tangential_pa * y, 0.0) << x << " " << y;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EnergyConstantCases, PprEnergy,
                         ::testing::Values(EnergyCase{20, 20, 2, 2},   // phi_n = phi_t, linear softening
                                           EnergyCase{20, 20, 3, 4},   // phi_n = phi_t, convex softening
                                           EnergyCase{30, 10, 2, 3},   // phi_n > phi_t
                                           EnergyCase{10, 30, 4, 2})); // phi_n < phi_t

TEST(PprLaw, PotentialAtCompleteSeparationIsEachModesFractureEnergy) {
  // The conditions that define Gamma_n and Gamma_t (Park, Paulino & Roesler 2009, eq. 11; the
  // phi_n = phi_t case is PHYSICS §1's trap): Psi(0, 0) = 0, Psi(dn_c, 0) = phi_n and
  // Psi(0, dt_c) = phi_t, in each of the three cases phi_n =, >, < phi_t. A wrong constant in
  // any case (e.g. Gamma_t = -phi_t when phi_n = phi_t) breaks one of them by O(phi).
  for (const auto& [phi_n, phi_t] : {std::pair{20.0, 20.0}, std::pair{30.0, 10.0}, std::pair{10.0, 30.0}}) {
    for (const auto& [alpha, beta] : {std::pair{2.0, 2.0}, std::pair{3.0, 5.0}}) {
      const PprLaw law(props(phi_n, phi_t, alpha, beta), 1e12);
      const std::string at = std::to_string(phi_n) + "/" + std::to_string(phi_t) + " a=" + std::to_string(alpha);
      EXPECT_NEAR(law.potential(0, 0), 0.0, 1e-12 * phi_n) << at;
      EXPECT_NEAR(law.potential(law.normal_width_m(), 0), phi_n, 1e-12 * phi_n) << at;
      EXPECT_NEAR(law.potential(0, law.tangential_width_m()), phi_t, 1e-12 * phi_t) << at;
      EXPECT_NEAR(law.potential(0, -law.tangential_width_m()), phi_t, 1e-12 * phi_t) << at;
    }
  }
}

TEST(PprLaw, StrengthIsReachedAtInsertion) {
  const auto p = props(20, 20, 3, 3);
  const PprLaw law(p, ppr_penalty(p));
  const double onset = p.sigma_max_pa / ppr_penalty(p);  // end of the initial penalty branch
  EXPECT_NEAR(law.evaluate(onset, 0, {}).normal_pa, p.sigma_max_pa, 1e-3 * p.sigma_max_pa);
  const double onset_t = p.tau_max_pa / ppr_penalty(p);
  EXPECT_NEAR(law.evaluate(0, onset_t, {}).tangential_pa, p.tau_max_pa, 1e-3 * p.tau_max_pa);
}

TEST(PprLaw, MixedModeWorkEqualsPhiOnAProportionalPath) {
  // With phi_n = phi_t the softening branch derives from one potential, so the work to failure
  // along any monotonic path is Psi at failure = phi.
  const auto p = props(20, 20, 2, 3);
  const PprLaw law(p, ppr_penalty(p));
  for (double angle : {0.3, 0.8, 1.2}) {
    const double scale = 1.01 / std::max(std::cos(angle) / law.normal_width_m(), std::sin(angle) / law.tangential_width_m());
    // Off the pure modes the penalty branch is path-dependent: it changes the work by at most
    // the work of the strengths over the floors, sigma d0_n + tau d0_t (4e-4 of phi here).
    const double bound = (p.sigma_max_pa * p.sigma_max_pa + p.tau_max_pa * p.tau_max_pa) / ppr_penalty(p);
    EXPECT_NEAR(work_along(law, scale * std::cos(angle), scale * std::sin(angle)), 20.0, bound) << angle;
  }
}

TEST(PprLaw, UnloadingAndReloadingFollowTheLineToTheOrigin) {
  const auto p = props(20, 20);
  const PprLaw law(p, ppr_penalty(p));
  const double dn = law.normal_width_m();
  const CohesiveState peak = law.evaluate(0.4 * dn, 0, {});
  const CohesiveHistory h = peak.history;
  EXPECT_DOUBLE_EQ(h.max_normal_m, 0.4 * dn);
  for (double f : {0.3, 0.1, 0.01}) {
    const CohesiveState s = law.evaluate(f * dn, 0, h);
    EXPECT_NEAR(s.normal_pa, peak.normal_pa * f / 0.4, 1e-9 * p.sigma_max_pa) << f;
    EXPECT_EQ(s.history.max_normal_m, h.max_normal_m) << "unloading must not change the history";
  }
  // Reloading past the old maximum rejoins the softening curve.
  const CohesiveState beyond = law.evaluate(0.5 * dn, 0, h);
  EXPECT_NEAR(beyond.normal_pa, law.evaluate(0.5 * dn, 0, {}).normal_pa, 1e-9 * p.sigma_max_pa);
  EXPECT_LT(beyond.normal_pa, peak.normal_pa);
}

TEST(PprLaw, ContactResistsPenetration) {
  const auto p = props(20, 20);
  const double kp = ppr_penalty(p);
  const PprLaw law(p, kp);
  const CohesiveState s = law.evaluate(-1e-7, 0, {});
  EXPECT_DOUBLE_EQ(s.normal_pa, -kp * 1e-7);
  EXPECT_EQ(s.normal_stiffness_pa_per_m, kp);
  // Shear in contact is evaluated at Dn = 0.
  EXPECT_DOUBLE_EQ(law.evaluate(-1e-7, 1e-5, {}).tangential_pa, law.evaluate(0, 1e-5, {}).tangential_pa);
}

TEST(PprLaw, CompleteFailureLeavesOnlyContact) {
  const auto p = props(20, 20);
  const PprLaw law(p, ppr_penalty(p));
  const CohesiveState broken = law.evaluate(1.001 * law.normal_width_m(), 0, {});
  EXPECT_TRUE(broken.history.failed);
  EXPECT_EQ(broken.normal_pa, 0.0);
  const CohesiveState closed = law.evaluate(0.5 * law.normal_width_m(), 0.1 * law.tangential_width_m(), broken.history);
  EXPECT_EQ(closed.normal_pa, 0.0);
  EXPECT_EQ(closed.tangential_pa, 0.0);
  EXPECT_LT(law.evaluate(-1e-8, 0, broken.history).normal_pa, 0.0);
}

TEST(PprLaw, ConjugateWidthCutsTheWeakerMode) {
  // phi_n > phi_t: the shear traction vanishes once Dn reaches dn_bar < dn.
  const auto p = props(30, 10);
  const PprLaw law(p, ppr_penalty(p));
  EXPECT_LT(law.normal_conjugate_width_m(), law.normal_width_m());
  EXPECT_DOUBLE_EQ(law.tangential_conjugate_width_m(), law.tangential_width_m());
  const double dt = 0.1 * law.tangential_width_m();
  EXPECT_GT(law.evaluate(0.99 * law.normal_conjugate_width_m(), dt, {}).tangential_pa, 0.0);
  EXPECT_EQ(law.evaluate(1.01 * law.normal_conjugate_width_m(), dt, {}).tangential_pa, 0.0);
}

TEST(FractureProperties, ImpossibleValuesAreNamed) {
  auto message = [](FractureProperties p) {
    try {
      p.validate("facet 7");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto p = props(20, 20);
  p.alpha = 1.5;
  EXPECT_NE(message(p).find("facet 7: alpha = 1.5 must be >= 2"), std::string::npos) << message(p);
  p = props(20, 20);
  p.sigma_max_pa = 0;
  EXPECT_NE(message(p).find("sigma_max_pa = 0"), std::string::npos);
  p = props(-1, 20);
  EXPECT_NE(message(p).find("phi_n = -1"), std::string::npos);
}

}  // namespace
}  // namespace hydrofrac::solid
