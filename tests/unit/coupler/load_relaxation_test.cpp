// Under-relaxation of the solid's loads: first values pass through, later ones move omega of
// the way, values follow (interface element, side) when the wall mesh is renumbered, newly
// wetted and re-wetted segments start at the fluid's value, nodal forces match the pressures.
#include "hydrofrac/coupler/load_relaxation.hpp"

#include <gtest/gtest.h>

#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::coupler {
namespace {

// Two interface elements (3 and 5), each with two faces, along y = 0: segments of length 1.
protocol::WallMesh walls(bool reversed) {
  protocol::WallMesh m;
  m.nodes = {{1, 0, 0, 0, 0}, {2, 1, 0, 0, 0}, {3, 2, 0, 0, 0}};
  std::vector<protocol::WallSegment> s = {{2, 1, 3, 0}, {1, 2, 3, 1}, {3, 2, 5, 0}, {2, 3, 5, 1}};
  if (reversed) std::reverse(s.begin(), s.end());
  m.segments = s;
  return m;
}

protocol::WallLoads loads(std::vector<double> p, std::vector<bool> wet) {
  protocol::WallLoads l;
  for (std::size_t i = 0; i < p.size(); ++i) l.segments.push_back({p[i], 0.0, static_cast<bool>(wet[i])});
  return l;
}

TEST(LoadRelaxation, MovesOmegaOfTheWayFromTheLastRelaxedValue) {
  LoadRelaxation r(0.25);
  const auto w = walls(false);
  auto out = r.apply(w, loads({100, 100, 200, 200}, {1, 1, 1, 1}));
  EXPECT_EQ(out.segments[0].pressure_pa, 100.0) << "first values pass through";
  out = r.apply(w, loads({500, 500, 200, 200}, {1, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(out.segments[0].pressure_pa, 100 + 0.25 * 400);
  EXPECT_DOUBLE_EQ(out.segments[2].pressure_pa, 200.0);
  out = r.apply(w, loads({500, 500, 200, 200}, {1, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(out.segments[0].pressure_pa, 200 + 0.25 * 300) << "converges geometrically to the fluid's value";
}

TEST(LoadRelaxation, FollowsInterfaceElementsWhenTheWallMeshIsRenumbered) {
  LoadRelaxation r(0.5);
  r.apply(walls(false), loads({100, 100, 300, 300}, {1, 1, 1, 1}));
  // The next wall mesh lists the same faces in the opposite order (as after an insertion).
  const auto out = r.apply(walls(true), loads({300, 300, 100, 100}, {1, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(out.segments[0].pressure_pa, 300.0) << "element 5 stays at 300";
  EXPECT_DOUBLE_EQ(out.segments[3].pressure_pa, 100.0) << "element 3 stays at 100";
}

TEST(LoadRelaxation, NewlyAndReWettedSegmentsStartAtTheFluidValueAndDrySegmentsCarryNothing) {
  LoadRelaxation r(0.1);
  const auto w = walls(false);
  r.apply(w, loads({100, 100, 0, 0}, {1, 1, 0, 0}));
  auto out = r.apply(w, loads({100, 100, 400, 400}, {1, 1, 1, 1}));
  EXPECT_EQ(out.segments[2].pressure_pa, 400.0) << "newly wetted";
  out = r.apply(w, loads({100, 100, 0, 0}, {1, 1, 0, 0}));
  EXPECT_FALSE(out.segments[2].wetted);
  EXPECT_EQ(out.segments[2].pressure_pa, 0.0);
  out = r.apply(w, loads({100, 100, 900, 900}, {1, 1, 1, 1}));
  EXPECT_EQ(out.segments[2].pressure_pa, 900.0) << "re-wetted: no memory of the old value";
}

TEST(LoadRelaxation, NodalForcesAreThoseOfTheRelaxedPressures) {
  LoadRelaxation r(0.5);
  const auto w = walls(false);
  r.apply(w, loads({0, 0, 0, 0}, {1, 1, 1, 1}));
  const auto out = r.apply(w, loads({200, 200, 200, 200}, {1, 1, 1, 1}));
  const auto expected = protocol::uniform_pressure_loads(w, 100.0);
  ASSERT_EQ(out.nodal_forces.size(), expected.nodal_forces.size());
  for (std::size_t i = 0; i < out.nodal_forces.size(); ++i) {
    EXPECT_NEAR(out.nodal_forces[i].fx, expected.nodal_forces[i].fx, 1e-12);
    EXPECT_NEAR(out.nodal_forces[i].fy, expected.nodal_forces[i].fy, 1e-12);
  }
}

TEST(LoadRelaxation, LoadsForAnotherWallMeshAreRefused) {
  LoadRelaxation r(0.5);
  EXPECT_THROW(r.apply(walls(false), loads({1, 1}, {1, 1})), std::runtime_error);
}

}  // namespace
}  // namespace hydrofrac::coupler
