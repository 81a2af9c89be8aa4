#include "hydrofrac/solid/dynamic_relaxation.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydrofrac::solid {

DynamicRelaxation::DynamicRelaxation(SolidModel& model, RelaxationSettings settings)
    : model_(model), settings_(settings) {
  model_changed();
  damping_ = settings_.damping_per_s;
}

void DynamicRelaxation::model_changed() {
  const double stable = model_.stable_time_step();
  if (settings_.dt_s > stable) {
    std::ostringstream os;
    os << "dynamic relaxation step " << settings_.dt_s << " s is above the stable step " << stable
       << " s of this mesh (0.9 x the Gerschgorin bound with the contact penalty); use dt <= " << stable
       << " s, a coarser mesh or a smaller contact stiffness";
    throw std::invalid_argument(os.str());
  }
  dt_ = settings_.dt_s > 0 ? settings_.dt_s : stable;
  if (forces_.residual.size() != model_.dofs()) forces_ = Forces{};
}

double DynamicRelaxation::estimate_damping(const Forces& f) const {
  // Rayleigh quotient of the current shape: omega_min^2 ~ u.K u / u.M u = u.f_int / u.M u
  // (exact for the lowest mode, an upper bound otherwise); critical damping c = 2 omega.
  // Plain loops: one pass, no temporary (and GCC 12 warns falsely inside Eigen's AVX-512 dot).
  // On a large model in a fixed number of chunks summed in order (the same bits on any
  // thread count), on a small one in one pass (a parallel region costs microseconds).
  const Eigen::VectorXd& u = model_.u;
  const Eigen::VectorXd& m = model_.mass();
  const Eigen::Index n = u.size();
  double num = 0, den = 0;
  auto range = [&](Eigen::Index begin, Eigen::Index end, double& nu, double& de) {
    for (Eigen::Index d = begin; d < end; ++d) {
      nu += u[d] * f.internal[d];
      de += u[d] * m[d] * u[d];
    }
  };
  if (n <= kParallelDofs) {
    range(0, n, num, den);
  } else {
    constexpr int kChunks = 64;
    std::array<double, kChunks> nums{}, dens{};
#pragma omp parallel for schedule(static)
    for (int c = 0; c < kChunks; ++c) range(n * c / kChunks, n * (c + 1) / kChunks, nums[c], dens[c]);
    for (int c = 0; c < kChunks; ++c) num += nums[c], den += dens[c];
  }
  if (!(num > 0) || !(den > 0)) return damping_;
  // c h < 2 keeps the update a contraction of the velocity.
  return std::min(2.0 * std::sqrt(num / den), 1.9 / dt_);
}

RelaxationResult DynamicRelaxation::run(std::uint64_t steps) { return iterate(steps, false, settings_.tolerance); }

RelaxationResult DynamicRelaxation::run_until_converged(std::uint64_t max_steps, double tolerance) {
  return iterate(max_steps, true, tolerance > 0 ? tolerance : settings_.tolerance);
}

RelaxationResult DynamicRelaxation::iterate(std::uint64_t max_steps, bool stop_at_tolerance, double tolerance) {
  RelaxationResult result;
  const double h = dt_;
  const Eigen::VectorXd& m = model_.mass();
  model_.evaluate(model_.u, forces_);
  for (std::uint64_t it = 0; it < max_steps; ++it) {
    if (stop_at_tolerance && forces_.relative_residual() <= tolerance) break;
    if (settings_.damping == Damping::Adaptive || damping_ <= 0) {
      const double c = estimate_damping(forces_);
      if (settings_.damping == Damping::Adaptive || it >= 10) damping_ = c;  // fixed: estimate once
    }
    const double c = damping_;
    // eq. 1 by central differences; masses are lumped, so each dof is independent.
    const int dofs = model_.dofs();
    auto update = [&](int d) {
      if (model_.fixed[d]) {
        model_.v[d] = 0;
        return;
      }
      model_.v[d] = ((2 - c * h) * model_.v[d] + 2 * h * forces_.residual[d] / m[d]) / (2 + c * h);
      model_.u[d] += h * model_.v[d];
    };
    if (dofs > kParallelDofs) {
#pragma omp parallel for schedule(static)
      for (int d = 0; d < dofs; ++d) update(d);
    } else {
      for (int d = 0; d < dofs; ++d) update(d);
    }
    model_.evaluate(model_.u, forces_);
    ++result.iterations;
  }
  result.residual = forces_.relative_residual();
  if (!std::isfinite(result.residual))
    throw std::runtime_error("dynamic relaxation diverged (residual " + std::to_string(result.residual) + ") after " +
                             std::to_string(result.iterations) + " iterations at step " + std::to_string(h) +
                             " s: reduce the step below the stable one or check the loads");
  result.converged = result.residual <= tolerance;
  result.damping_per_s = damping_;
  return result;
}

}  // namespace hydrofrac::solid
