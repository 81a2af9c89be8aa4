// The D2Q9 He-Luo lattice against analytic flows: plane Poiseuille (second-order convergence),
// Couette by a moving wall and by a partially saturated moving wall, a channel with walls at
// fractional cell positions, mass conservation, injection into a closed box; and the dense
// and active kernels give the same populations.
#include "hydrofrac/fluid/lattice.hpp"
#include "support/lattice_flows.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

namespace hydrofrac::fluid {
namespace {

using testing::poiseuille_error;
using testing::run_to_steady;

// The populations of every fluid cell, in active order.
std::vector<double> active_populations(const Lattice& lat) {
  std::vector<double> out;
  for (int c : lat.active_cells())
    for (int q = 0; q < d2q9::Q; ++q) out.push_back(lat.population(q, c));
  return out;
}

// Equal to the last bit, element by element: a difference in the last bit, or a NaN, shows.
::testing::AssertionResult same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i]))
      return ::testing::AssertionFailure() << "element " << i << ": " << a[i] << " and " << b[i];
  return ::testing::AssertionSuccess();
}

TEST(LatticeFlows, PoiseuilleConvergesAtSecondOrder) {
  // BGK with half-way bounce-back has a tau-dependent wall slip that falls like 1/H^2.
  // Measured at tau = 0.8: 8.1e-3, 2.0e-3, 5.1e-4 for 8, 16, 32 cells across.
  const double e8 = poiseuille_error(8, 0.8), e16 = poiseuille_error(16, 0.8), e32 = poiseuille_error(32, 0.8);
  EXPECT_GT(e8 / e16, 3.5) << e8 << " " << e16;
  EXPECT_GT(e16 / e32, 3.5) << e16 << " " << e32;
  EXPECT_LT(e32, 1e-3);
}

TEST(LatticeFlows, TrtWithMagicThreeSixteenthsPlacesTheWallsExactly) {
  // Ginzburg: with Lambda = 3/16 half-way bounce-back sits exactly half-way for Poiseuille at any
  // tau, where BGK's wall moves with tau (error ~ (tau - 1/2)^2 / H^2).
  const double bgk = poiseuille_error(8, 1.5);
  const double trt = poiseuille_error(8, 1.5, Collision::TRT, 3.0 / 16);
  EXPECT_GT(bgk, 1e-2);
  EXPECT_LT(trt, 1e-8) << "BGK " << bgk;
}

TEST(LatticeFlows, CouetteByAMovingWallIsLinear) {
  const int ny = 12;
  const double U = 1e-3;
  Lattice lat({4, ny, 0.9, true, false});
  for (int x = 0; x < 4; ++x) {
    lat.solid_fraction[lat.index(x, ny - 1)] = 1.0;  // moving wall row
    lat.wall_ux_lb[lat.index(x, ny - 1)] = U;
  }
  lat.refresh_geometry();
  lat.initialise(0, 0, 0);
  run_to_steady(lat);
  // Walls half-way: y = -1/2 (static) and y = ny - 3/2 (moving): u = U (y + 1/2) / (ny - 1).
  for (int y = 0; y < ny - 1; ++y) {
    double ux, uy;
    lat.velocity(lat.index(2, y), ux, uy);
    EXPECT_NEAR(ux, U * (y + 0.5) / (ny - 1), 1e-10 * U) << "row " << y;
    EXPECT_NEAR(uy, 0.0, 1e-12);
  }
}

TEST(LatticeFlows, CouetteByAPartiallySaturatedMovingWall) {
  // The top fluid row is a PSM cell (eps = 0.5) moving with U; above it a moving wall row.
  // The interior profile must be linear and reach U inside the PSM cell.
  const int ny = 14;
  const double U = 1e-3;
  Lattice lat({4, ny, 0.9, true, false});
  for (int x = 0; x < 4; ++x) {
    for (int y : {ny - 2, ny - 1}) {
      lat.solid_fraction[lat.index(x, y)] = y == ny - 1 ? 1.0 : 0.5;
      lat.wall_ux_lb[lat.index(x, y)] = U;
    }
  }
  lat.refresh_geometry();
  lat.initialise(0, 0, 0);
  run_to_steady(lat);
  // Least-squares line through the pure-fluid rows 0 .. ny - 3.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const int n = ny - 2;
  std::vector<double> u(n);
  for (int y = 0; y < n; ++y) {
    double uy;
    lat.velocity(lat.index(1, y), u[y], uy);
    sx += y, sy += u[y], sxx += y * y, sxy += y * u[y];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), intercept = (sy - slope * sx) / n;
  for (int y = 0; y < n; ++y) EXPECT_NEAR(u[y], intercept + slope * y, 1e-9 * U) << "row " << y;
  // Where the line reaches U: inside the PSM row, whose cell spans [ny - 2.5, ny - 1.5].
  const double y_wall = (U - intercept) / slope;
  EXPECT_GT(y_wall, ny - 2.5);
  EXPECT_LT(y_wall, ny - 1.5);
  // And the static wall at y = -1/2 where the line reaches 0.
  EXPECT_NEAR(-intercept / slope, -0.5, 1e-6);
}

