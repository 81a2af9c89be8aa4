// Cost of the fluid's per-window geometry update against the window's size: a slot of fixed
// size (400 cells long, opening 3.3 -> 5.3 cells over the run, walls moving) in windows of
// 512^2, 1024^2 and 2048^2 cells. Per window: rasterise the wall mesh (sparse), apply it to the
// lattice (LatticeWalls: only covered cells, refresh of those whose solid fraction changed), and,
// for comparison, a full refresh of the same lattice (every cell of the window, as before the
// incremental update) and one LB step on the active cells. Medians over the windows, in µs.
//
// Usage: hydrofrac-bench-geometry [windows]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hydrofrac/fluid/fluid_participant.hpp"
#include "hydrofrac/fluid/lattice_walls.hpp"
#include "hydrofrac/fluid/wall_rasterizer.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace hydrofrac::fluid;

double us_since(Clock::time_point t) { return std::chrono::duration<double, std::micro>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int windows = argc > 1 ? std::atoi(argv[1]) : 200;
  LatticeUnits units;
  units.dx_m = 1e-4;
  units.dt_s = 1e-5;
  units.viscosity_m2_per_s = 1e-3;  // tau* = 0.8
  const double dx = units.dx_m, window_time_s = 4 * units.dt_s;
  std::printf("| window | covered cells (last) | rasterise [µs] | apply, incremental [µs] | full refresh [µs] | "
              "one LB step, active [µs] |\n|---|---:|---:|---:|---:|---:|\n");
  for (int n : {512, 1024, 2048}) {
    // The slot centred in the window; it opens by two cells over the run.
    const double half = 0.5 * n * dx;
    PrescribedSlot slot{{-200 * dx, 0.37 * dx}, {200 * dx, 0.37 * dx}, 3.3 * dx, 2 * dx / (windows * window_time_s), 40};
    const Window window{-half, -half, n, n};
    Lattice lattice({n, n, units.tau(), false, false, Collision::TRT, 0.25});
    lattice.solid_fraction.assign(lattice.cells(), 1.0);
    lattice.refresh_geometry();
    lattice.initialise(0.0, 0, 0);
    LatticeWalls walls(0.1 / std::sqrt(3.0));  // fluid.max_wall_mach's default, 0.1 c_s
    WallRasterizer rasterize(window, units);    // as the fluid keeps it, storage reused
    std::vector<double> raster_us, apply_us, full_us, step_us;
    std::size_t covered = 0;
    for (int k = 0; k < windows; ++k) {
      const auto mesh = slot.at(k * window_time_s);
      auto t = Clock::now();
      const Rasterized& r = rasterize(mesh);
      raster_us.push_back(us_since(t));
      t = Clock::now();
      walls.apply(r, lattice);
      apply_us.push_back(us_since(t));
      t = Clock::now();
      lattice.refresh_geometry();  // nothing changed since: no hand-over, only the full pass
      full_us.push_back(us_since(t));
      t = Clock::now();
      lattice.step_active();
      step_us.push_back(us_since(t));
      covered = r.cells.size();
    }
    std::printf("| %d^2 | %zu | %.0f | %.0f | %.0f | %.0f |\n", n, covered, median(raster_us), median(apply_us),
                median(full_us), median(step_us));
    std::fflush(stdout);
  }
  return 0;
}
