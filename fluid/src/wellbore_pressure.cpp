#include "hydrofrac/fluid/wellbore_pressure.hpp"

#include <algorithm>

#include "hydrofrac/fluid/d2q9.hpp"

namespace hydrofrac::fluid {

std::vector<int> cells_around_sources(const Lattice& lattice, const std::vector<int>& sources) {
  // A few cells (fluid.injection_radius_m): a look through the list, not a window-sized mask
  // (this runs every window).
  auto is_source = [&](int c) { return std::find(sources.begin(), sources.end(), c) != sources.end(); };
  std::vector<int> around;
  for (int c : sources) {
    const int x = c % lattice.nx(), y = c / lattice.nx();
    for (int q = 1; q < d2q9::Q; ++q) {
      const int xn = x + d2q9::cx[q], yn = y + d2q9::cy[q];
      if (xn < 0 || yn < 0 || xn >= lattice.nx() || yn >= lattice.ny()) continue;
      const int n = lattice.index(xn, yn);
      if (lattice.solid_fraction[n] <= 0 && !is_source(n)) around.push_back(n);
    }
  }
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  return around;
}

namespace {
double mean_pressure(const Lattice& lattice, const std::vector<int>& cells) {
  if (cells.empty()) return 0.0;
  double sum = 0;
  for (int c : cells) sum += lattice.pressure(c);
  return sum / static_cast<double>(cells.size());
}
}  // namespace

double wellbore_pressure_lb(const Lattice& lattice, const std::vector<int>& sources) {
  const std::vector<int> around = cells_around_sources(lattice, sources);
  return mean_pressure(lattice, around.empty() ? sources : around);
}

double source_cells_pressure_lb(const Lattice& lattice, const std::vector<int>& sources) {
  return mean_pressure(lattice, sources);
}

}  // namespace hydrofrac::fluid
