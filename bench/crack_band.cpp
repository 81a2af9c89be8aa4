// The lattice Boltzmann fluid on a crack, against its dense kernel: the whole fluid
// participant (FluidParticipant::advance, as the coupler drives it) on a prescribed slot — a
// band 2, 4 or 8 cells across, straight or at 30 degrees, its walls opening every window (half
// a cell over the case), the wall mesh rasterised and put on the lattice every window, k LB
// steps per window, injection at the rate the opening draws, the wall loads and diagnostics
// formed — against the dense kernel (every cell of a fully fluid window of the same size) on
// the same collision and threads, measured in turns with it so that both see the same drift.
//
// M is per wetted cell (the participant's active cells, walls' partially saturated cells
// included) over everything a window costs; S = M / dense MLUPS.
//
// Usage: hydrofrac-bench-crack-band [seconds per case] [threads] [k] [angle + 1]  (filters; 0 or none: all)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <omp.h>

#include "hydrofrac/fluid/fluid_participant.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace hydrofrac;
using namespace hydrofrac::fluid;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr int kWindowCells = 1024;   // the lattice window, kWindowCells^2
constexpr double kDx = 1e-5;         // m
constexpr double kNu = 1e-6;         // water, m^2/s
constexpr double kDt = 0.1 * kDx * kDx / kNu;  // nu_lb = 0.1: tau* = 0.8
constexpr int kBandCells = 800;      // the band's length
constexpr int kElements = 80;        // one interface element per 10 cells, as a crack's mesh

struct Case {
  int width_cells;
  double angle_deg;
  int steps_per_window;
};

// The scene of one case: a slot centred in the window (off the cell grid by 0.37 cells), its
// opening growing by half a cell over `windows`, fed at the rate that growth draws.
std::string scene(const Case& c, int windows) {
  const double a = c.angle_deg * M_PI / 180, half = 0.5 * kBandCells * kDx, shift = 0.37 * kDx;
  const double run_s = static_cast<double>(windows) * c.steps_per_window * kDt;
  const double rate = 0.5 * kDx / run_s;
  std::ostringstream os;
  os.precision(17);
  os << "dx_m = " << kDx << "\ndensity_kg_per_m3 = 1000\nviscosity_m2_per_s = " << kNu << "\ncollision = \"trt\"\n"
     << "window = [" << -0.5 * kWindowCells * kDx << ", " << -0.5 * kWindowCells * kDx << ", " << kWindowCells * kDx
     << ", " << kWindowCells * kDx << "]\n"
     << "injection_rate_m2_per_s = " << rate * kBandCells * kDx << "\ninjection_radius_m = " << 2 * kDx << "\n"
     << "[slot]\nfrom = [" << -half * std::cos(a) << ", " << -half * std::sin(a) + shift << "]\nto = ["
     << half * std::cos(a) << ", " << half * std::sin(a) + shift << "]\nopening_m = " << c.width_cells * kDx
     << "\nopening_rate_m_per_s = " << rate << "\nelements = " << kElements << "\n";
  return os.str();
}

struct BandResult {
  double mlups = 0;
  double wetted_cells = 0;  // mean over the timed windows
  int windows = 0;
};

// Windows until the budget is spent (at least 10), after two untimed ones (the first fill).
BandResult run_band(const Case& c, double budget_s) {
  const double per_window_s_guess = 1e-4 + 2e-8 * c.steps_per_window * c.width_cells * kBandCells;
  const int windows = std::max(12, static_cast<int>(budget_s / per_window_s_guess));
  FluidParticipant fluid;
  fluid.configure({scene(c, windows), 0, kDt, 1, static_cast<std::uint32_t>(c.steps_per_window), 0.5, 5, ""});
  protocol::Advance a;
  a.dt_s = kDt;
  a.n_steps = static_cast<std::uint32_t>(c.steps_per_window);
  auto advance = [&](int w) {
    a.step = static_cast<std::uint64_t>(w) * a.n_steps;
    a.t_start_s = a.step * kDt;
    fluid.advance(a);
  };
  advance(0);
  advance(1);
  double updates = 0;
  const auto t = Clock::now();
  int w = 2;
  for (; w < windows && (w < 12 || seconds_since(t) < budget_s); ++w) {
    advance(w);
    updates += static_cast<double>(fluid.lattice().active_cells().size()) * c.steps_per_window;
  }
  const double s = seconds_since(t);
  return {updates / s / 1e6, updates / c.steps_per_window / (w - 2), w - 2};
}

// The dense kernel on a fully fluid window of the same size and collision.
double dense_mlups(double budget_s) {
  Lattice lattice({kWindowCells, kWindowCells, 0.8, true, true, Collision::TRT, 0.25});
  lattice.initialise(1e-3, 0, 0);
  lattice.step_active();
  double updates = 0;
  const auto t = Clock::now();
  while (seconds_since(t) < budget_s) {
    lattice.step_active();
    updates += lattice.cells();
  }
  return updates / seconds_since(t) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  const double budget_s = argc > 1 ? std::atof(argv[1]) : 1.0;
  // Optional filters, 0 = every case: threads (1 or 2), k, angle + 1 (1 = straight, 31 = inclined).
  const int only_threads = argc > 2 ? std::atoi(argv[2]) : 0;
  const int only_k = argc > 3 ? std::atoi(argv[3]) : 0;
  const int only_angle = argc > 4 ? std::atoi(argv[4]) : 0;
  std::printf("Crack band: the fluid participant on a %d-cell slot in a %d^2 window, TRT, tau* 0.8; M per wetted "
              "cell over the whole window's work, S against the dense kernel on the same threads\n",
              kBandCells, kWindowCells);
  for (int threads : {1, 2}) {
    if (only_threads && threads != only_threads) continue;
    omp_set_num_threads(threads);
    for (int k : {4, 100})
      for (double angle : {0.0, 30.0})
        for (int width : {2, 4, 8}) {
          if ((only_k && k != only_k) || (only_angle && angle + 1 != only_angle)) continue;
          const Case c{width, angle, k};
          // In turns: dense, band, dense; the band's share against the mean of the two.
          const double d1 = dense_mlups(0.25 * budget_s);
          const BandResult b = run_band(c, budget_s);
          const double d2 = dense_mlups(0.25 * budget_s);
          const double dense = 0.5 * (d1 + d2), share = 100 * b.mlups / dense;
          std::printf("crack band: %.1f MLUPS, %.0f %% of dense (threads %d, width %d cells, angle %.0f, k %d; "
                      "%.0f wetted cells, %d windows; dense %.1f MLUPS)\n",
                      b.mlups, share, threads, width, angle, k, b.wetted_cells, b.windows, dense);
          std::fflush(stdout);
        }
  }
  return 0;
}
