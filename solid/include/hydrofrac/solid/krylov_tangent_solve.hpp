#pragma once
// Newton's tangent solved by GMRES with a factorisation kept across iterations and windows
// (solid.newton.linear_solve = "krylov", tangent_solve.hpp).
//
// J = K + C differs from one Newton iteration, and one window, to the next only in C, the
// interface elements along the crack. The preconditioner P = K + C_mod, a modified tangent
// (symmetric positive definite), is factorised by LDL^T once and kept: GMRES on J with P^-1
// converges in about as many products as there are interface blocks whose tangent moved since
// P was built, each a back-substitution instead of a factorisation. J itself, non-symmetric
// and indefinite through softening, is solved to kLinearSolveTolerance, so the step is Newton's.
// P is refactorised (at the current state) when the topology changes, when a solve took more
// than `refresh_after` products (for the next tangent), or when GMRES misses its tolerance
// (then the solve is repeated with the fresh P). Asked whether J is definite
// (Indefinite::report), it factorises J itself, as "direct" does every iteration, and keeps
// that factorisation as P where it is.
#include <Eigen/SparseCholesky>

#include "hydrofrac/solid/gmres.hpp"
#include "hydrofrac/solid/tangent_solve.hpp"

namespace hydrofrac::solid {

struct KrylovSettings {
  int refresh_after = 12;      // GMRES products in one solve above which P is refreshed
  int max_iterations = 80;     // GMRES products per attempt
};

class KrylovTangentSolve final : public TangentSolve {
 public:
  KrylovTangentSolve(NewtonStatistics& stats, KrylovSettings settings = {}) : stats_(stats), settings_(settings) {}
  void set_bulk(const SparseMatrix& K) override;
  void forget() override { stale_ = true; }  // the next exact tangent refactorises P
  Status set_exact(const SparseMatrix& C, Indefinite indefinite, const ModifiedPart& modified) override;
  Status set_modified(const SparseMatrix& C_modified) override;
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double enough = 0) override;

 private:
  bool refactorize(const SparseMatrix& C_part);  // P = K + C_part
  GmresResult run_gmres(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance);
  NewtonStatistics& stats_;
  KrylovSettings settings_;
  SparseMatrix K_, C_;  // J = K_ + C_, applied as two products (J is never formed)
  ModifiedPart modified_;
  Eigen::SimplicialLDLT<SparseMatrix> preconditioner_;
  bool analysed_ = false, fresh_ = false, stale_ = true;
};

}  // namespace hydrofrac::solid
