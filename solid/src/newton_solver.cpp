#include "hydrofrac/solid/newton_solver.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hydrofrac::solid {

NewtonSolver::NewtonSolver(SolidModel& model, NewtonSettings settings) : model_(model), settings_(settings) {
  model_changed();
}

void NewtonSolver::model_changed() {
  const int n = model_.dofs();
  free_.clear();
  map_.assign(n, -1);
  for (int d = 0; d < n; ++d)
    if (!model_.fixed[d]) map_[d] = static_cast<int>(free_.size()), free_.push_back(d);
  // The bulk stiffness is linear: assembled once per topology.
  const Eigen::SparseMatrix<double> K = model_.stiffness_matrix();
  bulk_.clear();
  bulk_.reserve(K.nonZeros());
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it)
      if (map_[it.row()] >= 0 && map_[col] >= 0) bulk_.emplace_back(map_[it.row()], map_[col], it.value());
  analysed_ = false;
  lu_analysed_ = false;
}

void NewtonSolver::assemble(bool modified) {
  std::vector<Eigen::Triplet<double>> entries = bulk_;
  entries.reserve(bulk_.size() + 64 * model_.interfaces().size());
  for (int i = 0; i < static_cast<int>(model_.interfaces().size()); ++i) {
    Eigen::Matrix<double, 8, 8> k = model_.interface_tangent(i, model_.u);
    if (modified) {
      const Eigen::Matrix<double, 8, 8> sym = 0.5 * (k + k.transpose());
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>> eig(sym);
      k = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
    }
    const InterfaceNodes nodes = model_.interface_nodes(i);
    const int ids[4] = {nodes.face0[0], nodes.face0[1], nodes.face1[0], nodes.face1[1]};
    for (int a = 0; a < 8; ++a) {
      const int ra = map_[2 * ids[a / 2] + a % 2];
      if (ra < 0) continue;
      for (int b = 0; b < 8; ++b) {
        const int cb = map_[2 * ids[b / 2] + b % 2];
        // Every entry, zeros included: the pattern must not depend on the state, so that one
        // symbolic analysis serves until the topology changes.
        if (cb >= 0) entries.emplace_back(ra, cb, k(a, b));
      }
    }
  }
  J_.resize(static_cast<Eigen::Index>(free_.size()), static_cast<Eigen::Index>(free_.size()));
  J_.setFromTriplets(entries.begin(), entries.end());
}

bool NewtonSolver::factorize() {
  if (!analysed_) {
    ldlt_.analyzePattern(J_);
    analysed_ = true;
    ++stats_.symbolic_analyses;
  }
  ldlt_.factorize(J_);
  ++stats_.factorizations;
  return ldlt_.info() == Eigen::Success && ldlt_.vectorD().minCoeff() > 0;
}

