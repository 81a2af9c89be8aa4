// The opening-level span (crack_measures.hpp): on a crack whose opening is imposed, linear in
// x between facet ends, the points where it falls through a level are found exactly, on each
// side of the centre, and a level above the largest opening gives 0.
#include "hydrofrac/solid/crack_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

// A 1 m square of 0.1 m cells cut open along y = 0 from x = -0.3 to +0.4 (an off-centre crack,
// so that the two sides differ), its upper face lifted by opening(x): u_y on face 1 only.
struct OpenedCrack {
  std::unique_ptr<SolidModel> model;
  std::vector<int> interfaces;
};

OpenedCrack opened_crack(double (*opening)(double)) {  // opening(x) of the upper face's nodes
  OpenedCrack c;
  c.model = testing::make_model(structured_rectangle(-0.5, -0.5, 1.0, 1.0, 10, 10));
  SolidModel& m = *c.model;
  for (int i = 2; i < 9; ++i) {  // nodes on the row y = 0 are j = 5: 5 * 11 + i
    const int f = m.topology().find_facet(5 * 11 + i, 5 * 11 + i + 1);
    if (f < 0) throw std::logic_error("no facet on the crack line");
    c.interfaces.push_back(m.insert_open_crack(f));
  }
  m.u.setZero();
  for (int i : c.interfaces) {
    const InterfaceNodes n = m.interface_nodes(i);
    for (int k = 0; k < 2; ++k) {
      // The faces' normal runs from face 0 to face 1: lift face 1 by the opening along it.
      const Vec2 normal = m.interfaces()[i].geometry.normal;
      const double w = opening(m.mesh().nodes[n.face1[k]].x());
      m.u[2 * n.face1[k]] = w * normal.x();
      m.u[2 * n.face1[k] + 1] = w * normal.y();
    }
  }
  return c;
}

TEST(CrackMeasures, FindsWhereALinearOpeningFallsThroughTheLevelOnEachSide) {
  // Opening 1 mm at the centre falling linearly to 0 at the crack's ends (-0.3 and +0.4):
  // the level 0.25 mm is crossed at x = -0.225 and x = +0.3 (3/4 of the way to each end).
  OpenedCrack c = opened_crack([](double x) { return x < 0 ? 1e-3 * (1 + x / 0.3) : 1e-3 * (1 - x / 0.4); });
  const double span = opening_level_span(*c.model, c.interfaces, Vec2(0, 0), Vec2(1, 0), 0.25e-3);
  EXPECT_NEAR(span, 0.225 + 0.3, 1e-12);
  // From a centre at x = 0.1, along -x: the same two points.
  EXPECT_NEAR(opening_level_span(*c.model, c.interfaces, Vec2(0.1, 0), Vec2(-1, 0), 0.25e-3), 0.525, 1e-12);
}

TEST(CrackMeasures, TakesTheOutermostCrossingAndGivesZeroAboveTheLargestOpening) {
  // Facet-end openings [mm] at x = -0.3 .. 0.4 (the crack's ends are its tips, not split:
  // opening 0 there), with a dip at x = 0.2 below the level 0.3 mm and a rise after it.
  OpenedCrack c = opened_crack([](double x) {
    static const double mm[] = {0.0, 0.6, 0.6, 1.0, 0.6, 0.2, 0.6, 0.0};  // x = -0.3, -0.2, ..., 0.4
    return 1e-3 * mm[std::lround(10 * x) + 3];
  });
  // Right: the outermost crossing, 0.6 -> 0 over [0.3, 0.4] at 0.35 (not the dip's 0.15);
  // left: 0.6 -> 0 over [-0.2, -0.3] at 0.25.
  EXPECT_NEAR(opening_level_span(*c.model, c.interfaces, Vec2(0, 0), Vec2(1, 0), 0.3e-3), 0.35 + 0.25, 1e-12);
  // Level 0.7 mm: 1.0 -> 0.6 over the first facet on each side, at 0.075.
  EXPECT_NEAR(opening_level_span(*c.model, c.interfaces, Vec2(0, 0), Vec2(1, 0), 0.7e-3), 0.15, 1e-12);
  EXPECT_EQ(opening_level_span(*c.model, c.interfaces, Vec2(0, 0), Vec2(1, 0), 2e-3), 0.0);
}

}  // namespace
}  // namespace hydrofrac::solid
