#include "fluid/lubrication/cubic_law_flow.hpp"

#include <Eigen/Dense>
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
  const OpeningResponse* response;  // null: the openings are the network's
  std::vector<int> unknown;         // cell -> row, -1 when not wetted
  std::vector<int> cell_of_row;
  double source_kg_per_s;
  double dt;

  // The openings at these pressures: the network's, plus the anticipated response (Robin).
  std::vector<double> openings(const std::vector<double>& p) const {
    std::vector<double> w(net.cells.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = net.cells[i].opening_m;
    if (!response) return w;
    const Eigen::Index n = static_cast<Eigen::Index>(cell_of_row.size());
    Eigen::VectorXd dp(n);
    for (Eigen::Index r = 0; r < n; ++r) {
      const int c = cell_of_row[static_cast<std::size_t>(r)];
      dp[r] = p[c] - response->loaded_pressure_pa[c];
    }
    const Eigen::VectorXd dw = response->share * (*response->compliance_m_per_pa * dp);
    for (Eigen::Index r = 0; r < n; ++r) w[cell_of_row[static_cast<std::size_t>(r)]] += dw[r];
    return w;
  }

  // R_i dt (kg/m) for every row. With jp and jw, the derivatives of R by the pressures and by
  // the openings of the wetted cells (the latter non-zero only where a response is anticipated).
  Eigen::VectorXd residual(const std::vector<double>& p, std::vector<Eigen::Triplet<double>>* jp,
                           std::vector<Eigen::Triplet<double>>* jw) const {
    const std::vector<double> w = openings(p);
    const int n = static_cast<int>(cell_of_row.size());
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < net.cells.size(); ++i) {
      const int row = unknown[i];
      if (row < 0) continue;
      const double storage = std::max(w[i], 0.0) * net.cells[i].length_m;
      r[row] += fluid.density(p[i]) * storage - mass_old[i] - dt * source_kg_per_s * net.cells[i].source_share;
      if (jp) jp->emplace_back(row, row, fluid.density_slope(p[i]) * storage);
      if (jw && w[i] > 0) jw->emplace_back(row, row, fluid.density(p[i]) * net.cells[i].length_m);
    }
    const double mu12 = 12.0 * fluid.viscosity_pa_s;
    for (const CrackConnection& k : net.connections) {
      const int ra = unknown[k.a], rb = unknown[k.b];
      if (ra < 0 || rb < 0) continue;
      const double wa = std::max(w[k.a], fluid.minimum_opening_m), wb = std::max(w[k.b], fluid.minimum_opening_m);
      const double ra3 = 0.5 * k.distance_m / (wa * wa * wa), rb3 = 0.5 * k.distance_m / (wb * wb * wb);
      const double T = dt / (mu12 * (ra3 + rb3));
      const double rho = 0.5 * (fluid.density(p[k.a]) + fluid.density(p[k.b]));
      const double dp = p[k.b] - p[k.a];
      const double flow = rho * T * dp;  // into a, out of b
      r[ra] -= flow, r[rb] += flow;
      if (jp) {
        const double da = 0.5 * fluid.density_slope(p[k.a]) * T * dp - rho * T;  // d flow / d p_a
        const double db = 0.5 * fluid.density_slope(p[k.b]) * T * dp + rho * T;  // d flow / d p_b
        jp->emplace_back(ra, ra, -da), jp->emplace_back(ra, rb, -db);
        jp->emplace_back(rb, ra, da), jp->emplace_back(rb, rb, db);
      }
      if (jw) {
        // dT / dw = T^2 mu12 3 (d / 2) / w^4 = 3 T r3 / (w (ra3 + rb3)), where w is above the floor.
        const double dwa = w[k.a] > fluid.minimum_opening_m ? rho * dp * 3.0 * T * ra3 / (wa * (ra3 + rb3)) : 0.0;
        const double dwb = w[k.b] > fluid.minimum_opening_m ? rho * dp * 3.0 * T * rb3 / (wb * (ra3 + rb3)) : 0.0;
        jw->emplace_back(ra, ra, -dwa), jw->emplace_back(ra, rb, -dwb);
        jw->emplace_back(rb, ra, dwa), jw->emplace_back(rb, rb, dwb);
      }
    }
    return r;
  }

  double transmissibility(const std::vector<double>& w, const CrackConnection& k) const {
    const double wa = std::max(w[k.a], fluid.minimum_opening_m), wb = std::max(w[k.b], fluid.minimum_opening_m);
    return 1.0 / (12.0 * fluid.viscosity_pa_s * (0.5 * k.distance_m / (wa * wa * wa) + 0.5 * k.distance_m / (wb * wb * wb)));
  }
};

}  // namespace

