// Enclosed area, its rate, and conservative nodal forces of a wall mesh, against hand
// computations for a rectangle.
#include "hydrofrac/messages/wall_geometry.hpp"

#include <gtest/gtest.h>

#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::protocol {
namespace {

// Rectangle [0, a] x [-h/2, h/2], counter-clockwise, walls moving apart at +-v.
WallMesh rectangle(double a, double h, double v) {
  WallMesh m;
  m.nodes = {{0, 0, -h / 2, 0, -v}, {1, a, -h / 2, 0, -v}, {2, a, h / 2, 0, v}, {3, 0, h / 2, 0, v}};
  m.segments = {{0, 1, 0, 0}, {1, 2, kNoElement, 0}, {2, 3, 0, 1}, {3, 0, kNoElement, 0}};
  return m;
}

TEST(WallGeometry, AreaOfACounterClockwiseRectangle) { EXPECT_DOUBLE_EQ(enclosed_area(rectangle(2.0, 0.1, 0)), 0.2); }

TEST(WallGeometry, AreaRateIsLengthTimesOpeningRate) {
  // d(a h)/dt = a * 2v
  EXPECT_DOUBLE_EQ(area_rate(rectangle(2.0, 0.1, 0.5)), 2.0);
}

TEST(WallGeometry, NodalForcesSumToPressureTimesWallLengthPerWall) {
  const double p = 3.0e5, a = 2.0;
  const WallMesh m = rectangle(a, 0.1, 0);
  const WallLoads loads = uniform_pressure_loads(m, p);
  ASSERT_EQ(loads.segments.size(), 4u);
  // Bottom nodes (0, 1) get the bottom wall's -y push, half of each end cap's x push.
  EXPECT_NEAR(loads.nodal_forces[0].fy + loads.nodal_forces[1].fy, -p * a, 1e-9 * p * a);
  EXPECT_NEAR(loads.nodal_forces[2].fy + loads.nodal_forces[3].fy, p * a, 1e-9 * p * a);
  double fx = 0, fy = 0;
  for (const auto& f : loads.nodal_forces) fx += f.fx, fy += f.fy;
  EXPECT_NEAR(fx, 0.0, 1e-9 * p);  // closed wall: the pressure forces balance
  EXPECT_NEAR(fy, 0.0, 1e-9 * p);
}

TEST(WallGeometry, UnknownNodeInASegmentIsAnError) {
  WallMesh m = rectangle(1, 1, 0);
  m.segments.push_back({3, 77, 0, 0});
  EXPECT_THROW(enclosed_area(m), ProtocolError);
}

TEST(WallGeometry, DuplicateNodeIdIsAnError) {
  WallMesh m = rectangle(1, 1, 0);
  m.nodes[1].id = 0;
  EXPECT_THROW(index_nodes(m), ProtocolError);
}

}  // namespace
}  // namespace hydrofrac::protocol