TEST(LatticeFlows, WallsAtFractionalPositionsCarryTheEffectiveWidthsFlowRate) {
  // Channel of 16 fluid rows with a PSM row of solid fraction eps on each side (walls at the
  // window edges beyond): the effective width is 16 + 2 (1 - eps), and the flow rate must follow
  // Q = a H_eff^3 / (12 nu). Measured at tau = 0.8: Q / Q_exact = 0.993, 0.995, 1.003 for
  // eps = 0.25, 0.5, 0.75 (effective width within 0.05 cells). Tolerance 1.5 %: a wall-position
  // error of at most 0.09 cells on a 17-cell channel.
  for (double eps : {0.25, 0.5, 0.75})
    EXPECT_LT(std::abs(testing::fractional_wall_flow_error(16, eps, 0.8)), 0.015) << "eps = " << eps;
}

TEST(LatticeConservation, ClosedBoxWithStaticWallsConservesMassToRoundOff) {
  Lattice lat({20, 14, 0.7, false, false});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(0, 1);
  for (int c = 0; c < lat.cells(); ++c)
    if (d(rng) < 0.1) lat.solid_fraction[c] = d(rng) < 0.5 ? 1.0 : d(rng);  // obstacles and PSM cells
  lat.refresh_geometry();
  lat.initialise(1e-3, 0, 0);
  // Stir it: a body acceleration for a while, then free decay.
  lat.set_body_acceleration(1e-5, -2e-5);
  for (int s = 0; s < 200; ++s) lat.step_active();
  const double before = lat.total_pressure();
  lat.set_body_acceleration(0, 0);
  for (int s = 0; s < 2000; ++s) lat.step_active();
  EXPECT_NEAR(lat.total_pressure(), before, 1e-13 * lat.cells());
}

TEST(LatticeConservation, AFloodedChannelFillsAtItsNeighboursPressureAndKeepsTheMass) {
  // A 4-cell pocket at pressure p opens into a 20-cell channel in one step (a new interface
  // element): every new cell must start from the pocket's pressure, not only the one touching
  // it (the others once started at zero), and the mass p0 + p per cell is conserved, so the
  // common pressure falls by what the new volume costs (K dV / V in lattice units).
  Lattice lat({30, 5, 0.8, false, false});
  lat.solid_fraction.assign(lat.cells(), 1.0);
  for (int x = 1; x < 5; ++x) lat.solid_fraction[lat.index(x, 2)] = 0.0;
  lat.refresh_geometry();
  lat.initialise(0, 0, 0);
  lat.set_source({lat.index(2, 2)}, 0.05);
  for (int s = 0; s < 50; ++s) lat.step_active();
  lat.set_source({}, 0);
  for (int s = 0; s < 2000; ++s) lat.step_active();  // settles to a uniform pressure
  const double n_before = static_cast<double>(lat.active_cells().size());
  const double mass_before = n_before * d2q9::p0 + lat.total_pressure();
  for (int x = 5; x < 25; ++x) lat.solid_fraction[lat.index(x, 2)] = 0.0;
  lat.refresh_geometry();
  const double n_after = static_cast<double>(lat.active_cells().size());
  ASSERT_EQ(n_after, 24.0);
  EXPECT_NEAR(n_after * d2q9::p0 + lat.total_pressure(), mass_before, 1e-12);
  double lo = INFINITY, hi = -INFINITY;
  for (int c : lat.active_cells()) lo = std::min(lo, lat.pressure(c)), hi = std::max(hi, lat.pressure(c));
  EXPECT_LT(hi - lo, 1e-6) << "the new cells start at the pocket's pressure, spread evenly";
  EXPECT_NEAR(lo, (mass_before - n_after * d2q9::p0) / n_after, 1e-6);
}

