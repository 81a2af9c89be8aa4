// hydrofrac-ladder-study: the in-process rungs of the verification ladder (DESIGN §8) at several
// resolutions, each with its error against the analytic solution and its wall-clock time.
// Prints CSV on stdout (one row per run); scripts/study.py runs it, adds the coupled rungs and
// writes docs/error-vs-runtime.md. Usage: hydrofrac-ladder-study [rung ...] (default: all).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "hydrofrac/solid/linear_static_solve.hpp"
#include "support/lattice_flows.hpp"
#include "support/ppr_paths.hpp"
#include "support/sneddon_crack.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Rung {
  std::string name;
  std::string resolution_name;  // what the resolution column counts
  std::string error_name;       // what the error column measures
  double expected_order;        // in the resolution, from the analysis in the test that owns the rung
  std::vector<int> resolutions;
  std::function<double(int)> error_at;
};

// One PPR point driven to failure in `steps` increments: |work - phi| / phi. The trapezoid rule
// is second order where the tractions are smooth; the kinks at the end of the penalty branch
// and at the final width cost first-order terms of size (increment x traction jump).
// Mode I dissipates phi_n and mode II phi_t; a proportional mixed path (angle 0.8 rad) has a
// closed form only when phi_n = phi_t (one potential: the work is Psi at failure = phi).
enum class PprPath { ModeI, ModeII, Mixed };

double ppr_energy_error(int steps, PprPath path) {
  using namespace hydrofrac::solid;
  const FractureProperties p{1.0e6, 0.8e6, 20, path == PprPath::Mixed ? 20.0 : 30.0, 2, path == PprPath::Mixed ? 3.0 : 2.0};
  const PprLaw law(p, testing::ppr_penalty(p));
  const double angle = path == PprPath::ModeI ? 0.0 : path == PprPath::ModeII ? M_PI / 2 : 0.8;
  const double c = std::cos(angle), s = std::sin(angle);
  const double scale = 1.01 / std::max(c / law.normal_width_m(), s / law.tangential_width_m());
  const double work = testing::work_along(law, scale * c, scale * s, steps);
  const double phi = path == PprPath::ModeII ? p.phi_t_j_per_m2 : p.phi_n_j_per_m2;
  return std::abs(work - phi) / phi;
}

double sneddon_error(int cells) {
  using namespace hydrofrac::solid;
  testing::SneddonCrack c = testing::pressurised_crack(cells);
  c.model->u = solve_linear_static(*c.model);
  return testing::sneddon_opening_error(c, 0.5 * testing::kSneddonHalfLength);
}

std::vector<Rung> rungs() {
  using namespace hydrofrac::fluid::testing;
  return {
      {"ppr_mode_I", "load increments", "|W - phi_n| / phi_n", 1, {25, 100, 400, 1600, 6400},
       [](int n) { return ppr_energy_error(n, PprPath::ModeI); }},
      {"ppr_mode_II", "load increments", "|W - phi_t| / phi_t", 1, {25, 100, 400, 1600, 6400},
       [](int n) { return ppr_energy_error(n, PprPath::ModeII); }},
      {"ppr_mixed", "load increments", "|W - phi| / phi (phi_n = phi_t)", 1, {25, 100, 400, 1600, 6400},
       [](int n) { return ppr_energy_error(n, PprPath::Mixed); }},
      {"sneddon", "elements per half-length", "max |w - w_exact| / w(0) over |x| <= a/2", 1, {5, 10, 20, 40},
       sneddon_error},
      {"poiseuille", "cells across", "max |u - u_exact| / u_max", 2, {8, 16, 32, 64},
       [](int ny) { return poiseuille_error(ny, 0.8, hydrofrac::fluid::Collision::BGK, 0.25, 4000000); }},
      {"psm_fractional_walls", "fluid rows across", "max over eps of |Q / Q(H_eff) - 1|", 1, {8, 16, 32, 64},
       [](int rows) {
         double worst = 0;
         for (double eps : {0.25, 0.5, 0.75})
           worst = std::max(worst, std::abs(fractional_wall_flow_error(rows, eps, 0.8, 4000000)));
         return worst;
       }},
  };
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> wanted(argv + 1, argv + argc);
    std::printf("rung,resolution_name,resolution,error_name,error,expected_order,wall_s\n");
    for (const Rung& r : rungs()) {
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), r.name) == wanted.end()) continue;
      for (int n : r.resolutions) {
        // Runs shorter than 50 ms are repeated and averaged: one microsecond-scale run is noise.
        const auto t0 = Clock::now();
        double e = 0, elapsed = 0;
        int repeats = 0;
        do {
          e = r.error_at(n);
          ++repeats;
          elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
        } while (elapsed < 0.05);
        const double s = elapsed / repeats;
        std::printf("%s,%s,%d,%s,%.6e,%g,%.6e\n", r.name.c_str(), r.resolution_name.c_str(), n, r.error_name.c_str(), e,
                    r.expected_order, s);
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrofrac-ladder-study: %s\n", e.what());
    return 1;
  }
}
