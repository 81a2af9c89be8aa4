#pragma once
// A graded tensor grid whose columns thin out away from its fine rows (scene key
// solid.mesh.generator = "thinned").
//
// The structured generator's graded grid carries every fine column across the whole height of
// the domain: kgd_verification's 241 columns of 1 mm continue to y = +-2 m in cells 300 mm
// tall, and 87 % of its nodes lie outside the fine box, where they buy nothing but cost every
// DR sub-step and every factorisation. Here each grid line y_j above the fine rows keeps only
// part of the x-lines of the line below it: walking along the line below, an x-line is dropped
// where the cell it would leave, merged with its neighbour, is no wider than width_over_height
// times the height of the row between the two lines — so a thinned row's cells are between
// width_over_height / 2 and width_over_height times as wide as tall — and never two in a row,
// so that a merged cell holds at most one dropped node on its fine side. Such a cell is split into three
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
// keep every x-line; xs[centre_line] is the centre. width_over_height 0.5 (the scene's default,
// solid.mesh.thinning): kgd_verification's solid alone opens as on the structured grid to 0.03
// points of its 0.9 % mesh error with 51 % of its nodes, where 1.0 (41 % of the nodes) costs
// 0.12 points (docs/solid.md). Throws std::invalid_argument on bad coordinates, rows, centre or
// ratio.
Mesh thinned_grid(const std::vector<double>& xs, const std::vector<double>& ys, int fine_row_begin, int fine_row_end,
                  int centre_line, double width_over_height = 0.5);

// The index of the coordinate nearest `at` (a fine box's edge or centre on graded_coordinates'
// lines, which hold them to round-off). coordinates must not be empty.
int nearest_line(const std::vector<double>& coordinates, double at);

}  // namespace hydrofrac::solid
