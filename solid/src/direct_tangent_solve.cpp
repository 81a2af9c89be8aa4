#include "hydrofrac/solid/direct_tangent_solve.hpp"

namespace hydrofrac::solid {

void DirectTangentSolve::set_bulk(const SparseMatrix& K) {
  K_ = K;
  analysed_ = lu_analysed_ = false;
}

bool DirectTangentSolve::factorize() {
  if (!analysed_) {
    ldlt_.analyzePattern(J_);
    analysed_ = true;
    ++stats_.symbolic_analyses;
  }
  ldlt_.factorize(J_);
  ++stats_.factorizations;
  return ldlt_.info() == Eigen::Success && ldlt_.vectorD().minCoeff() > 0;
}

bool DirectTangentSolve::factorize_pivoted() {
  J_.makeCompressed();
  if (!lu_analysed_) {
    lu_.analyzePattern(J_);
    lu_analysed_ = true;
    ++stats_.symbolic_analyses;
  }
  lu_.factorize(J_);
  ++stats_.pivoted_factorizations;
  return lu_.info() == Eigen::Success;
}

TangentSolve::Status DirectTangentSolve::set_exact(const SparseMatrix& C, Indefinite indefinite, const ModifiedPart&) {
  // C holds every entry of its interface blocks, zeros included, so J's pattern depends on the
  // topology only and one symbolic analysis serves until it changes.
  J_ = K_ + C;
  if (factorize()) {
    use_ = Use::ldlt_checked;
    return Status::ready;
  }
  if (indefinite != Indefinite::solve) return Status::indefinite;
  // LDL^T without pivoting is not backward stable on an indefinite J: the pivoting LU.
  if (!factorize_pivoted()) return Status::singular;
  use_ = Use::lu;
  return Status::ready;
}

TangentSolve::Status DirectTangentSolve::set_modified(const SparseMatrix& C_modified) {
  J_ = K_ + C_modified;
  ++stats_.modified_tangents;
  // A non-positive pivot on the modified tangent (a mechanism the supports leave) is still
  // solved: the line search judges the step. Only a failed factorisation is singular.
  factorize();
  if (ldlt_.info() != Eigen::Success) return Status::singular;
  use_ = Use::ldlt_exact;  // symmetric by construction: LDL^T is exact on it
  return Status::ready;
}

bool DirectTangentSolve::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double) {
  if (use_ == Use::lu) {
    x = lu_.solve(b);
    return true;
  }
  x = ldlt_.solve(b);
  if (use_ == Use::ldlt_exact) return true;
  // SimplicialLDLT reads J's lower triangle only: exact for a symmetric J. On kgd_verification
  // LDL^T solved another system, |J x - r| / |r| up to 6e-2, and Newton converged linearly
  // (135 iterations over 16 windows where the exact step takes 33). One product checks the
  // solve; where it missed, the pivoting LU solves J itself, and later solves with this J too.
  if (!((J_ * x - b).norm() > kLinearSolveTolerance * b.norm())) return true;
  ++stats_.asymmetric_solves;
  if (!factorize_pivoted()) return true;  // singular for LU: keep LDL^T's step, the line search judges it
  use_ = Use::lu;
  x = lu_.solve(b);
  return true;
}

}  // namespace hydrofrac::solid
