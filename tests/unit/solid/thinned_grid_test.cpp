// The thinned graded grid (thinned_grid.hpp): conforming, covering the rectangle, the fine rows
// the structured grid's own, far less elongated cells where it thins, far fewer nodes, mirror
// symmetric.
#include "hydrofrac/solid/thinned_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace hydrofrac::solid {
namespace {

struct Grid {
  std::vector<double> xs, ys;
  int fine_begin = 0, fine_end = 0, centre = 0;
};

// kgd_verification's grid, smaller: a 2 m square, 1 mm rows in |y| < 4 mm over |x| < 60 mm.
Grid kgd_like_grid() {
  Grid g;
  g.xs = graded_coordinates(-1, 1, -0.06, 0.06, 0.001, 1.2);
  g.ys = graded_coordinates(-1, 1, -0.004, 0.004, 0.001, 1.2);
  g.fine_begin = nearest_line(g.ys, -0.004), g.fine_end = nearest_line(g.ys, 0.004), g.centre = nearest_line(g.xs, 0.0);
  return g;
}

TEST(ThinnedGrid, ConformsAndCoversTheRectangleWithCounterClockwiseTriangles) {
  const Grid g = kgd_like_grid();
  const Mesh m = thinned_grid(g.xs, g.ys, g.fine_begin, g.fine_end, g.centre);
  m.validate();  // no inverted or degenerate triangle
  double area = 0;
  std::map<std::pair<int, int>, int> edges;
  for (int t = 0; t < m.triangle_count(); ++t) {
    area += m.signed_area(t);
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  EXPECT_NEAR(area, 4.0, 1e-12);
  // Conforming: an edge with one triangle lies on the rectangle's boundary (a hanging node
  // would leave two such edges inside), none has more than two.
  int boundary = 0;
  for (const auto& [e, n] : edges) {
    ASSERT_LE(n, 2);
    if (n == 2) continue;
    ++boundary;
    const Vec2 &a = m.nodes[e.first], &b = m.nodes[e.second];
    const bool on_edge = (a.x() == b.x() && std::abs(std::abs(a.x()) - 1) < 1e-12) ||
                         (a.y() == b.y() && std::abs(std::abs(a.y()) - 1) < 1e-12);
    EXPECT_TRUE(on_edge) << "inner edge with one triangle: (" << a.transpose() << ") - (" << b.transpose() << ")";
  }
  // Euler's formula for a disc: V - E + F = 1.
  EXPECT_EQ(m.node_count() - static_cast<int>(edges.size()) + m.triangle_count(), 1);
  EXPECT_GT(boundary, 0);
}

TEST(ThinnedGrid, KeepsTheStructuredGridsFineRowsAndNeedsAFractionOfItsNodes) {
  const Grid g = kgd_like_grid();
  const Mesh thin = thinned_grid(g.xs, g.ys, g.fine_begin, g.fine_end, g.centre), full = structured_grid(g.xs, g.ys);
  auto in_band = [&](const Mesh& m, int t) {
    const double y = (m.nodes[m.triangles[t][0]].y() + m.nodes[m.triangles[t][1]].y() + m.nodes[m.triangles[t][2]].y()) / 3;
    return y > g.ys[g.fine_begin] && y < g.ys[g.fine_end];
  };
  std::vector<std::array<double, 6>> a, b;
  for (const auto* m : {&thin, &full})
    for (int t = 0; t < m->triangle_count(); ++t)
      if (in_band(*m, t)) {
        std::array<double, 6> c;
        for (int k = 0; k < 3; ++k) c[2 * k] = m->nodes[m->triangles[t][k]].x(), c[2 * k + 1] = m->nodes[m->triangles[t][k]].y();
        (m == &thin ? a : b).push_back(c);
      }
  EXPECT_EQ(a, b);  // the same triangles, in the same order and node order
  // Measured 59 % of the nodes on this grid (51 % on kgd_verification's 4 m square, 41 % with
  // thinning = 1): the bound says that most of the far field's columns went.
  EXPECT_LT(thin.node_count(), 0.65 * full.node_count()) << thin.node_count() << " of " << full.node_count();
}

TEST(ThinnedGrid, ThinnedCellsOverTheFineBoxAreFarLessElongatedThanTheStructuredGrids) {
  // Over the fine box's columns the structured grid's cells reach 1 mm x 300 mm. Thinned, a
  // row's cells are 1/4 to 1/2 as wide as tall, save a narrow cell that cannot merge with a
  // wider neighbour for a row or two (measured: worst longest edge over smallest altitude 7.0,
  // against the structured grid's 178 in the same columns).
  const Grid g = kgd_like_grid();
  auto worst_over_box = [](const Mesh& m) {
    double worst = 0;
    for (int t = 0; t < m.triangle_count(); ++t) {
      double longest = 0;
      Vec2 c(0, 0);
      for (int k = 0; k < 3; ++k) {
        longest = std::max(longest, (m.nodes[m.triangles[t][(k + 1) % 3]] - m.nodes[m.triangles[t][k]]).norm());
        c += m.nodes[m.triangles[t][k]] / 3;
      }
      if (std::abs(c.x()) < 0.06) worst = std::max(worst, longest / m.min_altitude(t));
    }
    return worst;
  };
  const double thin = worst_over_box(thinned_grid(g.xs, g.ys, g.fine_begin, g.fine_end, g.centre));
  const double full = worst_over_box(structured_grid(g.xs, g.ys));
  EXPECT_LT(thin, 8.0);
  EXPECT_LT(thin, full / 20) << thin << " against " << full;
}

TEST(ThinnedGrid, AGridSymmetricAboutItsCentreLineGivesAMirrorSymmetricMesh) {
  // A KGD's two tips must see the same mesh: thinned from one side, they broke their facets in
  // different windows and the Newton solid stalled where one tip was critical and the other not.
  const Grid g = kgd_like_grid();
  ASSERT_NEAR(g.xs[g.centre], 0.0, 1e-15);
  const Mesh m = thinned_grid(g.xs, g.ys, g.fine_begin, g.fine_end, g.centre);
  std::vector<std::array<double, 6>> tris, mirrored;
  // graded_coordinates mirrors its coordinates to round-off: compare them on a 1e-9 m grid.
  auto sorted = [](std::array<std::pair<double, double>, 3> p) {
    for (auto& [x, y] : p) x = std::round(x * 1e9), y = std::round(y * 1e9);
    std::sort(p.begin(), p.end());
    return std::array<double, 6>{p[0].first, p[0].second, p[1].first, p[1].second, p[2].first, p[2].second};
  };
  for (int t = 0; t < m.triangle_count(); ++t) {
    std::array<std::pair<double, double>, 3> p, q;
    for (int k = 0; k < 3; ++k) {
      const Vec2& n = m.nodes[m.triangles[t][k]];
      p[k] = {n.x(), n.y()}, q[k] = {-n.x(), n.y()};
    }
    tris.push_back(sorted(p)), mirrored.push_back(sorted(q));
  }
  std::sort(tris.begin(), tris.end()), std::sort(mirrored.begin(), mirrored.end());
  EXPECT_EQ(tris, mirrored);
}

TEST(ThinnedGrid, RefusesFineRowsOrACentreOutsideTheGridANonPositiveRatioAndDecreasingCoordinates) {
  const Grid g = kgd_like_grid();
  EXPECT_THROW(thinned_grid(g.xs, g.ys, 5, 5, g.centre), std::invalid_argument);
  EXPECT_THROW(thinned_grid(g.xs, g.ys, 0, static_cast<int>(g.ys.size()), g.centre), std::invalid_argument);
  EXPECT_THROW(thinned_grid(g.xs, g.ys, g.fine_begin, g.fine_end, static_cast<int>(g.xs.size())), std::invalid_argument);
  EXPECT_THROW(thinned_grid(g.xs, g.ys, g.fine_begin, g.fine_end, g.centre, 0.0), std::invalid_argument);
  EXPECT_THROW(thinned_grid({0, 1, 0.5}, {0, 1}, 0, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace hydrofrac::solid
