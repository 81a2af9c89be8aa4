#pragma once
// Where a rate injection enters the lattice: the fluid cell nearest to the injection point, then
// every other fluid cell within fluid.injection_radius_m — a rate spread over a few cells keeps
// the Mach number at the source down (one cell must pass Q through a single cell face on each
// side). Chosen every window, as the walls move.
#include <vector>

#include "hydrofrac/fluid/wall_rasterizer.hpp"
#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::fluid {

// `fluid_cells` ascending (the lattice's active cells). The nearest first (the first in index
// order of equally near ones), then the others within `radius_m` in index order; empty when
// there is no fluid cell. The cost is that of the cells near the point, not of the crack: the
// box of the radius and two cells more is searched first, row by row, and the whole list only
// when nothing in the box is nearer than every cell outside it.
std::vector<int> injection_cells(const std::vector<int>& fluid_cells, const Window& window, double dx_m,
                                 const protocol::Point& point, double radius_m);

}  // namespace hydrofrac::fluid
