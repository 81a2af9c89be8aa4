#pragma once
// The linear algebra of a Newton step on the solid (newton_solver.hpp): J x = b over the free
// dofs, with J = K + C, K the bulk stiffness (linear: fixed between topology changes) and C the
// interface elements' tangents — exact, or their positive semi-definite "modified" part, for
// which K + C is symmetric positive definite wherever the body is supported.
//
// Two strategies behind this seam (solid.newton.linear_solve):
//   "direct" (direct_tangent_solve.hpp): every tangent factorised (LDL^T, a pivoting LU where
//            J is indefinite or not symmetric) — exact, one factorisation per iteration;
//   "krylov" (krylov_tangent_solve.hpp): GMRES on J preconditioned by the LDL^T of a modified
//            tangent kept across iterations and windows — a few back-substitutions per step,
//            a factorisation when the topology changes or the kept one stops being close.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <functional>

namespace hydrofrac::solid {

struct NewtonStatistics {
  std::uint64_t iterations = 0, factorizations = 0, symbolic_analyses = 0, modified_tangents = 0;
  std::uint64_t pivoted_factorizations = 0;  // tangents factorised by LU (indefinite, or not symmetric)
  std::uint64_t asymmetric_solves = 0;       // LDL^T missed J x = r (J not symmetric): solved by LU
  std::uint64_t krylov_iterations = 0;       // GMRES products with J ("krylov")
  std::uint64_t krylov_solves = 0;           // GMRES solves ("krylov")
};

class TangentSolve {
 public:
  enum class Status {
    ready,       // solve() may be called
    indefinite,  // J is indefinite and the caller did not allow it (direct only)
    singular,    // J cannot be solved
  };
  using SparseMatrix = Eigen::SparseMatrix<double>;
  // The modified part of C at the current state, built on demand (a strategy that keeps a
  // factorisation asks for it when it refreshes one).
  using ModifiedPart = std::function<SparseMatrix()>;
  // |J x - b| / |b| a solve must meet: a checked LDL^T solve ("direct"), GMRES ("krylov"). Above
  // it J's asymmetry matters; the interface tangents' central differences leave ~1e-7 of it.
  static constexpr double kLinearSolveTolerance = 1e-6;

  virtual ~TangentSolve() = default;
  // The topology changed (or the first call): K over the free dofs, symmetric, both triangles.
  virtual void set_bulk(const SparseMatrix& K) = 0;
  // Drops what is kept from earlier solves that would change the next answers (a kept
  // factorisation), so that they depend on the state and the loads only.
  virtual void forget() = 0;
  // What set_exact does with an indefinite J.
  enum class Indefinite {
    solve,   // solve it (volume control, where the bordered system is well posed past a peak)
    report,  // find out, and return Status::indefinite (a factorisation of J)
    either,  // whichever is cheaper: "direct" finds out anyway, "krylov" solves it and leaves
             // the judgement to the caller's line search
  };
  // The exact tangent K + C for the next solves.
  virtual Status set_exact(const SparseMatrix& C, Indefinite indefinite, const ModifiedPart& modified) = 0;
  // The modified tangent K + C_modified (symmetric positive semi-definite C_modified).
  virtual Status set_modified(const SparseMatrix& C_modified) = 0;
  // x = J^-1 b for the tangent last set; false where the solve missed its tolerance (x is then
  // the best it found: the caller's line search judges the step). `enough`: a relative
  // residual |J x - b| / |b| that suffices for the caller (an inexact Newton step, Eisenstat &
  // Walker, SIAM J. Sci. Comput. 17, 1996): an iterative solve stops at the larger of it and
  // its own tolerance; a direct solve is exact anyway.
  virtual bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double enough = 0) = 0;
};

}  // namespace hydrofrac::solid