// A closed channel (12 cells across) whose top wall opens by part of a cell per window, only
// over its right quarter: the fluid that opening needs must come from the left. Counted per
// step through the mid-section: the velocity flux sum_y u_x, against the growth of the mass
// (volume sum (1 - eps) plus stored p / p0) to the right of it.
struct OpeningChannel {
  double mass_gained_right = 0, velocity_flux = 0, far_change = 0, total_change = 0;
};
OpeningChannel open_far_wall(int radius_cells) {
  LatticeSettings settings{160, 14, 0.8, false, false, Collision::BGK, 0.25};
  settings.wall_mass_radius_cells = radius_cells;
  Lattice lat(settings);
  for (int x = 0; x < 160; ++x) {
    lat.solid_fraction[lat.index(x, 0)] = lat.solid_fraction[lat.index(x, 13)] = 1.0;
    if (x >= 120) lat.solid_fraction[lat.index(x, 12)] = 0.9;
  }
  lat.refresh_geometry();
  lat.initialise(0.01, 0, 0);
  auto mass_right = [&] {
    double m = 0;
    for (int y = 1; y < 13; ++y)
      for (int x = 80; x < 160; ++x) m += (1 - lat.solid_fraction[lat.index(x, y)]) + lat.pressure(lat.index(x, y)) / d2q9::p0;
    return m;
  };
  auto far_sum = [&] {  // the cells more than 40 cells from any opening wall cell
    double m = 0;
    for (int y = 1; y < 13; ++y)
      for (int x = 0; x < 80; ++x) m += lat.pressure(lat.index(x, y));
    return m;
  };
  OpeningChannel r;
  const double right0 = mass_right(), total0 = lat.total_pressure();
  std::vector<int> changed;
  for (int x = 120; x < 160; ++x) changed.push_back(lat.index(x, 12));
  for (int window = 0; window < 40; ++window) {
    for (int c : changed) lat.solid_fraction[c] -= 0.005;
    const double far_before = far_sum();
    lat.refresh_geometry(changed);
    r.far_change += std::abs(far_sum() - far_before);
    for (int s = 0; s < 10; ++s) {
      lat.step_active();
      for (int y = 1; y < 13; ++y) {
        double ux, uy;
        lat.velocity(lat.index(80, y), ux, uy);
        r.velocity_flux += ux;
      }
    }
  }
  r.mass_gained_right = mass_right() - right0;
  // Volume opened (40 cells x 0.2) less what the fluid gave up by expanding: the mass is kept.
  r.total_change = lat.total_pressure() / d2q9::p0 + 40 * 0.2 - total0 / d2q9::p0;
  return r;
}

TEST(LatticeConservation, AWallOpeningFarFromTheFluidIsFilledByFlowWhenItsMassStaysNearIt) {
  const OpeningChannel spread = open_far_wall(0), near = open_far_wall(4);
  std::printf("[ measured ] velocity flux / mass gained right: %.4f (radius 4), %.4f (everywhere)\n",
              near.velocity_flux / near.mass_gained_right, spread.velocity_flux / spread.mass_gained_right);
  // Both keep the mass (to round-off over 40 hand-overs).
  EXPECT_NEAR(spread.total_change, 0.0, 1e-10);
  EXPECT_NEAR(near.total_change, 0.0, 1e-10);
  // Within 4 cells: a hand-over changes no cell 40 cells away, and what the right half gains
  // crosses the mid-section as flow — the velocity flux equals it within 5 % (the flux is the
  // cell-centre velocity one cell off the exact face between x = 79 and 80, over a transient
  // with waves; measured 1.009).
  EXPECT_EQ(near.far_change, 0.0);
  EXPECT_NEAR(near.velocity_flux, near.mass_gained_right, 0.05 * near.mass_gained_right);
  // Spread over every fluid cell, the hand-over takes from the far cells at once and the
  // pressure stays even: nothing needs to flow (measured 0.0000 of it).
  EXPECT_GT(spread.far_change, 0.0);
  EXPECT_LT(spread.velocity_flux, 0.7 * spread.mass_gained_right);
}

