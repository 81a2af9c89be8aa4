// Lattice Boltzmann throughput: million lattice updates per second (MLUPS) of the dense case (a fully wetted window)
// on 256^2, 1024^2, 2048^2 windows and of the active-cell kernel on a thin band (1 % and 10 % of
// a 1024^2 window wetted), against a plain two-lattice reference kernel (periodic, no walls) in
// the same run, a streaming-only copy with the same access pattern, and the memory-bandwidth
// limit measured here (STREAM-like triad), on OMP_NUM_THREADS threads.
//
// Usage: hydrofrac-bench-lattice [seconds per case]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <omp.h>

#include "hydrofrac/fluid/lattice.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace hydrofrac::fluid;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Triad a = b + s c over arrays far larger than the caches, on as many threads as the lattice
// kernels use (OMP_NUM_THREADS): bytes moved per second (3 x 8 bytes per element, plus the
// write-allocate of a: 4 x 8 counted). Arrays are first touched by the threads that use them.
double triad_bandwidth() {
  const long n = 1L << 25;  // 3 x 256 MB
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;
  double best = 0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t = Clock::now();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) a[i] = b[i] + 0.5 * c[i];
    best = std::max(best, 4.0 * 8 * n / seconds_since(t));
  }
  volatile double sink = a[n / 2];
  (void)sink;
  return best;
}

// Plain reference: separate arrays per direction, pull streaming with periodic wrap, BGK in
// the He-Luo form; the simplest correct kernel, for comparison only.
double reference_mlups(int n, double budget_s) {
  const int cells = n * n;
  std::vector<double> f(9 * static_cast<std::size_t>(cells)), g(f.size());
  for (int q = 0; q < 9; ++q)
    for (int c = 0; c < cells; ++c) f[q * cells + c] = d2q9::w[q] * 1e-3;
  const double omega = 1.0 / 0.8;
  std::uint64_t updates = 0;
  const auto start = Clock::now();
  while (seconds_since(start) < budget_s) {
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        double fin[9], p = 0, jx = 0, jy = 0;
        for (int q = 0; q < 9; ++q) {
          const int sx = (x - d2q9::cx[q] + n) % n, sy = (y - d2q9::cy[q] + n) % n;
          fin[q] = f[q * cells + sy * n + sx];
          p += fin[q];
          jx += d2q9::cx[q] * fin[q];
          jy += d2q9::cy[q] * fin[q];
        }
        const double ux = 3 * jx, uy = 3 * jy;
        for (int q = 0; q < 9; ++q) g[q * cells + y * n + x] = fin[q] - omega * (fin[q] - d2q9::equilibrium(q, p, ux, uy));
      }
    std::swap(f, g);
    updates += cells;
  }
  return updates / seconds_since(start) / 1e6;
}

// Streaming only: the dense kernel's memory traffic without its arithmetic — the nine
// populations of each cell pulled from their neighbours into the second lattice, in the same
// row blocks of 128 cells (nine read and nine write streams at once). What this reaches is the
// bandwidth a pull two-lattice kernel can get on this machine with this many streams (on the
// kernels' threads); the triad (three streams) is the machine's limit.
double streaming_only_mlups(int n, double budget_s) {
  const std::size_t stride = static_cast<std::size_t>(n) * n + 8;
  std::vector<double> f(9 * stride, 1e-3), g(f.size(), 0.0);
  std::uint64_t updates = 0;
  const auto start = Clock::now();
  while (seconds_since(start) < budget_s) {
#pragma omp parallel for schedule(static)
    for (int y = 1; y < n - 1; ++y)
      for (int b = 1; b < n - 1; b += 128) {
        const int len = std::min(128, n - 1 - b);
        for (int q = 0; q < 9; ++q) {
          const double* in = f.data() + q * stride + y * n + b - (d2q9::cx[q] + d2q9::cy[q] * n);
          double* out = g.data() + q * stride + y * n + b;
          for (int i = 0; i < len; ++i) out[i] = in[i];
        }
      }
    std::swap(f, g);
    updates += static_cast<std::uint64_t>(n - 2) * (n - 2);
  }
  return updates / seconds_since(start) / 1e6;
}

