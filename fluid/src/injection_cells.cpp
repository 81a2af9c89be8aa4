#include "hydrofrac/fluid/injection_cells.hpp"

#include <algorithm>
#include <cmath>

namespace hydrofrac::fluid {

std::vector<int> injection_cells(const std::vector<int>& fluid_cells, const Window& window, double dx_m,
                                 const protocol::Point& point, double radius_m) {
  int best = -1;
  double best_d = INFINITY;
  std::vector<int> near;
  const double r2 = radius_m * radius_m;
  using Iterator = std::vector<int>::const_iterator;
  auto look = [&](Iterator from, Iterator to) {
    for (auto it = from; it != to; ++it) {
      const int c = *it;
      const double x = window.x0_m + (c % window.nx + 0.5) * dx_m - point.x;
      const double y = window.y0_m + (c / window.nx + 0.5) * dx_m - point.y;
      const double d = x * x + y * y;
      if (d < best_d) best_d = d, best = c;
      if (d <= r2) near.push_back(c);
    }
  };
  const double row = std::floor((point.y - window.y0_m) / dx_m);
  const double column = std::floor((point.x - window.x0_m) / dx_m);
  const double reach = std::ceil(radius_m / dx_m) + 2;
  if (std::abs(row) < 1e9 && std::abs(column) < 1e9 && reach < 1e9) {
    const long j0 = std::max(0L, static_cast<long>(row - reach));
    const long j1 = std::min<long>(window.ny - 1, static_cast<long>(row + reach));
    const long i0 = std::max(0L, static_cast<long>(column - reach));
    const long i1 = std::min<long>(window.nx - 1, static_cast<long>(column + reach));
    // Row by row: the fluid cells are in index order, so a row's part of the box is a slice.
    for (long j = j0; j <= j1 && i0 <= i1; ++j) {
      const auto from = std::lower_bound(fluid_cells.begin(), fluid_cells.end(), static_cast<int>(j * window.nx + i0));
      look(from, std::lower_bound(from, fluid_cells.end(), static_cast<int>(j * window.nx + i1 + 1)));
    }
    // A cell outside the box is more than (reach + 1/2) dx from the point in x or in y, and the
    // radius lies inside the box. With nothing nearer than (reach - 1/2) dx found, look everywhere.
    const double clear = (reach - 0.5) * dx_m;
    const bool whole_window = j0 == 0 && i0 == 0 && j1 == window.ny - 1 && i1 == window.nx - 1;
    if (!whole_window && !(best_d < clear * clear)) best = -1, best_d = INFINITY, near.clear();
  }
  if (best < 0) look(fluid_cells.begin(), fluid_cells.end());
  if (best < 0) return {};
  std::vector<int> cells{best};
  for (int c : near)
    if (c != best) cells.push_back(c);
  return cells;
}

}  // namespace hydrofrac::fluid
