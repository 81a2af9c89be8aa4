// The solid's response the lubrication fluid anticipates (fluid/lubrication/crack_compliance.hpp):
// the displacement-discontinuity matrix against Sneddon's ellipse, its independence of where the
// crack lies, and the Robin-type iteration it enables — against the coupled solution of a model
// linear solid, computed independently as one monolithic solve.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "fluid/lubrication/crack_compliance.hpp"
#include "fluid/lubrication/cubic_law_flow.hpp"

namespace hydrofrac::lubrication {
namespace {

// A chain of n equal cells on the line through (x0, y0) at angle theta, from s = -a to a; the
// source on the middle node (n even).
CrackNetwork straight_network(int n, double a, double opening_m, double theta = 0, double x0 = 0, double y0 = 0) {
  CrackNetwork net;
  const double h = 2 * a / n;
  for (int i = 0; i < n; ++i) {
    CrackCell c;
    c.element = static_cast<std::uint32_t>(100 + i);
    const double s = -a + (i + 0.5) * h;
    c.x = x0 + s * std::cos(theta), c.y = y0 + s * std::sin(theta);
    c.tx = std::cos(theta), c.ty = std::sin(theta);
    c.length_m = h;
    c.opening_m = opening_m;
    c.wetted = true;
    c.source_share = (i == n / 2 - 1 || i == n / 2) ? 0.5 : 0.0;
    net.cells.push_back(c);
    if (i > 0) net.connections.push_back({static_cast<std::uint32_t>(i - 1), static_cast<std::uint32_t>(i), h});
  }
  return net;
}

// Constant displacement discontinuities under a uniform pressure p on [-a, a]: Sneddon's
// ellipse w = 4 p sqrt(a^2 - x^2) / E', volume 2 pi p a^2 / E'. Constant elements miss the
// square-root tip, so the error falls as the elements shrink: checked as convergence — the volume
// and centre errors at n = 400 below those at n = 100, and below 1 % at n = 400 (measured: volume
// 1.0 % -> 0.25 %, centre 0.50 % -> 0.125 %, first order in h).
TEST(CrackCompliance, AUniformPressureOpensTheDdCrackAsSneddonsEllipse) {
  const double E = 1e5, p = 2000, a = 0.05;
  auto errors = [&](int n) {
    std::vector<double> s, L;
    for (int i = 0; i < n; ++i) s.push_back(-a + (i + 0.5) * 2 * a / n), L.push_back(2 * a / n);
    const Eigen::MatrixXd A = displacement_discontinuity_matrix(s, L, E);
    const Eigen::VectorXd w = A.partialPivLu().solve(Eigen::VectorXd::Constant(n, p));
    const double volume = w.sum() * 2 * a / n;
    const double centre = 0.5 * (w[n / 2 - 1] + w[n / 2]);
    const double x_c = 0.5 * 2 * a / n;  // the two middle cells' centres
    return std::make_pair(std::abs(volume / (2 * std::numbers::pi * p * a * a / E) - 1),
                          std::abs(centre / (4 * p * std::sqrt(a * a - x_c * x_c) / E) - 1));
  };
  const auto [v100, c100] = errors(100);
  const auto [v400, c400] = errors(400);
  std::printf("[ measured ] DD volume error %.3g %% (n = 100), %.3g %% (n = 400); centre %.3g %%, %.3g %%\n", 100 * v100,
              100 * v400, 100 * c100, 100 * c400);
  EXPECT_LT(v400, v100);
  EXPECT_LT(c400, c100);
  EXPECT_LT(v400, 0.01);
  EXPECT_LT(c400, 0.01);
}

// The compliance is a property of the crack, not of where it lies: the same chain rotated by 30
// degrees and moved gives the same matrix (to round-off of the projection, 1e-10 relative).
TEST(CrackCompliance, IsTheSameForTheCrackRotatedAndMoved) {
  const CrackCompliance a = straight_crack_compliance(straight_network(40, 0.05, 1e-3), 1e5);
  const CrackCompliance b = straight_crack_compliance(straight_network(40, 0.05, 1e-3, std::numbers::pi / 6, 0.3, -2.0), 1e5);
  ASSERT_EQ(a.elements, b.elements);
  EXPECT_LT((a.compliance_m_per_pa - b.compliance_m_per_pa).norm(), 1e-10 * a.compliance_m_per_pa.norm());
  EXPECT_THROW(straight_crack_compliance(straight_network(4, 0.05, 1e-3), 0.0), std::invalid_argument);
  CrackNetwork dry = straight_network(4, 0.05, 1e-3);
  for (CrackCell& c : dry.cells) c.wetted = false;
  EXPECT_THROW(straight_crack_compliance(dry, 1e5), std::invalid_argument);
}

// A branch off the line — as the rock KGD's lubrication run measured: vertical cells of 1 mm
// inserted at x = +-0.056 m, centred 0.5 mm above and below the horizontal crack, each centre's
// projection on a node of the crack — is anticipated alone (its own DD element, pi L / E',
// uncoupled), and the crack's cells keep the compliance they have without it. In the DD
// system such a cell put a second element on the crack's stretch: entries of 1e20, and the
// fluid's Newton blew up in the next window.
TEST(CrackCompliance, ABranchOffTheLineIsAnticipatedAloneAndLeavesTheCrackAsItWas) {
  const double E = 5.2e9, h = 1e-3;
  const CrackNetwork crack = straight_network(40, 0.02, 1e-5);
  CrackNetwork branched = crack;
  for (double sign : {1.0, -1.0}) {
    CrackCell c;
    c.element = sign > 0 ? 900 : 901;
    c.x = 0.01, c.y = sign * 0.5 * h;  // x = 0.01: the node between cells 29 and 30
    c.tx = 0, c.ty = 1;
    c.length_m = h;
    c.opening_m = 1e-6;
    c.wetted = true;
    branched.cells.push_back(c);
    branched.connections.push_back({29, static_cast<std::uint32_t>(branched.cells.size() - 1), 0.5 * std::hypot(h, h)});
  }
  const CrackCompliance plain = straight_crack_compliance(crack, E);
  const CrackCompliance with = straight_crack_compliance(branched, E);
  ASSERT_EQ(with.compliance_m_per_pa.rows(), 42);
  EXPECT_EQ(with.off_line_cells, 2);
  EXPECT_TRUE(with.compliance_m_per_pa.allFinite());
  // The pair is symmetric about the line, so the principal direction stays; the centroid moves
  // along the line, which the DD matrix (differences of centres) does not see: the crack's
  // block is the same to round-off.
  EXPECT_LT((with.compliance_m_per_pa.topLeftCorner(40, 40) - plain.compliance_m_per_pa).norm(),
            1e-9 * plain.compliance_m_per_pa.norm());
  for (int i : {40, 41}) {
    EXPECT_NEAR(with.compliance_m_per_pa(i, i), std::numbers::pi * h / E, 1e-12 * std::numbers::pi * h / E);
    EXPECT_EQ(with.compliance_m_per_pa.row(i).cwiseAbs().sum(), with.compliance_m_per_pa(i, i));
    EXPECT_EQ(with.compliance_m_per_pa.col(i).cwiseAbs().sum(), with.compliance_m_per_pa(i, i));
  }
  EXPECT_EQ(plain.off_line_cells, 0);
}

// The iteration the compliance is for. A model linear solid, w(p) = w_ref + C_s (p - p_ref) with
// C_s = 0.6 C_DD (a stiffer solid than the DD's infinite plane, as a finite clamped FEM solid with
// cohesive tips is), and a stiff fluid (water's K_f) injected for one step of 10 ms:
//
// * the coupled solution, independently: one fluid step whose openings answer the pressures
//   through C_s itself (the monolithic system, solved by the fluid's Newton to round-off);
// * the serial iteration p_k -> walls w(p_k) -> the fluid answering with the anticipated C_DD
//   reaches it, contracting by |1 - 0.6| = 0.4 per iteration as the Robin analysis says (to
//   1e-9 of the pressure within 30 iterations; measured rate 0.400: the analysis is exact for
//   the linearised step, so 0.01 leaves room only for the fluid's own nonlinearity);
// * the plain fluid (nothing anticipated) in the same iteration diverges: its answer to a
//   wall change is K_f dV / V, and the gain K_f C / V ~ 1e5 >> 1.
TEST(CubicLawStep, AnticipatingTheCracksComplianceConvergesToTheCoupledSolution) {
  const double E = 1e5, a = 0.05;
  CrackNetwork net = straight_network(40, a, 0.0);
  const CrackCompliance dd = straight_crack_compliance(net, E);
  const Eigen::MatrixXd Cs = 0.6 * dd.compliance_m_per_pa;
  const int n = static_cast<int>(net.cells.size());
  FluidProperties water;
  water.viscosity_pa_s = 0.05;
  // The solid's reference state: the ellipse of 2 kPa, full of fluid at that pressure.
  const double p_ref = 2000;
  const Eigen::VectorXd w_ref = Cs * Eigen::VectorXd::Constant(n, p_ref);
  std::vector<double> mass(n), p_guess(n, p_ref);
  for (int i = 0; i < n; ++i) mass[i] = water.density(p_ref) * w_ref[i] * net.cells[i].length_m;
  const double q0 = 2e-4, dt = 1e-2;  // 2e-6 m^2 into a crack of 1.9e-4 m^2: +1 %
  auto solid = [&](const std::vector<double>& p) {
    Eigen::VectorXd dp(n);
    for (int i = 0; i < n; ++i) dp[i] = p[i] - p_ref;
    const Eigen::VectorXd w = w_ref + Cs * dp;
    CrackNetwork walls = net;
    for (int i = 0; i < n; ++i) walls.cells[i].opening_m = w[i];
    return walls;
  };

  // The monolithic solve: the network at p_ref, its openings answering through C_s exactly.
  OpeningResponse exact{&Cs, std::vector<double>(n, p_ref), 1.0};
  const FlowStepResult coupled = cubic_law_step(solid(p_guess), water, mass, p_guess, q0, dt, 0, &exact);

  std::vector<double> p = p_guess;
  double previous_error = 0, rate = 0;
  int iterations = 0;
  for (int k = 0; k < 30; ++k) {
    OpeningResponse anticipated{&dd.compliance_m_per_pa, p, 1.0};
    const FlowStepResult r = cubic_law_step(solid(p), water, mass, p, q0, dt, 0, &anticipated);
    double error = 0;
    for (int i = 0; i < n; ++i) error = std::max(error, std::abs(r.pressure_pa[i] - coupled.pressure_pa[i]));
    if (k > 0 && previous_error > 0) rate = error / previous_error;
    previous_error = error, p = r.pressure_pa, iterations = k + 1;
    if (error < 1e-9 * p_ref) break;
  }
  std::printf("[ measured ] anticipated compliance: %d iterations, last rate %.3f; coupled pressure %.6g Pa\n", iterations,
              rate, coupled.pressure_pa[n / 2]);
  EXPECT_LT(previous_error, 1e-9 * p_ref);
  EXPECT_NEAR(rate, 0.4, 0.01);
  // The coupled solution holds the injected volume: the pressure rose.
  EXPECT_GT(coupled.pressure_pa[n / 2], p_ref);

  // Without the anticipated response the same iteration runs away within a few steps.
  std::vector<double> q = p_guess;
  double first = 0, last = 0;
  for (int k = 0; k < 4; ++k) {
    FlowStepResult r;
    try {
      r = cubic_law_step(solid(q), water, mass, q, q0, dt, 0);
    } catch (const std::runtime_error&) {
      last = INFINITY;  // the walls closed under it: diverged
      break;
    }
    double error = 0;
    for (int i = 0; i < n; ++i) error = std::max(error, std::abs(r.pressure_pa[i] - coupled.pressure_pa[i]));
    if (k == 0) first = error;
    last = error, q = r.pressure_pa;
  }
  EXPECT_GT(last, 100 * first);
}

// The lag's two branches at the same scale, where the openings answer the pressures: the model
// solid's crack with 0.1 % more room than its fluid fills at 2 kPa closes onto the fluid by a
// small pressure drop (C_s dp), every cell full. With a lag at p_cav = 0 the step must give the
// no-lag solution (computed without the lag, 1e-9) and no lagging cell: the lag changes nothing
// where the fluid fills the crack, though the first iterate (0.1 % room against p / K_f = 1e-6)
// starts every cell on the lag branch.
TEST(CubicLawStep, WithTheSolidsResponseAFullCrackWithRoomClosesOntoItsFluidRatherThanLagging) {
  const double E = 1e5, a = 0.05, p_ref = 2000;
  CrackNetwork net = straight_network(40, a, 0.0);
  const Eigen::MatrixXd Cs = 0.6 * straight_crack_compliance(net, E).compliance_m_per_pa;
  const int n = static_cast<int>(net.cells.size());
  FluidProperties water;
  water.viscosity_pa_s = 0.05;
  const Eigen::VectorXd w = Cs * Eigen::VectorXd::Constant(n, p_ref);
  std::vector<double> mass(n), p(n, p_ref);
  for (int i = 0; i < n; ++i) {
    net.cells[i].opening_m = w[i];
    mass[i] = water.density(p_ref) * w[i] * net.cells[i].length_m / 1.001;
  }
  OpeningResponse response{&Cs, std::vector<double>(n, p_ref), 1.0};
  const FlowStepResult plain = cubic_law_step(net, water, mass, p, 0.0, 1e-3, 0, &response);
  water.cavitation_pressure_pa = 0.0;
  const FlowStepResult lagged = cubic_law_step(net, water, mass, p, 0.0, 1e-3, 0, &response);
  EXPECT_EQ(lagged.lagging_cells, 0);
  for (int i = 0; i < n; ++i) {
    EXPECT_GT(plain.pressure_pa[i], 0.5 * p_ref);  // the room costs little pressure
    EXPECT_NEAR(lagged.pressure_pa[i] / plain.pressure_pa[i], 1.0, 1e-9) << "cell " << i;
  }
}

}  // namespace
}  // namespace hydrofrac::lubrication
