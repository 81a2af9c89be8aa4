// The injection's cells: the box search near the point gives what a look at every fluid cell
// gives — the same nearest cell (the first of equally near ones) and the same cells within the
// radius, in the same order — wherever the point lies: inside the crack, beside it, beyond its
// end, outside the window.
#include "hydrofrac/fluid/injection_cells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace hydrofrac::fluid {
namespace {

// The definition: every fluid cell looked at, in index order.
std::vector<int> every_cell(const std::vector<int>& cells, const Window& w, double dx, protocol::Point p, double radius) {
  int best = -1;
  double best_d = INFINITY;
  std::vector<int> near;
  for (int c : cells) {
    const double x = w.x0_m + (c % w.nx + 0.5) * dx - p.x, y = w.y0_m + (c / w.nx + 0.5) * dx - p.y;
    const double d = x * x + y * y;
    if (d < best_d) best_d = d, best = c;
    if (d <= radius * radius) near.push_back(c);
  }
  if (best < 0) return {};
  std::vector<int> out{best};
  for (int c : near)
    if (c != best) out.push_back(c);
  return out;
}

TEST(InjectionCells, AreThoseOfALookAtEveryFluidCellWhereverThePointLies) {
  const double dx = 1e-5;
  const Window window{-5e-4, -3e-4, 100, 60};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int far = 0, on = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // A band of fluid cells (a crack 1-6 cells across at a random angle), sometimes sparse.
    std::vector<int> cells;
    const double angle = M_PI * unit(rng), width = 1 + 5 * unit(rng), keep = trial % 3 ? 1.0 : 0.3;
    const double cx = -2e-4 + 4e-4 * unit(rng), cy = -1e-4 + 2e-4 * unit(rng);
    for (int j = 0; j < window.ny; ++j)
      for (int i = 0; i < window.nx; ++i) {
        const double x = window.x0_m + (i + 0.5) * dx - cx, y = window.y0_m + (j + 0.5) * dx - cy;
        const double across = -x * std::sin(angle) + y * std::cos(angle), along = x * std::cos(angle) + y * std::sin(angle);
        if (std::abs(across) <= 0.5 * width * dx && std::abs(along) < 3e-4 && unit(rng) < keep) cells.push_back(j * window.nx + i);
      }
    // The point: on the crack, a few cells off it, or far away (beyond the window too); the
    // radius from none to several cells.
    const double off = trial % 4 == 0 ? 0 : trial % 4 == 1 ? 3 * dx * unit(rng) : 8e-4 * unit(rng);
    const protocol::Point p{cx + off * std::cos(2 * M_PI * unit(rng)) + 0.5 * dx * unit(rng),
                            cy + off * std::sin(2 * M_PI * unit(rng)) + 0.5 * dx * unit(rng)};
    const double radius = trial % 5 == 0 ? 0.0 : 4 * dx * unit(rng);
    const std::vector<int> expected = every_cell(cells, window, dx, p, radius);
    EXPECT_EQ(injection_cells(cells, window, dx, p, radius), expected) << "trial " << trial;
    far += off > 1e-4;
    on += expected.size() > 1;
  }
  EXPECT_GT(far, 50);  // the whole list was searched in these
  EXPECT_GT(on, 50);   // and the radius took in more than one cell in these
}

TEST(InjectionCells, NoFluidCellGivesNoneAndAPointOnCellCentresTakesTheFirstOfTheEquallyNear) {
  const double dx = 1.0;
  const Window window{0, 0, 10, 10};
  EXPECT_TRUE(injection_cells({}, window, dx, {5, 5}, 2.0).empty());
  // A point on the edge between cells (4, 5) and (5, 5) is equally near both: the first in index
  // order is the source.
  const std::vector<int> cells{5 * 10 + 4, 5 * 10 + 5};
  EXPECT_EQ(injection_cells(cells, window, dx, {5.0, 5.5}, 0.0), std::vector<int>{54});
}

}  // namespace
}  // namespace hydrofrac::fluid
