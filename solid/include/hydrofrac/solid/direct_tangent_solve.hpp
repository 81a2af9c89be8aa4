#pragma once
// Newton's tangent solved directly (solid.newton.linear_solve = "direct", tangent_solve.hpp):
// each tangent is factorised by Eigen's SimplicialLDLT, its symbolic analysis kept until the
// topology changes. LDL^T reads one triangle; the cohesive tangents are not quite symmetric
// (unloading secants, the shear secant's dependence on the opening), so each LDL^T solve is
// checked and, where it missed, J itself is solved by a pivoting sparse LU (Eigen's SparseLU,
// COLAMD) — also the factorisation of an indefinite J under volume control.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "hydrofrac/solid/tangent_solve.hpp"

namespace hydrofrac::solid {

class DirectTangentSolve final : public TangentSolve {
 public:
  explicit DirectTangentSolve(NewtonStatistics& stats) : stats_(stats) {}
  void set_bulk(const SparseMatrix& K) override;
  void forget() override {}  // each tangent is factorised anew: nothing kept changes an answer
  Status set_exact(const SparseMatrix& C, Indefinite indefinite, const ModifiedPart& modified) override;
  Status set_modified(const SparseMatrix& C_modified) override;
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double enough = 0) override;

 private:
  bool factorize();  // LDL^T; true where J is positive definite
  bool factorize_pivoted();
  NewtonStatistics& stats_;
  SparseMatrix K_, J_;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
  bool analysed_ = false, lu_analysed_ = false;
  enum class Use { ldlt_checked, ldlt_exact, lu } use_ = Use::ldlt_checked;
};

}  // namespace hydrofrac::solid
