#include "hydrofrac/fluid/lattice_walls.hpp"

#include <cmath>

namespace hydrofrac::fluid {

std::size_t LatticeWalls::apply(const Rasterized& geometry, Lattice& lattice) {
  std::vector<double> was;  // the solid fractions of the cells covered last time
  was.reserve(covered_.size());
  for (int c : covered_) {
    was.push_back(lattice.solid_fraction[c]);
    lattice.solid_fraction[c] = 1.0;
    lattice.wall_ux_lb[c] = lattice.wall_uy_lb[c] = 0.0;
  }
  std::size_t capped = 0;
  std::vector<int> covered;
  covered.reserve(geometry.cells.size());
  for (const CellGeometry& g : geometry.cells) {
    double ux = g.wall_ux_lb, uy = g.wall_uy_lb;
    // The square first, with room for its round-off: hypot (exact, slow) only near the cap.
    const double cap2 = max_wall_speed_lb_ * max_wall_speed_lb_;
    if (ux * ux + uy * uy > (1 - 1e-12) * cap2 && std::hypot(ux, uy) > max_wall_speed_lb_) {
      const double speed = std::hypot(ux, uy);
      ux *= max_wall_speed_lb_ / speed;
      uy *= max_wall_speed_lb_ / speed;
      ++capped;
    }
    lattice.solid_fraction[g.cell] = g.solid_fraction;
    lattice.wall_ux_lb[g.cell] = ux;
    lattice.wall_uy_lb[g.cell] = uy;
    covered.push_back(g.cell);
  }
  // The lattice needs the cells whose solid fraction changed (a new wall velocity alone needs
  // no refresh): both lists are ascending, walk them together.
  std::vector<int> changed;
  changed.reserve(covered_.size() + covered.size());
  for (std::size_t i = 0, j = 0; i < covered_.size() || j < covered.size();) {
    const int c = j == covered.size() || (i < covered_.size() && covered_[i] < covered[j]) ? covered_[i] : covered[j];
    const double before = i < covered_.size() && covered_[i] == c ? was[i++] : 1.0;
    if (j < covered.size() && covered[j] == c) ++j;
    if (lattice.solid_fraction[c] != before) changed.push_back(c);
  }
  covered_ = std::move(covered);
  lattice.refresh_geometry(changed);
  return capped;
}

}  // namespace hydrofrac::fluid
