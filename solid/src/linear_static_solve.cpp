#include "hydrofrac/solid/linear_static_solve.hpp"

#include <Eigen/SparseCholesky>
#include <stdexcept>
#include <string>

namespace hydrofrac::solid {

Eigen::VectorXd solve_linear_static(SolidModel& model) {
  for (std::size_t i = 0; i < model.interfaces().size(); ++i)
    for (const auto& h : model.interfaces()[i].history)
      if (!h.failed)
        throw std::runtime_error("linear static solve: interface element " + std::to_string(i) +
                                 " still carries cohesion; use dynamic relaxation");
  const int n = model.dofs();
  // Load vector: f_ext and the wall pressures, as dynamic relaxation sees them at u = 0.
  Forces at_rest;
  model.evaluate(Eigen::VectorXd::Zero(n), at_rest);
  std::vector<int> free, map(n, -1);
  for (int d = 0; d < n; ++d)
    if (!model.fixed[d]) map[d] = static_cast<int>(free.size()), free.push_back(d);
  const Eigen::SparseMatrix<double> K = model.stiffness_matrix();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(K.nonZeros());
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it)
      if (map[it.row()] >= 0 && map[col] >= 0) entries.emplace_back(map[it.row()], map[col], it.value());
  Eigen::SparseMatrix<double> Kff(free.size(), free.size());
  Kff.setFromTriplets(entries.begin(), entries.end());
  Eigen::VectorXd f(free.size());
  for (std::size_t k = 0; k < free.size(); ++k) f[k] = at_rest.residual[free[k]];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kff);
  Eigen::VectorXd uf;
  if (ldlt.info() == Eigen::Success) uf = ldlt.solve(f);
  if (ldlt.info() != Eigen::Success || !uf.allFinite())
    throw std::runtime_error("linear static solve: the stiffness matrix of the free dofs is singular; "
                             "fix enough dofs to remove rigid-body motions");
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < free.size(); ++k) u[free[k]] = uf[k];
  return u;
}

}  // namespace hydrofrac::solid
