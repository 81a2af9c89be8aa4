// The extrinsic PPR law on a single integration point: strength at insertion, dissipated energy
// equal to phi_n / phi_t (0.5 %), consistency with its potential, the three energy-constant
// cases, conjugate widths, unloading/reloading, contact and complete failure.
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

TEST_P(PprEnergy, ModeIWorkToFailureEqualsPhiN) {
  const auto c = GetParam();
  const auto p = props(c.phi_n, c.phi_t, c.alpha, c.beta);
  const PprLaw law(p, ppr_penalty(p));
  EXPECT_NEAR(work_along(law, 1.01 * law.normal_width_m(), 0.0), c.phi_n, 5e-3 * c.phi_n);
}

TEST_P(PprEnergy, ModeIIWorkToFailureEqualsPhiT) {
  const auto c = GetParam();
  const auto p = props(c.phi_n, c.phi_t, c.alpha, c.beta);
  const PprLaw law(p, ppr_penalty(p));
  EXPECT_NEAR(work_along(law, 0.0, 1.01 * law.tangential_width_m()), c.phi_t, 5e-3 * c.phi_t);
  EXPECT_NEAR(work_along(law, 0.0, -1.01 * law.tangential_width_m()), c.phi_t, 5e-3 * c.phi_t);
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

TEST(PprLaw, EnergyConstantsFollowTheThreeCases) {
  EXPECT_EQ(PprLaw(props(20, 20), 1e12).gamma_n(), -20.0);
  EXPECT_EQ(PprLaw(props(20, 20), 1e12).gamma_t(), 1.0);  // not -phi_t (beta/n)^n: PHYSICS §1 trap
  EXPECT_EQ(PprLaw(props(30, 10), 1e12).gamma_n(), -30.0);
  EXPECT_EQ(PprLaw(props(30, 10), 1e12).gamma_t(), 1.0);
  EXPECT_EQ(PprLaw(props(10, 30), 1e12).gamma_n(), 1.0);
  EXPECT_EQ(PprLaw(props(10, 30), 1e12).gamma_t(), -30.0);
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
    EXPECT_NEAR(work_along(law, scale * std::cos(angle), scale * std::sin(angle)), 20.0, 0.1) << angle;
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