TEST(LatticeConservation, InjectionRaisesThePressureAsTheBulkModulusSays) {
  // Closed box of V fluid cells fed at dV per step: dp/dt = K_lb dV / V with K_lb = 1/3.
  Lattice lat({10, 10, 0.8, false, false});
  lat.initialise(0, 0, 0);
  const double dv = 1e-4;
  lat.set_source({lat.index(5, 5)}, dv);
  const int steps = 3000;
  for (int s = 0; s < steps; ++s) lat.step_active();
  const double mean = lat.total_pressure() / lat.cells();
  EXPECT_NEAR(mean, d2q9::cs2 * dv * steps / lat.cells(), 1e-12);
}

TEST(LatticeKernels, AFluidRegionEvolvesTheSameInAnyWindowAroundIt) {
  // The populations are stored for the fluid cells only, in slots that depend on the window
  // and on the cells around: the same walled box (moving and partially saturated walls, a
  // source, a body force) in a tight window and at an offset in a wide one, through a wall
  // that opens halfway (cells turn fluid: new slots for all), must give the same populations
  // to the last bit.
  auto run = [](int nx, int ny, int x0, int y0) {
    Lattice lat({nx, ny, 0.75, false, false, Collision::TRT, 0.25});
    lat.solid_fraction.assign(lat.cells(), 1.0);
    lat.refresh_geometry();
    auto box = [&](int open) {
      std::vector<int> changed;
      for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 16; ++x) {
          const int c = lat.index(x0 + x, y0 + y);
          double eps = 1.0;
          if (y >= 1 && y <= 7 && x >= 1 && x <= 14) eps = y == 7 ? 0.4 : 0.0;
          if (x > 8 && y == 7) eps = open ? 0.2 : 1.0;  // part of the lid, opening later
          if (eps != lat.solid_fraction[c]) changed.push_back(c);
          lat.solid_fraction[c] = eps;
          lat.wall_ux_lb[c] = y == 8 ? 2e-3 : 0.0;
        }
      std::sort(changed.begin(), changed.end());
      lat.refresh_geometry(changed);
    };
    box(0);
    lat.initialise(1e-3, 0, 0);
    lat.set_body_acceleration(1e-6, 0);
    lat.set_source({lat.index(x0 + 2, y0 + 2)}, 1e-3);
    for (int s = 0; s < 300; ++s) lat.step_active();
    box(1);
    for (int s = 0; s < 200; ++s) lat.step_active();
    std::vector<double> out;
    for (int y = 0; y < 9; ++y)
      for (int x = 0; x < 16; ++x)
        for (int q = 0; q < d2q9::Q; ++q) out.push_back(lat.population(q, lat.index(x0 + x, y0 + y)));
    return out;
  };
  EXPECT_TRUE(same_bits(run(16, 9, 0, 0), run(300, 40, 123, 17)));
}

class RowKernels : public ::testing::TestWithParam<Collision> {};

TEST_P(RowKernels, EqualThePerCellRoutineBitForBit) {
  // A window with a large plain-fluid region (plain row kernel) around moving walls, PSM cells
  // of several fractions and sources in the fluid and inside a PSM row (mixed row kernel), and
  // static window edges above and below (per-cell routine).
  auto run = [](bool rows) {
    LatticeSettings s{40, 30, 0.7, true, false, GetParam(), 0.25};
    s.row_kernel = rows;
    Lattice lat(s);
    for (int x = 12; x < 20; ++x) {
      lat.solid_fraction[lat.index(x, 15)] = 1.0;
      lat.wall_ux_lb[lat.index(x, 15)] = -2e-3;
      lat.wall_uy_lb[lat.index(x, 15)] = 1e-3;
      lat.solid_fraction[lat.index(x, 16)] = 0.35 + 0.05 * (x % 3);
      lat.wall_ux_lb[lat.index(x, 16)] = 1e-3;
      lat.wall_uy_lb[lat.index(x, 16)] = -5e-4 * (x % 2);
    }
    lat.refresh_geometry();
    lat.set_body_acceleration(3e-6, -1e-6);
    lat.set_source({lat.index(30, 5), lat.index(14, 16)}, 2e-3);
    lat.initialise(1e-3, 0, 0);
    for (int step = 0; step < 400; ++step) lat.step_active();
    return active_populations(lat);
  };
  // The row kernels leave out products with a zero velocity component, which add exactly
  // nothing: the populations (none of them zero here) are equal to the last bit.
  EXPECT_TRUE(same_bits(run(true), run(false)));
}