bool NewtonSolver::factorize_pivoted() {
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

bool NewtonSolver::solve_definite(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
  // SimplicialLDLT reads J's lower triangle only: exact for a symmetric J. The cohesive
  // tangents are not quite symmetric (the unloading secants and the shear secant's dependence
  // on the opening couple the modes one way), and on kgd_verification LDL^T then solved another
  // system, |J x - r| / |r| up to 6e-2: Newton converged linearly (135 iterations over 16
  // windows where the exact step takes 33). One product checks the solve; where it missed, the
  // pivoting LU solves J itself.
  x = ldlt_.solve(rhs);
  const double scale = rhs.norm();
  if (!((J_ * x - rhs).norm() > kLinearSolveTolerance * scale)) return true;
  ++stats_.asymmetric_solves;
  if (!factorize_pivoted()) return true;  // singular for LU: keep LDL^T's step, the line search judges it
  x = lu_.solve(rhs);
  return false;
}

RelaxationResult NewtonSolver::solve(double tolerance) {
  RelaxationResult result;
  const int nf = static_cast<int>(free_.size());
  auto residual_free = [&](const Forces& f) {
    Eigen::VectorXd r(nf);
    for (int k = 0; k < nf; ++k) r[k] = f.residual[free_[k]];
    return r;
  };
  model_.evaluate(model_.u, forces_);
  for (std::uint32_t it = 0; it < settings_.max_iterations; ++it) {
    if (forces_.relative_residual() <= tolerance) break;
    const std::uint64_t modified_before = stats_.modified_tangents;
    assemble(false);
    const Eigen::VectorXd r = residual_free(forces_);
    Eigen::VectorXd du;
    if (!factorize()) {
      // Softening: the tangent is indefinite. Modified tangent (header).
      ++stats_.modified_tangents;
      assemble(true);
      if (!factorize() && ldlt_.info() != Eigen::Success)
        throw std::runtime_error("Newton solver: the modified tangent cannot be factorised (not enough supports?)");
      du = ldlt_.solve(r);  // the modified tangent is symmetric: LDL^T is exact on it
    } else {
      solve_definite(r, du);
    }
    if (!du.allFinite()) throw std::runtime_error("Newton solver: the linear solve gave a non-finite step");
    // Backtracking on |r|: take the largest step 2^-j that reduces it.
    const Eigen::VectorXd u0 = model_.u;
    const double r0 = r.norm();
    double alpha = 1.0;
    for (std::uint32_t j = 0;; ++j) {
      for (int k = 0; k < nf; ++k) model_.u[free_[k]] = u0[free_[k]] + alpha * du[k];
      model_.evaluate(model_.u, forces_);
      const double r1 = residual_free(forces_).norm();
      if ((std::isfinite(r1) && r1 < (1.0 - 1e-4 * alpha) * r0) || j >= settings_.max_halvings) break;
      alpha *= 0.5;
    }
    if (settings_.trace)
      std::fprintf(stderr, "[solid] newton iteration %u: %s tangent, step %.4g, residual %.3e -> %.3e\n", it,
                   stats_.modified_tangents > modified_before ? "modified" : "definite", alpha, r0,
                   residual_free(forces_).norm());
    ++result.iterations;
    ++stats_.iterations;
  }
  model_.v.setZero();
  result.residual = forces_.relative_residual();
  if (!std::isfinite(result.residual))
    throw std::runtime_error("Newton solver: the residual is not finite after " + std::to_string(result.iterations) +
                             " iterations; check the loads");
  result.converged = result.residual <= tolerance;
  return result;
}

RelaxationResult NewtonSolver::solve_at_volume(double tolerance, const std::vector<int>& interfaces, double volume_m2,
                                               double& pressure_pa) {
  RelaxationResult result;
  const int nf = static_cast<int>(free_.size());
  const Eigen::VectorXd fp_all = model_.unit_pressure_load(interfaces);
  Eigen::VectorXd fp(nf);
  for (int k = 0; k < nf; ++k) fp[k] = fp_all[free_[k]];
  auto set_pressure = [&](double p) {
    for (int i : interfaces) model_.interfaces()[i].pressure_pa = p;
  };
  auto residual_free = [&](const Forces& f) {
    Eigen::VectorXd r(nf);
    for (int k = 0; k < nf; ++k) r[k] = f.residual[free_[k]];
    return r;
  };
  auto volume_error = [&]() { return volume_m2 - fp_all.dot(model_.u); };
  const double volume_scale = std::max(std::abs(volume_m2), 1e-300);
  set_pressure(pressure_pa);
  model_.evaluate(model_.u, forces_);
  double e = volume_error();
  for (std::uint32_t it = 0; it < settings_.max_iterations; ++it) {
    if (forces_.relative_residual() <= tolerance && std::abs(e) <= tolerance * volume_scale) break;
    const Eigen::VectorXd r = residual_free(forces_);
    const Eigen::VectorXd u0 = model_.u;
    const double p0 = pressure_pa;
    // One bordered step with the tangent as it is, factorised (softening makes it indefinite,
    // which the volume constraint tolerates: the constrained problem is stable past the peak);
    // if that step does not reduce the residual, or cannot be factorised, the positive
    // semi-definite modified tangent instead (header).
    bool accepted = false;
    for (int attempt = 0; attempt < 2 && !accepted; ++attempt) {
      const bool modified = attempt == 1;
      assemble(modified);
      const bool definite = factorize();
      if (modified) ++stats_.modified_tangents;
      const bool pivoted = !modified && !definite;
      if (pivoted && !factorize_pivoted()) continue;
      if (modified && !definite && ldlt_.info() != Eigen::Success)
        throw std::runtime_error("Newton solver: the modified tangent cannot be factorised (not enough supports?)");
      Eigen::VectorXd a, b;
      if (pivoted) {
        a = lu_.solve(r);
        b = lu_.solve(fp);
      } else if (modified) {
        a = ldlt_.solve(r);  // symmetric by construction
        b = ldlt_.solve(fp);
      } else if (solve_definite(r, a)) {
        b = ldlt_.solve(fp);
      } else {
        b = lu_.solve(fp);  // solve_definite fell back to the LU: J is not symmetric enough
      }
      const double fb = fp.dot(b);
      if (!(std::abs(fb) > 0) || !std::isfinite(fb) || !a.allFinite() || !b.allFinite()) {
        if (modified)
          throw std::runtime_error("Newton solver: the volume-controlled step is singular (f_p . J^-1 f_p = " +
                                   std::to_string(fb) + "): is any crack face loaded?");
        continue;
      }
      const double dp = (e - fp.dot(a)) / fb;
      const Eigen::VectorXd du = a + dp * b;
      // Backtracking on the residual with the volume error as a force: |e| ||f_p|| / |f_p . b|.
      const double volume_weight = fp.norm() / std::abs(fb);
      const double merit0 = std::hypot(r.norm(), volume_weight * e);
      double alpha = 1.0;
      for (std::uint32_t j = 0;; ++j) {
        for (int k = 0; k < nf; ++k) model_.u[free_[k]] = u0[free_[k]] + alpha * du[k];
        pressure_pa = p0 + alpha * dp;
        set_pressure(pressure_pa);
        model_.evaluate(model_.u, forces_);
        e = volume_error();
        const double merit = std::hypot(residual_free(forces_).norm(), volume_weight * e);
        if (std::isfinite(merit) && merit < (1.0 - 1e-4 * alpha) * merit0) {
          accepted = true;
          break;
        }
        if (j >= settings_.max_halvings) break;
        alpha *= 0.5;
      }
      if (settings_.trace)
        std::fprintf(stderr,
                     "[solid] newton (volume) iteration %u: %s tangent, step %.4g%s, residual %.3e -> %.3e, "
                     "volume error %.3e, pressure %.6e Pa\n",
                     it, modified ? "modified" : (pivoted ? "indefinite (LU)" : "definite"), alpha,
                     accepted ? "" : " (rejected)", r.norm(), residual_free(forces_).norm(), e / volume_scale,
                     pressure_pa);
      if (!accepted && modified) accepted = true;  // the modified step's last try stands
      if (!accepted) {  // back to the iteration's start for the modified tangent
        model_.u = u0;
        pressure_pa = p0;
        set_pressure(p0);
        model_.evaluate(model_.u, forces_);
        e = volume_error();
      }
    }
    ++result.iterations;
    ++stats_.iterations;
  }
  model_.v.setZero();
  result.residual = std::max(forces_.relative_residual(), std::abs(e) / volume_scale);
  if (!std::isfinite(result.residual) || !std::isfinite(pressure_pa))
    throw std::runtime_error("Newton solver: the volume-controlled solve is not finite after " +
                             std::to_string(result.iterations) + " iterations (pressure " +
                             std::to_string(pressure_pa) + " Pa)");
  result.converged = result.residual <= tolerance;
  return result;
}

}  // namespace hydrofrac::solid
