#pragma once
// A T3 triangle mesh: node coordinates, counter-clockwise triangles and a material index per
// triangle. Input meshes are checked: an inverted or degenerate triangle is an error naming
// its id. Node duplication (topology.hpp) appends nodes; triangles keep their ids for good.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace hydrofrac::solid {

using Vec2 = Eigen::Vector2d;
using Triangle = std::array<int, 3>;

struct Mesh {
  std::vector<Vec2> nodes;           // m
  std::vector<Triangle> triangles;   // node ids, counter-clockwise
  std::vector<int> material;         // per triangle, index into the scene's materials

  int node_count() const { return static_cast<int>(nodes.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
  double signed_area(int triangle) const;
  // Smallest altitude of one triangle, for stable steps.
  double min_altitude(int triangle) const;

  // Throws std::invalid_argument naming the first triangle that is inverted (clockwise),
  // degenerate (area below 1e-12 of its squared longest edge), references a missing node, or
  // has no material.
  void validate() const;
};

// A structured mesh of [x0, x0 + width] x [y0, y0 + height] with nx x ny cells, each split into
// two triangles along alternating diagonals (a "union jack" pattern, so that no direction is
// preferred on average). Horizontal and vertical grid lines are mesh edges, so a crack along
// y = y0 + k height / ny is representable.
Mesh structured_rectangle(double x0, double y0, double width, double height, int nx, int ny);

// The same pattern on a tensor grid with the given (increasing) coordinates.
Mesh structured_grid(const std::vector<double>& xs, const std::vector<double>& ys);

// Throws std::invalid_argument, naming `grid`, unless xs and ys each hold at least two strictly
// increasing coordinates (the tensor grids' common precondition).
void check_grid_coordinates(const std::vector<double>& xs, const std::vector<double>& ys, const std::string& grid);

// Coordinates from lo to hi with spacing h inside [fine_lo, fine_hi], growing by `growth` per
// cell outside it (a graded grid: fine where the crack is, coarse far away). Includes 0 when
// fine_lo < 0 < fine_hi and (fine_hi - fine_lo) / h is an integer multiple of 2.
std::vector<double> graded_coordinates(double lo, double hi, double fine_lo, double fine_hi, double h, double growth);

}  // namespace hydrofrac::solid