// A crack at `angle` to the rows, 5.2 cells across with partially saturated walls of every
// fraction, its walls moving apart, a source inside, a body force along it: the populations of
// its cells after 300 steps, through the row kernels and listed blocks or the per-cell routine.
std::vector<double> band_populations(Collision collision, bool rows, double angle) {
  LatticeSettings s{90, 70, 0.7, false, false, collision, 0.25};
  s.row_kernel = rows;
  Lattice lat(s);
  const double c = std::cos(angle), sn = std::sin(angle);
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 90; ++x) {
      const double X = x + 0.5 - 45, Y = y + 0.5 - 35.3;
      const double along = X * c + Y * sn, across = -X * sn + Y * c;
      const int cell = lat.index(x, y);
      lat.solid_fraction[cell] = std::abs(along) < 40 ? std::clamp(std::abs(across) - 2.6 + 0.5, 0.0, 1.0) : 1.0;
      lat.wall_ux_lb[cell] = -1e-3 * sn * (across > 0 ? 1 : -1);
      lat.wall_uy_lb[cell] = 1e-3 * c * (across > 0 ? 1 : -1);
    }
  lat.refresh_geometry();
  lat.set_body_acceleration(2e-6 * c, 2e-6 * sn);
  lat.set_source({lat.index(45, 35)}, 1e-3);
  lat.initialise(1e-3, 0, 0);
  for (int step = 0; step < 300; ++step) lat.step_active();
  return active_populations(lat);
}

TEST_P(RowKernels, OnABandAcrossTheRowsEqualThePerCellRoutineBitForBit) {
  // At 35 degrees: a few cells per row, so the listed blocks (every mixed and bounce cell,
  // short plain runs) carry it.
  const auto rows = band_populations(GetParam(), true, 0.61);
  ASSERT_GT(rows.size(), 9u * 300);  // the band is open
  EXPECT_TRUE(same_bits(rows, band_populations(GetParam(), false, 0.61)));
}

TEST_P(RowKernels, OnABandAlongTheRowsEqualThePerCellRoutineBitForBit) {
  // Along the rows: long runs of partially saturated and bounce cells whose directions come
  // from walls or from fluid for the whole run (uniform runs), ends and source listed.
  const auto rows = band_populations(GetParam(), true, 0.0);
  ASSERT_GT(rows.size(), 9u * 300);
  EXPECT_TRUE(same_bits(rows, band_populations(GetParam(), false, 0.0)));
}

INSTANTIATE_TEST_SUITE_P(BgkAndTrt, RowKernels, ::testing::Values(Collision::BGK, Collision::TRT),
                         [](const auto& info) { return info.param == Collision::BGK ? "BGK" : "TRT"; });

TEST(LatticeKernels, ResultsDoNotDependOnTheThreadCount) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Lattice lat({64, 40, 0.7, false, true, Collision::TRT, 0.25});
    for (int x = 10; x < 30; ++x) lat.solid_fraction[lat.index(x, 20)] = x % 3 == 0 ? 1.0 : 0.4;
    lat.refresh_geometry();
    lat.set_body_acceleration(2e-6, 1e-6);
    lat.set_source({lat.index(5, 5)}, 1e-3);
    lat.initialise(0, 0, 0);
    for (int s = 0; s < 300; ++s) lat.step_active();
    return active_populations(lat);
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(1);
  EXPECT_TRUE(same_bits(one, two));
}

