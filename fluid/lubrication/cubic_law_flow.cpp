#include "fluid/lubrication/cubic_law_flow.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hydrofrac::lubrication {

namespace {
// Where the linear law hands over to its continuation below: rho_f = 0.01 rho_0 at
// x_f = p / K = -0.99; there rho = rho_f^2 / (rho_f + (x_f - x) rho_0), which matches value and
// slope (rho_0 / K) and stays positive for every pressure.
constexpr double kLinearFloor = 0.01;
}  // namespace

double FluidProperties::density(double p) const {
  if (equation_of_state == EquationOfState::Exponential) return density_kg_per_m3 * std::exp(p / bulk_modulus_pa);
  const double x = p / bulk_modulus_pa, x_f = kLinearFloor - 1.0;
  if (x >= x_f) return density_kg_per_m3 * (1.0 + x);
  return density_kg_per_m3 * kLinearFloor * kLinearFloor / (kLinearFloor + (x_f - x));
}

double FluidProperties::density_slope(double p) const {
  if (equation_of_state == EquationOfState::Exponential) return density(p) / bulk_modulus_pa;
  const double x = p / bulk_modulus_pa, x_f = kLinearFloor - 1.0;
  if (x >= x_f) return density_kg_per_m3 / bulk_modulus_pa;
  const double q = kLinearFloor + (x_f - x);
  return density_kg_per_m3 * kLinearFloor * kLinearFloor / (q * q * bulk_modulus_pa);
}

namespace {

std::string significant(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

struct System {
  const CrackNetwork& net;
  const FluidProperties& fluid;
  const std::vector<double>& mass_old;
  std::vector<int> unknown;  // cell -> row, -1 when not wetted
  std::vector<double> storage_m2, transmissibility;
  double source_kg_per_s;
  double dt;

  // R_i dt (kg/m) for every row; the Jacobian when J is given.
  Eigen::VectorXd residual(const std::vector<double>& p, Eigen::SparseMatrix<double>* J) const {
    const int n = static_cast<int>(std::count_if(unknown.begin(), unknown.end(), [](int r) { return r >= 0; }));
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t i = 0; i < net.cells.size(); ++i) {
      const int row = unknown[i];
      if (row < 0) continue;
      r[row] += fluid.density(p[i]) * storage_m2[i] - mass_old[i] - dt * source_kg_per_s * net.cells[i].source_share;
      if (J) t.emplace_back(row, row, fluid.density_slope(p[i]) * storage_m2[i]);
    }
    for (std::size_t c = 0; c < net.connections.size(); ++c) {
      const CrackConnection& k = net.connections[c];
      const int ra = unknown[k.a], rb = unknown[k.b];
      if (ra < 0 || rb < 0) continue;
      const double rho = 0.5 * (fluid.density(p[k.a]) + fluid.density(p[k.b]));
      const double T = transmissibility[c] * dt;
      const double flow = rho * T * (p[k.b] - p[k.a]);  // into a, out of b
      r[ra] -= flow, r[rb] += flow;
      if (J) {
        const double da = 0.5 * fluid.density_slope(p[k.a]) * T * (p[k.b] - p[k.a]) - rho * T;  // d flow / d p_a
        const double db = 0.5 * fluid.density_slope(p[k.b]) * T * (p[k.b] - p[k.a]) + rho * T;  // d flow / d p_b
        t.emplace_back(ra, ra, -da), t.emplace_back(ra, rb, -db);
        t.emplace_back(rb, ra, da), t.emplace_back(rb, rb, db);
      }
    }
    if (J) {
      J->resize(n, n);
      J->setFromTriplets(t.begin(), t.end());
    }
    return r;
  }
};

}  // namespace

