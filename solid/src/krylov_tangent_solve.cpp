#include "hydrofrac/solid/krylov_tangent_solve.hpp"

#include <algorithm>

namespace hydrofrac::solid {

void KrylovTangentSolve::set_bulk(const SparseMatrix& K) {
  K_ = K;
  analysed_ = false;
  stale_ = true;
}

bool KrylovTangentSolve::refactorize(const SparseMatrix& C_modified) {
  const SparseMatrix P = K_ + C_modified;
  if (!analysed_) {
    preconditioner_.analyzePattern(P);
    analysed_ = true;
    ++stats_.symbolic_analyses;
  }
  preconditioner_.factorize(P);
  ++stats_.factorizations;
  const bool ok = preconditioner_.info() == Eigen::Success;
  stale_ = !ok;
  fresh_ = ok;
  return ok;
}

TangentSolve::Status KrylovTangentSolve::set_exact(const SparseMatrix& C, Indefinite indefinite,
                                                   const ModifiedPart& modified) {
  C_ = C;
  modified_ = modified;
  fresh_ = false;
  if (indefinite == Indefinite::report) {
    // Finding out costs what "direct" pays every iteration: LDL^T of J (its lower triangle).
    // Positive definite: it is the closest preconditioner there is, and kept.
    if (refactorize(C_) && preconditioner_.vectorD().minCoeff() > 0) return Status::ready;
    stale_ = true;
    return Status::indefinite;
  }
  // Otherwise, indefinite or not, J is what GMRES solves (the caller's line search and its
  // modified-tangent fallback judge the step).
  if (stale_ && !refactorize(modified_())) return Status::singular;
  return Status::ready;
}

TangentSolve::Status KrylovTangentSolve::set_modified(const SparseMatrix& C_modified) {
  ++stats_.modified_tangents;
  C_ = C_modified;
  modified_ = [C_modified] { return C_modified; };
  // J is then the preconditioner itself: one back-substitution solves it.
  return refactorize(C_modified) ? Status::ready : Status::singular;
}

GmresResult KrylovTangentSolve::run_gmres(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) {
  Eigen::VectorXd scratch(b.size());
  const LinearOperator apply_j = [&](const Eigen::VectorXd& in, Eigen::VectorXd& out) {
    out.noalias() = K_ * in;
    scratch.noalias() = C_ * in;
    out += scratch;
  };
  const LinearOperator apply_p_inverse = [&](const Eigen::VectorXd& in, Eigen::VectorXd& out) {
    out = preconditioner_.solve(in);
  };
  GmresSettings gs;
  gs.tolerance = tolerance;
  gs.max_iterations = settings_.max_iterations;
  gs.restart = settings_.max_iterations;
  x = Eigen::VectorXd::Zero(b.size());
  const GmresResult r = gmres(apply_j, apply_p_inverse, b, x, gs);
  stats_.krylov_iterations += static_cast<std::uint64_t>(r.iterations);
  ++stats_.krylov_solves;
  return r;
}

bool KrylovTangentSolve::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double enough) {
  const double tolerance = std::max(kLinearSolveTolerance, enough);
  GmresResult r = run_gmres(b, x, tolerance);
  if (!r.converged && !fresh_) {
    // The kept P is too far from J: refresh it at this state and solve again.
    if (refactorize(modified_())) r = run_gmres(b, x, tolerance);
  } else if (r.iterations > settings_.refresh_after) {
    stale_ = true;  // good enough for this step, too slow for the next
  }
  return r.converged && x.allFinite();
}

}  // namespace hydrofrac::solid
