// Restarted right-preconditioned GMRES (solid/gmres.hpp), against a dense LU of the same
// system: a non-symmetric indefinite matrix like the solid's tangent through softening.
#include "hydrofrac/solid/gmres.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace hydrofrac::solid {
namespace {

// A 1D convection-diffusion stencil (non-symmetric) with a few negative diagonal entries
// (indefinite), n x n, well conditioned enough for a 1e-10 comparison.
Eigen::MatrixXd test_matrix(int n) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = (i % 17 == 5) ? -3.0 : 4.0;
    if (i > 0) a(i, i - 1) = -1.6;
    if (i + 1 < n) a(i, i + 1) = -0.4;
  }
  return a;
}

LinearOperator product(const Eigen::MatrixXd& a) {
  return [&a](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = a * in; };
}

const LinearOperator kIdentity = [](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = in; };

Eigen::VectorXd random_vector(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

TEST(Gmres, SolvesANonSymmetricIndefiniteSystemToItsTolerance) {
  const int n = 120;
  const Eigen::MatrixXd a = test_matrix(n);
  const Eigen::VectorXd b = random_vector(n);
  const Eigen::VectorXd exact = a.partialPivLu().solve(b);
  GmresSettings s;
  s.tolerance = 1e-10;
  s.restart = n;
  s.max_iterations = n;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const GmresResult r = gmres(product(a), kIdentity, b, x, s);
  ASSERT_TRUE(r.converged) << r.relative_residual;
  // The reported residual is the true one (right preconditioning), and within the tolerance.
  EXPECT_NEAR(r.relative_residual, (b - a * x).norm() / b.norm(), 1e-14);
  EXPECT_LE(r.relative_residual, 1e-10);
  // |x - x*| <= cond(A) |r| / |A|-ish: 1e-8 of |x*| for this condition number (~10).
  EXPECT_LT((x - exact).norm(), 1e-8 * exact.norm());
}

TEST(Gmres, AnExactPreconditionerConvergesInOneProduct) {
  const int n = 80;
  const Eigen::MatrixXd a = test_matrix(n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu = a.partialPivLu();
  const LinearOperator inverse = [&lu](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = lu.solve(in); };
  const Eigen::VectorXd b = random_vector(n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const GmresResult r = gmres(product(a), inverse, b, x, {});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT((a * x - b).norm(), 1e-12 * b.norm());
}

TEST(Gmres, ANearbyPreconditionerNeedsAboutAsManyProductsAsTheChangeHasRank) {
  // The Newton use: P = A0 factorised, A = A0 + a rank-3 change. GMRES on A P^-1 = I + low
  // rank converges in at most rank + 1 products in exact arithmetic.
  const int n = 100;
  const Eigen::MatrixXd a0 = test_matrix(n);
  Eigen::MatrixXd a = a0;
  for (int k = 0; k < 3; ++k) a(10 * k + 3, 40 + k) += 2.0, a(40 + k, 10 * k + 3) -= 1.0;  // rank <= 6
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu = a0.partialPivLu();
  const LinearOperator inverse = [&lu](const Eigen::VectorXd& in, Eigen::VectorXd& out) { out = lu.solve(in); };
  const Eigen::VectorXd b = random_vector(n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  GmresSettings s;
  s.tolerance = 1e-10;
  const GmresResult r = gmres(product(a), inverse, b, x, s);
  ASSERT_TRUE(r.converged) << r.relative_residual;
  EXPECT_LE(r.iterations, 7);
  EXPECT_LT((a * x - b).norm(), 1e-10 * b.norm());
}

TEST(Gmres, RestartedStillConvergesAndReportsAMissedTolerance) {
  const int n = 120;
  const Eigen::MatrixXd a = test_matrix(n);
  const Eigen::VectorXd b = random_vector(n);
  GmresSettings s;
  s.tolerance = 1e-9;
  s.restart = 10;
  s.max_iterations = 2000;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const GmresResult r = gmres(product(a), kIdentity, b, x, s);
  ASSERT_TRUE(r.converged) << r.relative_residual;
  EXPECT_GT(r.iterations, 10) << "did not restart";
  EXPECT_LT((a * x - b).norm(), 1e-9 * b.norm());
  // Too few products for the tolerance: not converged, and says so with the residual it has.
  s.max_iterations = 3;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  const GmresResult short_run = gmres(product(a), kIdentity, b, y, s);
  EXPECT_FALSE(short_run.converged);
  EXPECT_EQ(short_run.iterations, 3);
  EXPECT_NEAR(short_run.relative_residual, (b - a * y).norm() / b.norm(), 1e-14);
}

TEST(Gmres, AZeroRightHandSideGivesZero) {
  const Eigen::MatrixXd a = test_matrix(10);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(10);
  const GmresResult r = gmres(product(a), kIdentity, Eigen::VectorXd::Zero(10), x, {});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(x.norm(), 0.0);
}

}  // namespace
}  // namespace hydrofrac::solid
