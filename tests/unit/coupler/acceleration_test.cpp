// The accelerations alone, on fixed-point problems x = H(x) with a known answer: IQN-ILS
// solves an affine H exactly once it has as many independent columns as unknowns; Aitken's
// factor is the secant one; a rank-deficient least-squares system is filtered, never a NaN;
// reused windows carry over and are dropped when the layout changes.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "hydrofrac/coupler/aitken_relaxation.hpp"
#include "hydrofrac/coupler/constant_relaxation.hpp"
#include "hydrofrac/coupler/iqn_ils.hpp"

namespace hydrofrac::coupler {
namespace {

// H(x) = A x + b with a spectral radius far above 1: plain iteration diverges.
struct Affine {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return A * x + b; }
  Eigen::VectorXd fixed_point() const {
    return (Eigen::MatrixXd::Identity(b.size(), b.size()) - A).lu().solve(b);
  }
};

Affine stiff_affine(int n) {
  Affine h;
  h.A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    h.A(i, i) = -50.0 * (i + 1);
    if (i + 1 < n) h.A(i, i + 1) = 3.0;
  }
  h.b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  return h;
}

// Iterates until |H(x) - x| <= tol |H(x)|; returns the iterations taken (or max + 1).
int iterate(Acceleration& acc, const Affine& h, Eigen::VectorXd& x, int max_iterations, double tol) {
  for (int k = 1; k <= max_iterations; ++k) {
    const Eigen::VectorXd y = h(x);
    if ((y - x).norm() <= tol * y.norm()) return k;
    x = acc.next(x, y);
    EXPECT_TRUE(x.allFinite()) << "iteration " << k;
  }
  return max_iterations + 1;
}

TEST(IqnIls, SolvesAnAffineMapInAtMostUnknownsPlusTwoIterations) {
  const int n = 6;
  const Affine h = stiff_affine(n);
  AccelerationSettings s;
  s.filter = "qr2";
  s.filter_limit = 1e-12;
  IqnIls acc(s);
  acc.start_window(true);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  // One relaxation step, then n secant columns determine A's action exactly (Degroote 2009):
  // the step after the n-th column lands on the fixed point. Exact in exact arithmetic; the
  // relative residual 1e-8 leaves room for the round-off of the least-squares solve (the
  // first n + 1 residuals stay near 1, the next is 2.5e-10 measured).
  const int k = iterate(acc, h, x, 50, 1e-8);
  EXPECT_LE(k, n + 2);
  EXPECT_LT((x - h.fixed_point()).norm(), 1e-8 * h.fixed_point().norm());
}

TEST(IqnIls, ReusedColumnsSolveTheNextWindowAtOnce) {
  const int n = 4;
  Affine h = stiff_affine(n);
  AccelerationSettings s;
  s.filter_limit = 1e-12;
  s.windows_reused = 5;
  IqnIls acc(s);
  acc.start_window(true);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  iterate(acc, h, x, 50, 1e-10);
  acc.end_window();
  // The same operator with another right-hand side (a new window of a linear problem): the
  // reused columns already span the space, so the first step is a Newton step.
  h.b *= 3.0;
  acc.start_window(false);
  const int again = iterate(acc, h, x, 50, 1e-10);
  EXPECT_LE(again, 3);
  EXPECT_GT(acc.stored_columns(), 0u);
  // A new layout drops them.
  acc.end_window();
  acc.start_window(true);
  EXPECT_EQ(acc.stored_columns(), 0u);
}

TEST(IqnIls, RankDeficientColumnsAreFilteredNeverANan) {
  // H(x) = b for every x (A = 0): all residual differences are -dx, and a step that does not
  // move x (or repeats one) gives a zero or repeated column.
  AccelerationSettings s;
  for (const char* filter : {"qr1", "qr2", "none"}) {
    s.filter = filter;
    IqnIls acc(s);
    acc.start_window(true);
    const Eigen::VectorXd x = Eigen::VectorXd::Ones(3), y = Eigen::VectorXd::Constant(3, 2.0);
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd next = acc.next(x, y);  // the same pair again and again
      ASSERT_TRUE(next.allFinite()) << filter << ", iteration " << k;
    }
    EXPECT_EQ(acc.columns_used(), 0u) << filter;  // zero columns were all dropped
  }
  // Two collinear columns: QR2 keeps one.
  s.filter = "qr2";
  IqnIls acc(s);
  acc.start_window(true);
  const Eigen::VectorXd d = Eigen::Vector3d(1, 2, 3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  acc.next(x, x + d);
  acc.next(x, x + 2 * d);
  const Eigen::VectorXd out = acc.next(x, x + 3 * d);
  EXPECT_TRUE(out.allFinite());
  EXPECT_EQ(acc.columns_used(), 1u);
  EXPECT_EQ(acc.columns_filtered(), 1u);
}

TEST(AitkenRelaxation, TakesTheSecantFactorOnAScalarProblem) {
  // H(x) = a x + b: after one step with omega0, Aitken's factor is 1 / (1 - a), which lands
  // on the fixed point b / (1 - a) in one more step.
  const double a = -20, b = 3;
  AitkenRelaxation acc(0.1);
  acc.start_window(true);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.0);
  auto h = [&](const Eigen::VectorXd& v) { return Eigen::VectorXd::Constant(1, a * v[0] + b); };
  x = acc.next(x, h(x));
  EXPECT_DOUBLE_EQ(acc.last_relaxation(), 0.1);
  x = acc.next(x, h(x));
  EXPECT_NEAR(acc.last_relaxation(), 1.0 / (1.0 - a), 1e-12);
  EXPECT_NEAR(x[0], b / (1.0 - a), 1e-12);
}

TEST(ConstantRelaxation, DivergesAboveAndConvergesBelowTwoOverOnePlusR) {
  // Scalar H(x) = -r x + b: the error's factor is 1 - omega (1 + r).
  const double r = 10;
  auto run = [&](double omega) {
    ConstantRelaxation acc(omega);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
    for (int k = 0; k < 60; ++k) x = acc.next(x, Eigen::VectorXd::Constant(1, -r * x[0] + 1.0));
    return std::abs(x[0] - 1.0 / (1.0 + r));
  };
  EXPECT_LT(run(1.9 / (1 + r)), 1e-3);
  EXPECT_GT(run(2.1 / (1 + r)), 1.0);
}

}  // namespace
}  // namespace hydrofrac::coupler
