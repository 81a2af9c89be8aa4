// The wellbore pressure of the LB fluid (fluid/wellbore_pressure.hpp) on a channel fed by a disc
// of source cells — the coupled KGD's injection, 18 cells across, 32 source cells within 3
// cells of the centre — against the smooth pressure field continued to the centre (a line
// fitted to the column means 6-30 cells away on both sides: the channel's own axial gradient).
#include "hydrofrac/fluid/wellbore_pressure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace hydrofrac::fluid {
namespace {

struct SourceChannel {
  double smooth_at_centre = 0, wellbore = 0, source_cells = 0, per_step = 0;  // lattice pressure units
  std::size_t sources = 0, around = 0;
};

SourceChannel run_source_channel(double tau) {
  const int nx = 240, ny = 18, cx = nx / 2, cy = ny / 2;
  Lattice lat({nx, ny, tau, false, false, Collision::TRT, 0.25});
  lat.initialise(1.0, 0, 0);
  std::vector<int> sources;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= 9.0) sources.push_back(lat.index(x, y));
    }
  // 4.69e-3 cells of volume per source cell and step: the coupled KGD's Q0 dt / (32 dx^2).
  const double per_cell = 4.69e-3;
  lat.set_source(sources, per_cell * static_cast<double>(sources.size()));
  for (int s = 0; s < 12000; ++s) lat.step_active();

  auto column = [&](int x) {
    double m = 0;
    for (int y = 0; y < ny; ++y) m += lat.pressure(lat.index(x, y));
    return m / ny;
  };
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int k = 6; k <= 30; ++k)
    for (int x : {cx + k, cx - 1 - k}) {
      const double d = k + 0.5, m = column(x);
      sx += d, sy += m, sxx += d * d, sxy += d * m, ++n;
    }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  SourceChannel r;
  r.smooth_at_centre = (sy - slope * sx) / n;
  r.wellbore = wellbore_pressure_lb(lat, sources);
  r.source_cells = source_cells_pressure_lb(lat, sources);
  r.per_step = d2q9::cs2 * per_cell;  // P_S: one step's injection in a source cell's pressure
  r.sources = sources.size();
  r.around = cells_around_sources(lat, sources).size();
  return r;
}

TEST(WellborePressure, CellsAroundTheSourceCarryTheSmoothFieldTheSourceCellsDoNot) {
  const SourceChannel a = run_source_channel(0.5375), b = run_source_channel(0.8);
  std::printf("[ measured ] ring - smooth: %+.4f P_S (tau 0.5375), %+.4f P_S (0.8); sources - smooth: %+.4f, %+.4f P_S\n",
              (a.wellbore - a.smooth_at_centre) / a.per_step, (b.wellbore - b.smooth_at_centre) / b.per_step,
              (a.source_cells - a.smooth_at_centre) / a.per_step, (b.source_cells - b.smooth_at_centre) / b.per_step);
  ASSERT_EQ(a.sources, 32u);
  ASSERT_EQ(a.around, 28u) << "the ring of fully fluid cells around the disc";
  // The ring against the smooth field at the centre: within 0.03 P_S — the radial flow's near
  // field 3-4 cells out, a viscous term (measured -0.006 P_S at tau 0.5375, -0.022 P_S at 0.8),
  // against the source cells' 0.6-1.1 P_S. In the coupled KGD P_S = 156 Pa, 9 % of the
  // pressure: 0.03 P_S is 0.3 % of it.
  EXPECT_NEAR(a.wellbore, a.smooth_at_centre, 0.03 * a.per_step);
  EXPECT_NEAR(b.wellbore, b.smooth_at_centre, 0.03 * b.per_step);
  // The source cells themselves lie above by half a step's injection (populations that hold
  // mass not yet streamed) plus a term growing with tau - 1/2 (the dilatation's viscous normal
  // stress): measured 0.59 P_S at tau 0.5375 and 1.07 P_S at 0.8 — so (offset - P_S/2) grows
  // as tau - 1/2, eight times from the first to the second within 20 %.
  const double oa = (a.source_cells - a.smooth_at_centre) / a.per_step - 0.5;
  const double ob = (b.source_cells - b.smooth_at_centre) / b.per_step - 0.5;
  EXPECT_GT(oa, 0.0);
  EXPECT_NEAR(ob / oa, (0.8 - 0.5) / (0.5375 - 0.5), 0.2 * 8) << oa << " " << ob;
}

}  // namespace
}  // namespace hydrofrac::fluid