FlowStepResult cubic_law_step(const CrackNetwork& net, const FluidProperties& fluid, const std::vector<double>& mass_old,
                              const std::vector<double>& pressure_guess, double injection_rate_m2_per_s, double dt_s,
                              std::uint64_t step) {
  const std::size_t n_cells = net.cells.size();
  System sys{net, fluid, mass_old, std::vector<int>(n_cells, -1), std::vector<double>(n_cells, 0.0),
             std::vector<double>(net.connections.size(), 0.0), fluid.density_kg_per_m3 * injection_rate_m2_per_s, dt_s};
  int rows = 0;
  double mass_scale = 0;
  for (std::size_t i = 0; i < n_cells; ++i) {
    const CrackCell& c = net.cells[i];
    sys.storage_m2[i] = std::max(c.opening_m, 0.0) * c.length_m;
    if (c.wetted) sys.unknown[i] = rows++;
    mass_scale += mass_old[i];
  }
  for (std::size_t k = 0; k < net.connections.size(); ++k) {
    const CrackConnection& con = net.connections[k];
    const double wa = std::max(net.cells[con.a].opening_m, fluid.minimum_opening_m);
    const double wb = std::max(net.cells[con.b].opening_m, fluid.minimum_opening_m);
    sys.transmissibility[k] = 1.0 / (12.0 * fluid.viscosity_pa_s * (0.5 * con.distance_m / (wa * wa * wa) +
                                                                     0.5 * con.distance_m / (wb * wb * wb)));
  }
  mass_scale = std::max(mass_scale + dt_s * sys.source_kg_per_s, 1e-300);

  FlowStepResult out;
  std::vector<double> p(n_cells, 0.0);
  for (std::size_t i = 0; i < n_cells; ++i) p[i] = sys.unknown[i] >= 0 ? pressure_guess[i] : 0.0;
  Eigen::SparseMatrix<double> J;
  Eigen::VectorXd r = sys.residual(p, &J);
  // Converged when the mass residual is round-off against the crack's mass (1e-12) and the last
  // update was small (1e-6 of the pressure): Newton's next update is then its square. The
  // update itself has a round-off floor of about K_f 1e-16 — far above 1e-16 p for a stiff
  // fluid — so it cannot be the test alone. Where large, nearly cancelling fluxes put the
  // residual's own floor above 1e-12 of the mass, an update at the pressure's round-off
  // (1e-14 (p + K_f)) ends the iteration.
  constexpr int kMaxIterations = 60;
  for (int it = 0; it < kMaxIterations; ++it) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(J);
    if (lu.info() != Eigen::Success) {
      double w_lo = INFINITY, w_hi = -INFINITY;
      int closed = 0;
      for (std::size_t i = 0; i < n_cells; ++i)
        if (sys.unknown[i] >= 0) {
          w_lo = std::min(w_lo, net.cells[i].opening_m), w_hi = std::max(w_hi, net.cells[i].opening_m);
          closed += net.cells[i].opening_m <= 0;
        }
      throw std::runtime_error("lubrication: step " + std::to_string(step) + ": the flow system is singular: " +
                               std::to_string(closed) + " of " + std::to_string(rows) +
                               " wetted elements are closed (openings " + significant(w_lo) + " .. " +
                               significant(w_hi) + " m)" +
                               (closed == rows ? "; with the crack closed everywhere the fluid has no volume to fill" : ""));
    }
    const Eigen::VectorXd dp = lu.solve(-r);
    double norm = r.lpNorm<Eigen::Infinity>(), alpha = 1.0;
    std::vector<double> trial(p);
    Eigen::VectorXd r_trial;
    for (int halving = 0; halving < 30; ++halving) {
      for (std::size_t i = 0; i < n_cells; ++i)
        if (sys.unknown[i] >= 0) trial[i] = p[i] + alpha * dp[sys.unknown[i]];
      r_trial = sys.residual(trial, nullptr);
      const bool finite = r_trial.allFinite();
      if (finite && (r_trial.lpNorm<Eigen::Infinity>() < norm || norm <= 1e-12 * mass_scale)) break;
      alpha *= 0.5;
    }
    p = trial;
    r = sys.residual(p, &J);
    out.iterations = it + 1;
    double p_scale = 0;
    for (std::size_t i = 0; i < n_cells; ++i) p_scale = std::max(p_scale, std::abs(p[i]));
    const double update = alpha * dp.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(update) || !r.allFinite())
      throw std::runtime_error("lubrication: step " + std::to_string(step) + ": the pressure became non-finite");
    const bool small_residual = r.lpNorm<Eigen::Infinity>() <= 1e-12 * mass_scale;
    if ((small_residual && update <= 1e-6 * std::max(p_scale, 1.0)) || update <= 1e-14 * (p_scale + fluid.bulk_modulus_pa))
      break;
    if (it + 1 == kMaxIterations)
      throw std::runtime_error("lubrication: step " + std::to_string(step) + ": Newton did not converge in " +
                               std::to_string(kMaxIterations) + " iterations (mass residual " +
                               significant(r.lpNorm<Eigen::Infinity>() / mass_scale) +
                               " of the crack's mass, last update " + significant(update) +
                               " Pa); shorten the coupling window");
  }
  out.pressure_pa = p;
  out.mass_kg_per_m.assign(n_cells, 0.0);
  for (std::size_t i = 0; i < n_cells; ++i)
    out.mass_kg_per_m[i] = sys.unknown[i] >= 0 ? fluid.density(p[i]) * sys.storage_m2[i] : mass_old[i];
  for (std::size_t c = 0; c < net.connections.size(); ++c) {
    const CrackConnection& k = net.connections[c];
    if (sys.unknown[k.a] < 0 || sys.unknown[k.b] < 0) continue;
    const double rho = 0.5 * (fluid.density(p[k.a]) + fluid.density(p[k.b]));
    const double q = sys.transmissibility[c] * std::abs(p[k.b] - p[k.a]);
    out.max_reynolds = std::max(out.max_reynolds, rho * q / fluid.viscosity_pa_s);
  }
  return out;
}

}  // namespace hydrofrac::lubrication
