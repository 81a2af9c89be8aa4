#include "hydrofrac/solid/thinned_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hydrofrac::solid {
namespace {

// The x-lines a grid line keeps, given the (finer) line next to it and the widest cell the row
// between them may have. Walking outwards from the centre line (always kept, so that a mesh
// symmetric about it stays so): an x-line goes where the cell it would leave — its two
// neighbours' span — is no wider than that, never two in a row, never the outermost.
std::vector<int> thin(const std::vector<int>& fine, const std::vector<double>& xs, double max_width, int centre) {
  const std::size_t c = std::lower_bound(fine.begin(), fine.end(), centre) - fine.begin();
  auto walk = [&](auto begin, auto end) {  // from the centre outwards, the centre included
    std::vector<int> side{*begin};
    for (auto it = begin + 1; it != end; ++it) {
      const bool droppable = it + 1 != end && side.back() == *(it - 1);
      if (droppable && std::abs(xs[*(it + 1)] - xs[*(it - 1)]) <= max_width) continue;
      side.push_back(*it);
    }
    return side;
  };
  std::vector<int> left = walk(fine.rbegin() + static_cast<long>(fine.size() - 1 - c), fine.rend());
  const std::vector<int> right = walk(fine.begin() + static_cast<long>(c), fine.end());
  std::reverse(left.begin(), left.end());
  left.insert(left.end(), right.begin() + 1, right.end());
  return left;
}

}  // namespace

int nearest_line(const std::vector<double>& coordinates, double at) {
  const auto it = std::min_element(coordinates.begin(), coordinates.end(),
                                   [at](double a, double b) { return std::abs(a - at) < std::abs(b - at); });
  return static_cast<int>(it - coordinates.begin());
}

Mesh thinned_grid(const std::vector<double>& xs, const std::vector<double>& ys, int fine_row_begin, int fine_row_end,
                  int centre_line, double width_over_height) {
  check_grid_coordinates(xs, ys, "thinned grid");
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1;
  if (!(0 <= fine_row_begin && fine_row_begin < fine_row_end && fine_row_end <= ny))
    throw std::invalid_argument("thinned grid: the fine rows " + std::to_string(fine_row_begin) + " .. " +
                                std::to_string(fine_row_end) + " must lie within the " + std::to_string(ny) + " rows");
  if (!(width_over_height > 0))
    throw std::invalid_argument("thinned grid: the widest merged cell over its row's height must be positive, got " +
                                std::to_string(width_over_height));
  if (centre_line < 0 || centre_line > nx)
    throw std::invalid_argument("thinned grid: the centre x-line " + std::to_string(centre_line) + " is not one of the " +
                                std::to_string(nx + 1));

  // kept[j]: the x-line indices on grid line j, ascending. Every row is bounded by a line and a
  // thinner (or equal) one: above the fine rows the upper line is the thinner, below the lower.
  std::vector<std::vector<int>> kept(ny + 1);
  for (int j = fine_row_begin; j <= fine_row_end; ++j)
    for (int i = 0; i <= nx; ++i) kept[j].push_back(i);
  for (int j = fine_row_end + 1; j <= ny; ++j) kept[j] = thin(kept[j - 1], xs, width_over_height * (ys[j] - ys[j - 1]), centre_line);
  for (int j = fine_row_begin - 1; j >= 0; --j) kept[j] = thin(kept[j + 1], xs, width_over_height * (ys[j + 1] - ys[j]), centre_line);

  Mesh m;
  std::vector<std::vector<int>> id(ny + 1, std::vector<int>(nx + 1, -1));
  for (int j = 0; j <= ny; ++j)
    for (int i : kept[j]) id[j][i] = static_cast<int>(m.nodes.size()), m.nodes.emplace_back(xs[i], ys[j]);

  for (int r = 0; r < ny; ++r) {
    const bool top_coarse = r >= fine_row_end;  // rows below the fine ones have the coarse line at the bottom
    const std::vector<int>& coarse = top_coarse ? kept[r + 1] : kept[r];
    const std::vector<int>& fine = top_coarse ? kept[r] : kept[r + 1];
    std::size_t f = 0;  // position in `fine` of the coarse interval's left end
    for (std::size_t k = 0; k + 1 < coarse.size(); ++k) {
      const int c0 = coarse[k], c1 = coarse[k + 1];
      while (fine[f] != c0) ++f;
      const int b0 = id[r][c0], b1 = id[r][c1], t0 = id[r + 1][c0], t1 = id[r + 1][c1];
      if (fine[f + 1] == c1) {
        // A plain cell: one grid interval takes the structured grid's alternating diagonals; a
        // merged one the diagonal that mirrors across the centre line (the structured pattern
        // does so too where the columns beside the centre pair up, as on a symmetric grid).
        const bool rising = c1 - c0 == 1 ? (c0 + r) % 2 == 0 : c0 >= centre_line;
        if (rising) {
          m.triangles.push_back({b0, b1, t1});
          m.triangles.push_back({b0, t1, t0});
        } else {
          m.triangles.push_back({b0, b1, t0});
          m.triangles.push_back({b1, t1, t0});
        }
      } else if (top_coarse) {  // 2:1 transition, the middle node on the bottom line
        const int mid = id[r][fine[f + 1]];
        m.triangles.push_back({b0, mid, t0});
        m.triangles.push_back({mid, t1, t0});
        m.triangles.push_back({mid, b1, t1});
      } else {  // the middle node on the top line
        const int mid = id[r + 1][fine[f + 1]];
        m.triangles.push_back({b0, b1, mid});
        m.triangles.push_back({b0, mid, t0});
        m.triangles.push_back({b1, t1, mid});
      }
    }
  }
  m.material.assign(m.triangles.size(), 0);
  return m;
}

}  // namespace hydrofrac::solid
