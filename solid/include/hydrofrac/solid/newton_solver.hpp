#pragma once
// Quasi-static equilibrium by Newton-Raphson (solid.solver = "newton"): the same mesh, T3
// elements and cohesive laws as dynamic relaxation, solving r(u) = f_ext + f_coh + f_fluid -
// f_int = 0 directly instead of through damped pseudo-dynamics:
//
//   J du = r,   J = K_bulk - d f_coh / du    (the PPR tangent and the contact penalty,
//                                             SolidModel::interface_tangent)
//
// with the linear solve behind a seam (tangent_solve.hpp): every tangent factorised ("direct"),
// or GMRES preconditioned by a factorisation kept across iterations and windows ("krylov"), and
// a backtracking line search on |r|.
//
// Under volume control (solve_at_volume) an indefinite J is what a crack past its peak has,
// and the bordered system is still well posed: the exact Newton step is taken. Fallback where
// the exact step does not reduce the residual, and in solve() wherever softening makes J
// indefinite (a non-positive pivot, "direct"): each interface element's tangent is replaced by
// its symmetric part with the negative eigenvalues set to zero — a positive semi-definite
// modified tangent, so the step stays a descent direction and the iteration converges
// (linearly) through softening; the count is reported.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>
#include <vector>

#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/krylov_tangent_solve.hpp"
#include "hydrofrac/solid/solid_model.hpp"
#include "hydrofrac/solid/tangent_solve.hpp"

namespace hydrofrac::solid {

struct NewtonSettings {
  std::uint32_t max_iterations = 50;
  std::uint32_t max_halvings = 8;  // line search: step 1, 1/2, ... 1/256
  bool trace = false;              // one line per iteration on stderr ([solid.newton] trace)
  enum class LinearSolve { direct, krylov } linear_solve = LinearSolve::direct;  // tangent_solve.hpp
  KrylovSettings krylov;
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
  // solved with two solves of one tangent: J a = r, J b = f_p, dp = (e - f_p . a) / (f_p . b),
  // du = a + dp b). A crack past its peak under prescribed pressure has no equilibrium nearby;
  // under a prescribed volume it has. `pressure_pa` is the start value and the result; the
  // interfaces carry it on return. Converged when the relative residual is at most
  // `tolerance` and |V - f_p . u| at most tolerance x V.
  RelaxationResult solve_at_volume(double tolerance, const std::vector<int>& interfaces, double volume_m2,
                                   double& pressure_pa);
  // The topology changed (insertion): the dof map and the symbolic analysis are redone.
  void model_changed();
  // The next solves depend on the state and the loads only, not on factorisations kept from
  // earlier solves ("krylov"): for a window that an implicit scheme may repeat.
  void forget_kept_factorization() { tangent_->forget(); }
  const NewtonStatistics& statistics() const { return stats_; }

 private:
  // C, the interface elements' part of J over the free dofs (exact, or modified: header), with
  // every entry of each element's block, zeros included, so that its pattern depends on the
  // topology only.
  Eigen::SparseMatrix<double> interface_part(bool modified) const;
  Eigen::VectorXd residual_free(const Forces& f) const;
  // u = u0 + alpha du on the free dofs for the largest alpha = 2^-j that reduces |r| below
  // (1 - 1e-4 alpha) r0; returns alpha, and whether that decrease was found.
  std::pair<double, bool> line_search(const Eigen::VectorXd& u0, const Eigen::VectorXd& du, double r0);

  SolidModel& model_;
  NewtonSettings settings_;
  std::vector<int> free_;          // free dof -> model dof
  std::vector<int> map_;           // model dof -> free dof or -1
  Forces forces_;
  NewtonStatistics stats_;
  std::unique_ptr<TangentSolve> tangent_;
};

}  // namespace hydrofrac::solid
