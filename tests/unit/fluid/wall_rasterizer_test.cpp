// The rasteriser a fluid keeps from window to window (WallRasterizer) gives, call after call,
// exactly what a fresh one gives: its reused storage (the window's cell map, each element's
// overlaps) carries nothing from one wall mesh into the next — a crack that grows, shrinks,
// turns, branches, or is refused — and the same on one thread as on two (the elements are
// covered on the threads, gathered in element order).
#include "hydrofrac/fluid/wall_rasterizer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <omp.h>

#include "hydrofrac/fluid/fluid_participant.hpp"
#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::fluid {
namespace {

void expect_same(const Rasterized& a, const Rasterized& b, int call) {
  EXPECT_EQ(a.fluid_area_m2, b.fluid_area_m2) << "call " << call;
  EXPECT_EQ(a.lattice_area_m2, b.lattice_area_m2) << "call " << call;
  ASSERT_EQ(a.cells.size(), b.cells.size()) << "call " << call;
  for (std::size_t k = 0; k < a.cells.size(); ++k) {
    EXPECT_EQ(a.cells[k].cell, b.cells[k].cell) << "call " << call;
    EXPECT_EQ(a.cells[k].solid_fraction, b.cells[k].solid_fraction) << "call " << call;
    EXPECT_EQ(a.cells[k].wall_ux_lb, b.cells[k].wall_ux_lb) << "call " << call;
    EXPECT_EQ(a.cells[k].wall_uy_lb, b.cells[k].wall_uy_lb) << "call " << call;
  }
  ASSERT_EQ(a.elements.size(), b.elements.size()) << "call " << call;
  for (std::size_t e = 0; e < a.elements.size(); ++e) {
    EXPECT_EQ(a.elements[e].element, b.elements[e].element) << "call " << call;
    EXPECT_EQ(a.elements[e].segment[0], b.elements[e].segment[0]) << "call " << call;
    EXPECT_EQ(a.elements[e].segment[1], b.elements[e].segment[1]) << "call " << call;
    EXPECT_EQ(a.elements[e].area_m2, b.elements[e].area_m2) << "call " << call;
    EXPECT_EQ(a.elements[e].length_m, b.elements[e].length_m) << "call " << call;
    ASSERT_EQ(a.elements[e].overlaps.size(), b.elements[e].overlaps.size()) << "call " << call;
    for (std::size_t o = 0; o < a.elements[e].overlaps.size(); ++o) {
      EXPECT_EQ(a.elements[e].overlaps[o].cell, b.elements[e].overlaps[o].cell) << "call " << call;
      EXPECT_EQ(a.elements[e].overlaps[o].area_m2, b.elements[e].overlaps[o].area_m2) << "call " << call;
    }
  }
}

// Two slots crossing at their middles: a junction where elements of both cover the same cells.
protocol::WallMesh branching(double opening_m) {
  protocol::WallMesh a = PrescribedSlot{{-3e-4, 0.37e-5}, {3e-4, 0.37e-5}, opening_m, 1e-3, 12}.at(0);
  const protocol::WallMesh b = PrescribedSlot{{0.2e-5, -2e-4}, {0.2e-5, 2e-4}, 0.7 * opening_m, -1e-3, 8}.at(0);
  const std::uint32_t node_shift = 1000, element_shift = 100;
  for (protocol::WallNode n : b.nodes) n.id += node_shift, a.nodes.push_back(n);
  for (protocol::WallSegment s : b.segments) s.n1 += node_shift, s.n2 += node_shift, s.element += element_shift, a.segments.push_back(s);
  return a;
}

TEST(WallRasterizer, KeptAcrossWallMeshesGivesWhatAFreshOneGivesEachTime) {
  LatticeUnits u;
  u.dx_m = 1e-5;
  const Window window{-4e-4, -3e-4, 80, 60};
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  std::vector<protocol::WallMesh> meshes = {
      PrescribedSlot{{-2e-4, 0.37e-5}, {2e-4, 0.37e-5}, 2.3e-5, 1e-3, 16}.at(0),             // a straight crack
      PrescribedSlot{{-3e-4, 0.37e-5}, {3e-4, 0.37e-5}, 3.1e-5, 1e-3, 40}.at(0),             // longer, wider, threaded
      PrescribedSlot{{-1e-4, 0.37e-5}, {1e-4, 0.37e-5}, 1.1e-5, -1e-3, 4}.at(0),             // shorter, fewer elements
      PrescribedSlot{{-2e-4 * c30, -2e-4 * s30}, {2e-4 * c30, 2e-4 * s30}, 4.3e-5, 0, 10}.at(0),  // inclined
      branching(2.6e-5),                                                                     // a junction
      PrescribedSlot{{-2e-4, 0.37e-5}, {2e-4, 0.37e-5}, 2.3e-5, 1e-3, 16}.at(0),             // the first again
  };
  // A refused mesh between them: one element with two segments on side 0.
  protocol::WallMesh refused = meshes[0];
  refused.segments[1].side = refused.segments[0].side;
  refused.segments[1].element = refused.segments[0].element;
  WallRasterizer kept(window, u);
  int call = 0;
  for (const protocol::WallMesh& m : meshes) {
    expect_same(kept(m), rasterize(m, window, u), call);
    if (call++ == 2) {
      EXPECT_THROW(kept(refused), protocol::ProtocolError);
    }
  }
  EXPECT_GT(kept.geometry().cells.size(), 100u);
}

TEST(WallRasterizer, GivesTheSameOnOneThreadAsOnTwo) {
  LatticeUnits u;
  u.dx_m = 1e-5;
  const Window window{-4e-4, -3e-4, 80, 60};
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  // 64 elements at 30 degrees: covered on the threads (from 32 elements), cells shared by
  // neighbouring elements gathered from both.
  const protocol::WallMesh m = PrescribedSlot{{-3e-4 * c30, -3e-4 * s30}, {3e-4 * c30, 3e-4 * s30}, 3.7e-5, 1e-3, 64}.at(0);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Rasterized one = rasterize(m, window, u);
  omp_set_num_threads(2);
  const Rasterized two = rasterize(m, window, u);
  omp_set_num_threads(threads);
  expect_same(one, two, 0);
  EXPECT_GT(one.cells.size(), 250u);  // 60 cells long, 3.7 across
}

}  // namespace
}  // namespace hydrofrac::fluid