double lattice_mlups(Lattice& lat, double budget_s) {
  lat.initialise(1e-3, 1e-3, 0);
  std::uint64_t updates = 0;
  const std::uint64_t per_step = lat.active_cells().size();
  const auto start = Clock::now();
  while (seconds_since(start) < budget_s) {
    lat.step_active();
    updates += per_step;
  }
  return updates / seconds_since(start) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  const double budget = argc > 1 ? std::atof(argv[1]) : 2.0;
  const double bw = triad_bandwidth();
  // Two-lattice update: 9 doubles read, 9 written (+ 9 write-allocate) = 216 bytes.
  const double limit = bw / 216 / 1e6;
  std::printf("Measured triad bandwidth (%d thread(s)): %.1f GB/s -> two-lattice D2Q9 limit %.0f MLUPS\n"
              "(the plain reference kernel runs on one thread)\n\n",
              omp_get_max_threads(), bw / 1e9, limit);
  std::printf("| kernel | window | updated cells | MLUPS | share of the bandwidth limit |\n|---|---|---:|---:|---:|\n");
  for (int n : {256, 1024, 2048}) {
    const double ref = reference_mlups(n, budget);
    std::printf("| plain reference (periodic) | %d^2 | %d | %.1f | %.0f %% |\n", n, n * n, ref, 100 * ref / limit);
    const double copy = streaming_only_mlups(n, budget);
    std::printf("| streaming only (no collision) | %d^2 | %d | %.1f | %.0f %% |\n", n, (n - 2) * (n - 2), copy,
                100 * copy / limit);
    Lattice lat({n, n, 0.8, true, true});
    const double m = lattice_mlups(lat, budget);
    std::printf("| hydrofrac dense | %d^2 | %d | %.1f | %.0f %% (%.0f %% of streaming only) |\n", n, n * n, m,
                100 * m / limit, 100 * m / copy);
    Lattice trt({n, n, 0.8, true, true, Collision::TRT, 0.25});
    const double t = lattice_mlups(trt, budget);
    std::printf("| hydrofrac dense, TRT | %d^2 | %d | %.1f | %.0f %% (%.0f %% of streaming only) |\n", n, n * n, t,
                100 * t / limit, 100 * t / copy);
    std::fflush(stdout);
  }
  for (const auto& [share, collision] : {std::pair{0.01, Collision::BGK}, std::pair{0.10, Collision::BGK},
                                         std::pair{0.01, Collision::TRT}}) {
    const int n = 1024;
    const char* name = collision == Collision::TRT ? "hydrofrac active, TRT" : "hydrofrac active";
    Lattice lat({n, n, 0.8, false, false, collision, 0.25});
    // A horizontal band (a fracture) of share x n rows, with a PSM row on each side.
    const int rows = std::max(1, static_cast<int>(share * n));
    const int y0 = n / 2 - rows / 2;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const bool band = y >= y0 && y < y0 + rows;
        lat.solid_fraction[lat.index(x, y)] = band ? ((y == y0 || y == y0 + rows - 1) && rows > 2 ? 0.5 : 0.0) : 1.0;
      }
    lat.refresh_geometry();
    // The active path and the dense kernel on a full window of the same collision, in turns of
    // a tenth of the budget: the machine's load drifts (±20 %), the turns see the same drift.
    Lattice full({n, n, 0.8, true, true, collision, 0.25});
    lat.initialise(1e-3, 1e-3, 0);
    full.initialise(1e-3, 1e-3, 0);
    double active_s = 0, dense_s = 0;
    std::uint64_t active_updates = 0, dense_updates = 0;
    for (int turn = 0; turn < 10; ++turn) {
      for (bool dense_turn : {false, true}) {
        Lattice& l = dense_turn ? full : lat;
        std::uint64_t updates = 0;
        const auto t = Clock::now();
        while (seconds_since(t) < budget / 10) {
          l.step_active();
          updates += l.active_cells().size();
        }
        (dense_turn ? dense_s : active_s) += seconds_since(t);
        (dense_turn ? dense_updates : active_updates) += updates;
      }
    }
    const double a = active_updates / active_s / 1e6, dense = dense_updates / dense_s / 1e6;
    std::printf("| %s | %d^2, %.0f %% wetted | %zu | %.1f | %.0f %% (dense %d^2 in the same turns: %.1f, cost per "
                "cell %.2fx dense) |\n",
                name, n, 100 * share, lat.active_cells().size(), a, 100 * a / limit, n, dense, dense / a);
    std::fflush(stdout);
  }
  return 0;
}
