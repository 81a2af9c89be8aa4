#pragma once
// Restarted GMRES with right preconditioning (Saad, Iterative Methods for Sparse Linear
// Systems, 2nd ed., alg. 9.5): solves A x = b for a general (non-symmetric, indefinite) A given
// as a product, with M^-1 applied to each Krylov vector. With right preconditioning the
// residual GMRES minimises is the true one, |b - A x|, so the tolerance means what it says.
// Modified Gram-Schmidt, Givens rotations on the Hessenberg matrix.
#include <Eigen/Core>
#include <functional>

namespace hydrofrac::solid {

struct GmresSettings {
  double tolerance = 1e-6;  // on |b - A x| / |b|
  int restart = 40;         // Krylov vectors kept before a restart
  int max_iterations = 120; // products with A in all
};

struct GmresResult {
  int iterations = 0;            // products with A (and applications of M^-1)
  double relative_residual = 0;  // |b - A x| / |b| at return
  bool converged = false;
};

using LinearOperator = std::function<void(const Eigen::VectorXd& in, Eigen::VectorXd& out)>;

// `x` is the initial guess on entry (its size must be b's) and the solution on return.
GmresResult gmres(const LinearOperator& apply_a, const LinearOperator& apply_m_inverse, const Eigen::VectorXd& b,
                  Eigen::VectorXd& x, const GmresSettings& settings = {});

}  // namespace hydrofrac::solid