FlowStepResult cubic_law_step(const CrackNetwork& net, const FluidProperties& fluid, const std::vector<double>& mass_old,
                              const std::vector<double>& pressure_guess, double injection_rate_m2_per_s, double dt_s,
                              std::uint64_t step, const OpeningResponse* response) {
  const std::size_t n_cells = net.cells.size();
  System sys{net, fluid, mass_old, response, std::vector<int>(n_cells, -1), {},
             fluid.density_kg_per_m3 * injection_rate_m2_per_s, dt_s};
  double mass_scale = 0;
  for (std::size_t i = 0; i < n_cells; ++i) {
    if (net.cells[i].wetted) {
      sys.unknown[i] = static_cast<int>(sys.cell_of_row.size());
      sys.cell_of_row.push_back(static_cast<int>(i));
    }
    mass_scale += mass_old[i];
  }
  const Eigen::Index rows = static_cast<Eigen::Index>(sys.cell_of_row.size());
  if (response && (!response->compliance_m_per_pa || response->compliance_m_per_pa->rows() != rows ||
                   response->compliance_m_per_pa->cols() != rows || response->loaded_pressure_pa.size() != n_cells))
    throw std::invalid_argument("lubrication: step " + std::to_string(step) +
                                ": the anticipated solid response does not match the " + std::to_string(rows) +
                                " wetted cells");
  mass_scale = std::max(mass_scale + dt_s * sys.source_kg_per_s, 1e-300);

  FlowStepResult out;
  std::vector<double> p(n_cells, 0.0);
  for (std::size_t i = 0; i < n_cells; ++i) p[i] = sys.unknown[i] >= 0 ? pressure_guess[i] : 0.0;

  // The Newton matrix: sparse (the openings given), or dense where the openings answer the
  // pressures through the compliance: J = dR/dp + dR/dw share C.
  std::vector<Eigen::Triplet<double>> tp, tw;
  // The fluid lag (fluid.cavitation_pressure_pa): per cell the complementarity of the mass
  // residual R >= 0 (room left) and p - p_cav >= 0, written as min(R, c (p - p_cav)) = 0
  // (semi-smooth Newton), c = dR/dp of the cell itself — what the cell would take in per pascal,
  // through its compressibility, its anticipated opening and its flow — so that both branches
  // are masses of the same scale (with c = M / K_f a stiff fluid's tiny c sent every cell with a
  // little room in an iterate to the lag branch). A cell the fluid cannot fill stays partly
  // empty at p_cav. `lag` marks the rows where the pressure branch is the smaller; c is taken at
  // each Jacobian's point and kept through its line search.
  // A tip cell near both branches at once can make them cycle through the dense response rows:
  // after kFreezeAfter iterations the set is kept and Newton converges on it.
  const bool lagging = std::isfinite(fluid.cavitation_pressure_pa);
  constexpr int kFreezeAfter = 30;
  bool frozen = false;
  std::vector<char> lag(static_cast<std::size_t>(rows), 0);
  std::vector<double> self(static_cast<std::size_t>(rows), 0.0);  // c per row
  auto evaluate = [&](const std::vector<double>& at, bool with_jacobian) {
    tp.clear(), tw.clear();
    Eigen::VectorXd F = sys.residual(at, with_jacobian ? &tp : nullptr, with_jacobian && response ? &tw : nullptr);
    if (!lagging) return F;
    if (with_jacobian) {
      std::fill(self.begin(), self.end(), 0.0);
      for (const auto& e : tp)
        if (e.row() == e.col()) self[static_cast<std::size_t>(e.row())] += e.value();
      for (const auto& e : tw)  // share dR_i/dw_k C_ki
        self[static_cast<std::size_t>(e.row())] += response->share * e.value() * (*response->compliance_m_per_pa)(e.col(), e.row());
      for (double& c : self) c = std::max(std::abs(c), 1e-300);
    }
    for (Eigen::Index row = 0; row < rows; ++row) {
      const std::size_t k = static_cast<std::size_t>(row);
      const double b = (at[sys.cell_of_row[k]] - fluid.cavitation_pressure_pa) * self[k];
      const bool lagged = frozen ? lag[k] != 0 : b < F[row];  // the min, or the kept set
      if (with_jacobian) lag[k] = lagged;
      if (lagged) F[row] = b;
    }
    return F;
  };
  auto newton_step = [&](const Eigen::VectorXd& r, Eigen::VectorXd& dp) {
    if (lagging) {
      // The lagged rows are p_row = p_cav: their derivatives replace the mass equation's.
      const auto drop = [&](std::vector<Eigen::Triplet<double>>& t) {
        std::erase_if(t, [&](const Eigen::Triplet<double>& e) { return lag[static_cast<std::size_t>(e.row())] != 0; });
      };
      drop(tp), drop(tw);
      for (Eigen::Index row = 0; row < rows; ++row)
        if (lag[static_cast<std::size_t>(row)]) tp.emplace_back(row, row, self[static_cast<std::size_t>(row)]);
    }
    Eigen::SparseMatrix<double> Jp(rows, rows);
    Jp.setFromTriplets(tp.begin(), tp.end());
    if (!response) {
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
      lu.compute(Jp);
      if (lu.info() != Eigen::Success) return false;
      dp = lu.solve(-r);
      return true;
    }
    Eigen::SparseMatrix<double> Jw(rows, rows);
    Jw.setFromTriplets(tw.begin(), tw.end());
    const Eigen::MatrixXd J = Eigen::MatrixXd(Jp) + response->share * (Jw * *response->compliance_m_per_pa);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
    dp = lu.solve(-r);
    return dp.allFinite();
  };

  Eigen::VectorXd r = evaluate(p, true);
  // Converged when the mass residual is round-off against the crack's mass (1e-12) and the last
  // update was small (1e-6 of the pressure): Newton's next update is then its square. The
  // update itself has a round-off floor of about K_f 1e-16 — far above 1e-16 p for a stiff
  // fluid — so it cannot be the test alone. Where large, nearly cancelling fluxes put the
  // residual's own floor above 1e-12 of the mass, an update at the pressure's round-off
  // (1e-14 (p + K_f)) ends the iteration.
  constexpr int kMaxIterations = 90;
  for (int it = 0; it < kMaxIterations; ++it) {
    frozen = it >= kFreezeAfter;
    Eigen::VectorXd dp;
    if (!newton_step(r, dp)) {
      const std::vector<double> w = sys.openings(p);
      double w_lo = INFINITY, w_hi = -INFINITY;
      int closed = 0;
      for (int c : sys.cell_of_row) {
        w_lo = std::min(w_lo, w[c]), w_hi = std::max(w_hi, w[c]);
        closed += w[c] <= 0;
      }
      throw std::runtime_error("lubrication: step " + std::to_string(step) + ": the flow system is singular: " +
                               std::to_string(closed) + " of " + std::to_string(rows) +
                               " wetted elements are closed (openings " + significant(w_lo) + " .. " +
                               significant(w_hi) + " m)" +
                               (closed == rows ? "; with the crack closed everywhere the fluid has no volume to fill" : ""));
    }
    // The line search on |F|_2, for which a Newton direction always descends (|F|_inf need not
    // fall along it where the response rows couple every cell).
    const double norm = r.norm(), inf_norm = r.lpNorm<Eigen::Infinity>();
    double alpha = 1.0;
    std::vector<double> trial(p);
    Eigen::VectorXd r_trial;
    for (int halving = 0; halving < 30; ++halving) {
      for (std::size_t i = 0; i < n_cells; ++i)
        if (sys.unknown[i] >= 0) trial[i] = p[i] + alpha * dp[sys.unknown[i]];
      r_trial = evaluate(trial, false);
      const bool finite = r_trial.allFinite();
      if (finite && (r_trial.norm() < norm || inf_norm <= 1e-12 * mass_scale)) break;
      alpha *= 0.5;
    }
    p = trial;
    r = evaluate(p, true);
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
  const std::vector<double> w = sys.openings(p);
  out.pressure_pa = p;
  out.opening_m = w;
  // The mass each cell holds: its old mass plus what flowed in, rho S - R (R the mass residual:
  // the room left in a lagging cell, round-off in a full one), so the total changes by the
  // injected mass exactly, the flows cancelling pair by pair.
  const Eigen::VectorXd room = sys.residual(p, nullptr, nullptr);
  out.mass_kg_per_m.assign(n_cells, 0.0);
  for (std::size_t i = 0; i < n_cells; ++i) {
    const int row = sys.unknown[i];
    out.mass_kg_per_m[i] =
        row >= 0 ? fluid.density(p[i]) * std::max(w[i], 0.0) * net.cells[i].length_m - room[row] : mass_old[i];
    if (row >= 0 && lagging && lag[static_cast<std::size_t>(row)]) ++out.lagging_cells;
  }
  for (const CrackConnection& k : net.connections) {
    if (sys.unknown[k.a] < 0 || sys.unknown[k.b] < 0) continue;
    const double rho = 0.5 * (fluid.density(p[k.a]) + fluid.density(p[k.b]));
    const double q = sys.transmissibility(w, k) * std::abs(p[k.b] - p[k.a]);
    out.max_reynolds = std::max(out.max_reynolds, rho * q / fluid.viscosity_pa_s);
  }
  return out;
}

}  // namespace hydrofrac::lubrication