TEST(LatticeGeometry, IncrementalRefreshEqualsTheFullRefresh) {
  // A slot whose walls move every window: cells open, close, and change their solid fraction
  // and wall velocity, fluid cells get and lose wall neighbours; a source sits in it. One lattice is told only the cells that changed,
  // the other rebuilds everything; the populations, active cells and kernels' results must be
  // equal to the last bit (the hand-over to opening and closing cells included).
  auto geometry = [](Lattice& lat, int window, std::vector<int>& changed) {
    changed.clear();
    const double half = 2.2 + 1.5 * std::sin(0.7 * window);  // half-opening in cells
    for (int y = 0; y < lat.ny(); ++y)
      for (int x = 0; x < lat.nx(); ++x) {
        const int c = lat.index(x, y);
        const double d = std::abs(y + 0.5 - 10.0) - (x > 4 && x < 30 ? half + 0.1 * x / 30 : -1.0);
        // Smooth walls, and sharp ones two windows in four (fluid cells next to new walls).
        const double eps = window % 4 < 2 ? (d > 0 ? 1.0 : 0.0) : std::clamp(d + 0.5, 0.0, 1.0);
        const double ux = eps < 1 ? 1e-3 * std::cos(0.3 * window + x) : 0.0;
        if (eps != lat.solid_fraction[c]) changed.push_back(c);  // wall velocities need no refresh
        lat.solid_fraction[c] = eps;
        lat.wall_ux_lb[c] = ux;
        lat.wall_uy_lb[c] = eps < 1 ? -5e-4 * (y < 10 ? 1 : -1) : 0.0;
      }
  };
  for (Collision collision : {Collision::BGK, Collision::TRT}) {
    LatticeSettings s{36, 20, 0.8, false, false, collision, 0.25};
    Lattice incremental(s), full(s);
    std::vector<int> changed;
    for (Lattice* lat : {&incremental, &full}) {
      geometry(*lat, 0, changed);
      lat->refresh_geometry();
      lat->initialise(1e-3, 0, 0);
      lat->set_source({lat->index(6, 10)}, 1e-4);
    }
    for (int window = 1; window < 40; ++window) {
      geometry(incremental, window, changed);
      incremental.refresh_geometry(changed);
      geometry(full, window, changed);
      full.refresh_geometry();
      for (int k = 0; k < 5; ++k) {
        incremental.step_active();
        full.step_active();
      }
      ASSERT_EQ(incremental.active_cells(), full.active_cells()) << "window " << window;
      for (int c : full.active_cells())
        for (int q = 0; q < d2q9::Q; ++q)
          ASSERT_EQ(std::bit_cast<std::uint64_t>(incremental.population(q, c)),
                    std::bit_cast<std::uint64_t>(full.population(q, c)))
              << "window " << window << " cell " << c << " direction " << q;
    }
    EXPECT_GT(full.active_cells().size(), 100u);  // the slot is open
  }
}

TEST(LatticeGeometry, ChangedCellsOutOfOrderAreRefused) {
  Lattice lat({8, 8, 0.8, false, false});
  EXPECT_THROW(lat.refresh_geometry({5, 3}), std::invalid_argument);
  EXPECT_THROW(lat.refresh_geometry({64}), std::invalid_argument);
}

TEST(LatticeGeometry, AStateWhoseFluidCellsAreNotItsNonWallCellsIsRefusedBeforeAnythingChanges) {
  // A state holds the fluid cells' populations only; a restart file whose cell list does not
  // match its solid fractions (a non-wall cell left out, a wall listed) cannot be restored, and
  // the lattice keeps what it had. A consistent one restores to the last bit.
  Lattice lat({12, 8, 0.8, false, false, Collision::BGK, 0.25});
  lat.solid_fraction.assign(lat.cells(), 1.0);
  for (int y = 2; y < 6; ++y)
    for (int x = 2; x < 10; ++x) lat.solid_fraction[lat.index(x, y)] = y == 5 ? 0.5 : 0.0;
  lat.refresh_geometry();
  lat.initialise(0.01, 1e-3, 0.0);
  for (int k = 0; k < 5; ++k) lat.step_active();
  const Lattice::State good = lat.save();
  const std::vector<double> before = active_populations(lat);
  Lattice::State left_out = good;
  left_out.solid_fraction[lat.index(1, 1)] = 0.3;  // non-wall, not among the fluid cells
  EXPECT_THROW(lat.load(left_out), std::invalid_argument);
  Lattice::State wall_listed = good;
  wall_listed.solid_fraction[wall_listed.active.front()] = 1.0;
  EXPECT_THROW(lat.load(wall_listed), std::invalid_argument);
  EXPECT_TRUE(same_bits(active_populations(lat), before));
  EXPECT_EQ(lat.solid_fraction[lat.index(1, 1)], 1.0);
  for (int k = 0; k < 3; ++k) lat.step_active();
  lat.load(good);
  EXPECT_TRUE(same_bits(active_populations(lat), before));
}

TEST(LatticeGuards, TauAtOneHalfIsRefusedWithWhatToChange) {
  try {
    Lattice lat({4, 4, 0.5, false, false});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tau* = 0.5 must be > 1/2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydrofrac::fluid
