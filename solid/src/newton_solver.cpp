#include "hydrofrac/solid/newton_solver.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "hydrofrac/solid/direct_tangent_solve.hpp"

namespace hydrofrac::solid {

NewtonSolver::NewtonSolver(SolidModel& model, NewtonSettings settings) : model_(model), settings_(settings) {
  if (settings_.linear_solve == NewtonSettings::LinearSolve::krylov)
    tangent_ = std::make_unique<KrylovTangentSolve>(stats_, settings_.krylov);
  else
    tangent_ = std::make_unique<DirectTangentSolve>(stats_);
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
  std::vector<Eigen::Triplet<double>> bulk;
  bulk.reserve(K.nonZeros());
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it)
      if (map_[it.row()] >= 0 && map_[col] >= 0) bulk.emplace_back(map_[it.row()], map_[col], it.value());
  const auto nf = static_cast<Eigen::Index>(free_.size());
  Eigen::SparseMatrix<double> K_free(nf, nf);
  K_free.setFromTriplets(bulk.begin(), bulk.end());
  tangent_->set_bulk(K_free);
  if (settings_.trace)
    std::fprintf(stderr, "[solid] newton: %lld free dofs, K with %lld nonzeros\n", static_cast<long long>(nf),
                 static_cast<long long>(K_free.nonZeros()));
}

Eigen::SparseMatrix<double> NewtonSolver::interface_part(bool modified) const {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(64 * model_.interfaces().size());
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
        if (cb >= 0) entries.emplace_back(ra, cb, k(a, b));
      }
    }
  }
  const auto nf = static_cast<Eigen::Index>(free_.size());
  Eigen::SparseMatrix<double> C(nf, nf);
  C.setFromTriplets(entries.begin(), entries.end());
  return C;
}

Eigen::VectorXd NewtonSolver::residual_free(const Forces& f) const {
  Eigen::VectorXd r(static_cast<Eigen::Index>(free_.size()));
  for (std::size_t k = 0; k < free_.size(); ++k) r[static_cast<Eigen::Index>(k)] = f.residual[free_[k]];
  return r;
}

std::pair<double, bool> NewtonSolver::line_search(const Eigen::VectorXd& u0, const Eigen::VectorXd& du, double r0) {
  const int nf = static_cast<int>(free_.size());
  double alpha = 1.0;
  for (std::uint32_t j = 0;; ++j) {
    for (int k = 0; k < nf; ++k) model_.u[free_[k]] = u0[free_[k]] + alpha * du[k];
    model_.evaluate(model_.u, forces_);
    const double r1 = residual_free(forces_).norm();
    if (std::isfinite(r1) && r1 < (1.0 - 1e-4 * alpha) * r0) return {alpha, true};
    if (j >= settings_.max_halvings) return {alpha, false};
    alpha *= 0.5;
  }
}

RelaxationResult NewtonSolver::solve(double tolerance) {
  RelaxationResult result;
  const TangentSolve::ModifiedPart modified_part = [this] { return interface_part(true); };
  model_.evaluate(model_.u, forces_);
  bool ask_definite = false;
  for (std::uint32_t it = 0; it < settings_.max_iterations; ++it) {
    if (forces_.relative_residual() <= tolerance) break;
    const Eigen::VectorXd r = residual_free(forces_);
    const Eigen::VectorXd u0 = model_.u;
    const double r0 = r.norm();
    // While Newton converges with full steps, an inexact step that would reach the tolerance if
    // the problem were linear, with a factor 10 to spare, and never looser than 1e-3 (Eisenstat
    // & Walker's forcing terms serve the same end); once the line search has been needed, each
    // step to the linear solve's own tolerance.
    const double enough = ask_definite ? 0.0 : std::min(1e-3, 0.1 * tolerance / forces_.relative_residual());
    // The exact tangent; where it is indefinite (softening), or where its step does not reduce
    // the residual, the modified tangent (header). Whether J is definite is asked once a step
    // of this solve has needed the line search ("krylov" would have to factorise J to know:
    // until then the full steps say Newton is converging).
    bool modified = tangent_->set_exact(interface_part(false), ask_definite ? TangentSolve::Indefinite::report
                                                                            : TangentSolve::Indefinite::either,
                                        modified_part) != TangentSolve::Status::ready;
    std::pair<double, bool> step{0.0, false};
    for (;; modified = true) {
      if (modified && tangent_->set_modified(interface_part(true)) != TangentSolve::Status::ready)
        throw std::runtime_error("Newton solver: the modified tangent cannot be factorised (not enough supports?)");
      Eigen::VectorXd du;
      const bool solved = tangent_->solve(r, du, enough);
      if (!du.allFinite()) throw std::runtime_error("Newton solver: the linear solve gave a non-finite step");
      if (!solved && settings_.trace)
        std::fprintf(stderr, "[solid] newton iteration %u: the linear solve missed its tolerance\n", it);
      step = line_search(u0, du, r0);
      if (step.first < 1.0) ask_definite = true;
      if (step.second || modified) break;
      if (settings_.trace)
        std::fprintf(stderr, "[solid] newton iteration %u: the exact step did not reduce the residual\n", it);
    }
    if (settings_.trace)
      std::fprintf(stderr, "[solid] newton iteration %u: %s tangent, step %.4g, residual %.3e -> %.3e\n", it,
                   modified ? "modified" : "exact", step.first, r0, residual_free(forces_).norm());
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
  const TangentSolve::ModifiedPart modified_part = [this] { return interface_part(true); };
  const Eigen::VectorXd fp_all = model_.unit_pressure_load(interfaces);
  Eigen::VectorXd fp(nf);
  for (int k = 0; k < nf; ++k) fp[k] = fp_all[free_[k]];
  auto set_pressure = [&](double p) {
    for (int i : interfaces) model_.interfaces()[i].pressure_pa = p;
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
    // One bordered step with the tangent as it is (softening makes it indefinite, which the
    // volume constraint tolerates: the constrained problem is stable past the peak); if that
    // step does not reduce the residual, or cannot be solved, the positive semi-definite
    // modified tangent instead (header).
    bool accepted = false;
    for (int attempt = 0; attempt < 2 && !accepted; ++attempt) {
      const bool modified = attempt == 1;
      const TangentSolve::Status status = modified ? tangent_->set_modified(interface_part(true))
                                                   : tangent_->set_exact(interface_part(false),
                                                                         TangentSolve::Indefinite::solve, modified_part);
      if (status != TangentSolve::Status::ready) {
        if (modified)
          throw std::runtime_error("Newton solver: the modified tangent cannot be factorised (not enough supports?)");
        continue;
      }
      Eigen::VectorXd a, b;
      tangent_->solve(r, a);
      tangent_->solve(fp, b);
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
                     it, modified ? "modified" : "exact", alpha, accepted ? "" : " (rejected)", r.norm(),
                     residual_free(forces_).norm(), e / volume_scale, pressure_pa);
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
