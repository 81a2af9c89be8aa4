#pragma once
// A graded tensor grid whose columns thin out away from its fine rows (scene key
// solid.mesh.generator = "thinned").
//
// The structured generator's graded grid carries every fine column across the whole height of
// the domain: kgd_verification's 241 columns of 1 mm continue to y = +-2 m in cells 300 mm
// tall, and 87 % of its nodes lie outside the fine box, where they buy nothing but cost every
// DR sub-step and every factorisation. Here each grid line y_j above the fine rows keeps only
// part of the x-lines of the line below it: walking along the line below, an x-line is dropped
// where the cell it would leave, merged with its neighbour, is no wider than the row between
// the two lines is tall — so cells stay within about 2:1 — and never two in a row, so that a
// merged cell holds at most one dropped node on its fine side. Such a cell is split into three
// triangles (the 2:1 transition); the others as the structured grid (alternating diagonals).
// Below the fine rows the same, mirrored. The fine rows, and every row where nothing thins, are
// the structured grid's exactly; the outermost x-lines and the centre line (the fine box's
// middle, from which the thinning walks outwards both ways) are always kept, so that a grid
// symmetric about the centre line gives a symmetric mesh: a symmetric crack (a KGD) then
// breaks the same facets at both tips in the same window, as on the structured grid.
//
// Not thinned: the rows beside the fine box (columns wider than the rows are tall stay so, as
// in the structured grid).
#include <vector>

#include "hydrofrac/solid/mesh.hpp"

namespace hydrofrac::solid {

// xs, ys increasing; rows fine_row_begin .. fine_row_end - 1 (between ys[j] and ys[j + 1])
// keep every x-line; xs[centre_line] is the centre. Throws std::invalid_argument on bad
// coordinates, rows or centre.
Mesh thinned_grid(const std::vector<double>& xs, const std::vector<double>& ys, int fine_row_begin, int fine_row_end,
                  int centre_line);

}  // namespace hydrofrac::solid
