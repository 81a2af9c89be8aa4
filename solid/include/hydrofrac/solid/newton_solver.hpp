#pragma once
// Quasi-static equilibrium by Newton-Raphson (solid.solver = "newton"): the same mesh, T3
// elements and cohesive laws as dynamic relaxation, solving r(u) = f_ext + f_coh + f_fluid -
// f_int = 0 directly instead of through damped pseudo-dynamics:
//
//   J du = r,   J = K_bulk - d f_coh / du    (the PPR tangent and the contact penalty,
//                                             SolidModel::interface_tangent)
//
// with a sparse LDL^T of the free dofs (Eigen's SimplicialLDLT), its symbolic analysis kept
// until the topology changes, and a backtracking line search on |r|. LDL^T reads one triangle;
// where J is not symmetric enough for it (checked on every solve) the pivoting LU solves J.
//
// Under volume control (solve_at_volume) an indefinite J is what a crack past its peak has,
// and the bordered system is still well posed: J is then factorised by a pivoting sparse LU
// and the exact Newton step taken. Fallback where that step does not reduce the residual,
// and in solve() wherever softening makes J indefinite (a non-positive pivot): each interface
// element's tangent is replaced by its symmetric part with the negative eigenvalues set to
// zero — a positive semi-definite modified tangent, so the step stays a descent direction and
// the iteration converges (linearly) through softening; the count is reported.
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cstdint>
#include <vector>

#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

struct NewtonSettings {
  std::uint32_t max_iterations = 50;
  std::uint32_t max_halvings = 8;  // line search: step 1, 1/2, ... 1/256
  bool trace = false;              // one line per iteration on stderr ([solid.newton] trace)
};

struct NewtonStatistics {
  std::uint64_t iterations = 0, factorizations = 0, symbolic_analyses = 0, modified_tangents = 0;
  std::uint64_t pivoted_factorizations = 0;  // tangents factorised by LU (indefinite, or not symmetric)
  std::uint64_t asymmetric_solves = 0;       // LDL^T missed J x = r (J not symmetric): solved by LU
};

class NewtonSolver {
 public:
  NewtonSolver(SolidModel& model, NewtonSettings settings = {});

  // Iterates until the relative residual is at most `tolerance` or max_iterations; the model's
  // u is the result (v is left at zero: a static solve has no velocity). Throws on a residual
  // that is not finite.
  RelaxationResult solve(double tolerance);
  // Volume control: equilibrium and crack volume f_p . u = `volume_m2` together, with the
  // uniform pressure p on `interfaces` as a second unknown (a bordered Newton system,
  //   J du - f_p dp = r,   f_p . du = V - f_p . u,
  // solved with the one factorisation of J: J a = r, J b = f_p, dp = (e - f_p . a) / (f_p . b),
  // du = a + dp b). A crack past its peak under prescribed pressure has no equilibrium nearby;
  // under a prescribed volume it has. `pressure_pa` is the start value and the result; the
  // interfaces carry it on return. Converged when the relative residual is at most
  // `tolerance` and |V - f_p . u| at most tolerance x V.
  RelaxationResult solve_at_volume(double tolerance, const std::vector<int>& interfaces, double volume_m2,
                                   double& pressure_pa);
  // The topology changed (insertion): the dof map and the symbolic analysis are redone.
  void model_changed();
  const NewtonStatistics& statistics() const { return stats_; }

 private:
  void assemble(bool modified);
  bool factorize();
  // J itself, indefinite and not quite symmetric (the unloading secants' mode coupling), by a
  // pivoting LU: LDL^T without pivoting is not backward stable on an indefinite J, and it
  // reads one triangle only. Returns false where J is singular.
  bool factorize_pivoted();
  // After factorize() found J positive definite: x = J^-1 rhs by LDL^T, checked, or by the
  // pivoting LU where LDL^T (which reads one triangle) missed because J is not symmetric.
  // Returns true where LDL^T's x stands (later solves with the same J may use ldlt_).
  bool solve_definite(const Eigen::VectorXd& rhs, Eigen::VectorXd& x);
  // |J x - r| / |r| an LDL^T step must meet; above it the asymmetry matters (the interface
  // tangents' central differences leave ~1e-7 of it, which does not).
  static constexpr double kLinearSolveTolerance = 1e-6;

  SolidModel& model_;
  NewtonSettings settings_;
  std::vector<int> free_;          // free dof -> model dof
  std::vector<int> map_;           // model dof -> free dof or -1
  std::vector<Eigen::Triplet<double>> bulk_;  // K_bulk over the free dofs
  Eigen::SparseMatrix<double> J_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  bool analysed_ = false, lu_analysed_ = false;
  Forces forces_;
  NewtonStatistics stats_;
};

}  // namespace hydrofrac::solid
