#include "hydrofrac/fluid/lattice_walls.hpp"

#include <cmath>

namespace hydrofrac::fluid {

std::size_t LatticeWalls::apply(const Rasterized& geometry, Lattice& lattice) {
  // One walk over the cells covered last time and now (both ascending): each cell of either is
  // written once — wall where it is no longer covered — and listed where its solid fraction
  // changed (the lattice needs those; a new wall velocity alone needs no refresh). The cells lie
  // scattered over the window's arrays (a crack across the rows): one pass, not three.
  std::size_t capped = 0;
  covered_next_.clear();
  covered_next_.reserve(geometry.cells.size());
  changed_.clear();
  const double cap2 = max_wall_speed_lb_ * max_wall_speed_lb_;
  const std::size_t old_count = covered_.size(), new_count = geometry.cells.size();
  for (std::size_t i = 0, j = 0; i < old_count || j < new_count;) {
    const bool from_old = j == new_count || (i < old_count && covered_[i] < geometry.cells[j].cell);
    const int c = from_old ? covered_[i] : geometry.cells[j].cell;
    const double before = i < old_count && covered_[i] == c ? lattice.solid_fraction[covered_[i++]] : 1.0;
    if (j < new_count && geometry.cells[j].cell == c) {
      const CellGeometry& g = geometry.cells[j++];
      double ux = g.wall_ux_lb, uy = g.wall_uy_lb;
      // The square first, with room for its round-off: hypot (exact, slow) only near the cap.
      if (ux * ux + uy * uy > (1 - 1e-12) * cap2) {
        const double speed = std::hypot(ux, uy);
        if (speed > max_wall_speed_lb_) {
          ux *= max_wall_speed_lb_ / speed;
          uy *= max_wall_speed_lb_ / speed;
          ++capped;
        }
      }
      lattice.solid_fraction[c] = g.solid_fraction;
      lattice.wall_ux_lb[c] = ux;
      lattice.wall_uy_lb[c] = uy;
      covered_next_.push_back(c);
    } else {
      lattice.solid_fraction[c] = 1.0;
      lattice.wall_ux_lb[c] = lattice.wall_uy_lb[c] = 0.0;
    }
    if (lattice.solid_fraction[c] != before) changed_.push_back(c);
  }
  covered_.swap(covered_next_);
  lattice.refresh_geometry(changed_);
  return capped;
}

}  // namespace hydrofrac::fluid
