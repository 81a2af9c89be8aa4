#include "support/lattice_flows.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydrofrac::fluid::testing {

void run_to_steady(Lattice& lat, double tol, int max_steps) {
  std::vector<double> last(lat.cells(), 0.0);
  for (int s = 0; s < max_steps; s += 1000) {
    for (int k = 0; k < 1000; ++k) lat.step_active();
    double change = 0, largest = 1e-300;
    for (int c : lat.active_cells()) {
      double ux, uy;
      lat.velocity(c, ux, uy);
      change = std::max(change, std::abs(ux - last[c]));
      largest = std::max(largest, std::abs(ux));
      last[c] = ux;
    }
    if (change < tol * largest) return;
  }
  throw std::runtime_error("lattice not steady after " + std::to_string(max_steps) + " steps");
}

double poiseuille_error(int ny, double tau, Collision collision, double magic, int max_steps) {
  Lattice lat({4, ny, tau, true, false, collision, magic});
  const double nu = (tau - 0.5) / 3;
  // Diffusive scaling at fixed tau: the acceleration scales as 1/ny^3 for a fixed physical
  // problem; the peak velocity is then ~1e-3 for every ny (low Mach).
  const double H = ny, a = 8 * nu * 1e-3 / (H * H);
  lat.set_body_acceleration(a, 0);
  lat.initialise(0, 0, 0);
  run_to_steady(lat, 1e-11, max_steps);
  const double umax = a * H * H / (8 * nu);
  double worst = 0;
  for (int y = 0; y < ny; ++y) {
    double ux, uy;
    lat.velocity(lat.index(1, y), ux, uy);
    const double yc = y + 0.5;
    worst = std::max(worst, std::abs(ux - a / (2 * nu) * yc * (H - yc)) / umax);
  }
  return worst;
}

double fractional_wall_flow_error(int fluid_rows, double eps, double tau, int max_steps) {
  const int ny = fluid_rows + 2;
  const double nu = (tau - 0.5) / 3;
  Lattice lat({4, ny, tau, true, false});
  for (int x = 0; x < 4; ++x) lat.solid_fraction[lat.index(x, 0)] = lat.solid_fraction[lat.index(x, ny - 1)] = eps;
  lat.refresh_geometry();
  const double h = fluid_rows + 2 * (1 - eps);
  // Peak velocity ~1e-4 whatever the width (low Mach, as in the Poiseuille case).
  const double a = 8 * nu * 1e-4 / (h * h);
  lat.set_body_acceleration(a, 0);
  lat.initialise(0, 0, 0);
  run_to_steady(lat, 1e-11, max_steps);
  double q = 0;
  for (int y = 0; y < ny; ++y) {
    double ux, uy;
    lat.velocity(lat.index(1, y), ux, uy);
    q += ux * (1 - lat.solid_fraction[lat.index(1, y)]);
  }
  return q / (a * h * h * h / (12 * nu)) - 1;
}

}  // namespace hydrofrac::fluid::testing
