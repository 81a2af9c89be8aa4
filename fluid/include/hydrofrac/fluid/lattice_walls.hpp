#pragma once
// Puts the rasterised walls of each coupling window onto the lattice (DESIGN §6): the solid
// fractions and wall velocities of the cells the fluid region covers, every other cell wall.
// Only the cells covered at the last update or now are touched, and the lattice refreshes only
// those whose solid fraction changed, so a window's geometry update costs what the crack
// covers, not the window's area.
//
// A dynamic-relaxation solid moves in pseudo-time: right after an insertion its crack faces
// snap open at speeds of the solid's waves, far above the LB sound speed. The lattice takes the
// geometry exactly (solid fractions, mass-keeping fills) but the wall velocity it imposes is
// capped at a speed the caller chooses (fluid.max_wall_mach times c_s).
#include <cstddef>
#include <vector>

#include "hydrofrac/fluid/lattice.hpp"
#include "hydrofrac/fluid/wall_rasterizer.hpp"

namespace hydrofrac::fluid {

class LatticeWalls {
 public:
  explicit LatticeWalls(double max_wall_speed_lb) : max_wall_speed_lb_(max_wall_speed_lb) {}

  // Applies `geometry` to `lattice` (whose cells outside covered() must be wall) and refreshes
  // it. Returns how many cells had their wall velocity capped.
  std::size_t apply(const Rasterized& geometry, Lattice& lattice);

  // The cells covered at the last update, ascending (kept with checkpoints).
  const std::vector<int>& covered() const { return covered_; }
  void set_covered(std::vector<int> cells) { covered_ = std::move(cells); }

 private:
  double max_wall_speed_lb_;
  std::vector<int> covered_;
  std::vector<int> covered_next_, changed_;  // scratch, kept for its storage
};

}  // namespace hydrofrac::fluid
