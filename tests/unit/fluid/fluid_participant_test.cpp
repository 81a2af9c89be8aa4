// The fluid participant in-process on a prescribed slot: the walls rasterise to the exact slot
// area, injection raises the pressure at K Q / V, the segment loads make conservative nodal
// forces that sum to p L per wall, checkpoints restore, and each guard stops the run with its
// number.
#include "hydrofrac/fluid/fluid_participant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include "hydrofrac/messages/scene_table.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"
#include "support/bitwise_equal.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::fluid {
namespace {

// 2 mm x 0.2 mm slot centred at the origin, walls on cell boundaries (dx = 20 um, window
// from -1.2 mm, -0.2 mm); nu 1e-6, dt 4e-5 s: nu_lb = 0.1, tau* = 0.8, K = 83.3 Pa.
std::string scene(double rate = 1e-9) {
  std::ostringstream os;
  os.precision(17);
  os << "dx_m = 2e-5\ndensity_kg_per_m3 = 1000\nviscosity_m2_per_s = 1e-6\n"
     << "window = [-1.2e-3, -0.2e-3, 2.4e-3, 0.4e-3]\ninjection_rate_m2_per_s = " << rate
     << "\n[slot]\nfrom = [-1.0e-3, 0.0]\nto = [1.0e-3, 0.0]\nopening_m = 2.0e-4\nelements = 20\n";
  return os.str();
}

protocol::Advance window(std::uint64_t step, double dt, std::uint32_t n) {
  protocol::Advance a;
  a.step = step;
  a.t_start_s = step * dt;
  a.dt_s = dt;
  a.n_steps = n;
  return a;
}

double scalar(const protocol::Diagnostics& d, const std::string& name) {
  for (const auto& s : d.scalars)
    if (s.name == name) return s.value;
  throw std::runtime_error("no scalar " + name);
}

TEST(FluidParticipant, InjectionIntoAClosedSlotRaisesThePressureAtKQOverV) {
  FluidParticipant fluid;
  const double dt = 4e-5;
  fluid.configure({scene(), 0, dt, 1, 1, 0.1, 5});
  const double K = fluid.units().bulk_modulus_pa();
  EXPECT_NEAR(K, 1000 * 4e-10 / (3 * 1.6e-9), 1e-9 * K);
  protocol::AdvanceResult r;
  const int steps = 2000;
  for (int k = 0; k < steps; k += 100) r = fluid.advance(window(k, dt, 100));
  // Walls on cell boundaries: the slot is exactly 100 x 10 fluid cells, V = 4e-7 m^2.
  EXPECT_EQ(fluid.lattice().active_cells().size(), 1000u);
  const double t = steps * dt, V = 2e-3 * 2e-4, Q = 1e-9;
  // Mean pressure over the slot (the injection cell itself is slightly above it).
  double mean = 0;
  for (int c : fluid.lattice().active_cells()) mean += fluid.lattice().pressure(c);
  mean = fluid.units().pressure_to_pa(mean / 1000);
  EXPECT_NEAR(mean, K * Q * t / V, 1e-9 * K * Q * t / V);
  // Static walls: all injected volume is stored by compression.
  EXPECT_NEAR(scalar(r.diagnostics, "mass_balance_error_m2"), 0.0, 1e-12 * Q * t);
  EXPECT_NEAR(scalar(r.diagnostics, "tau"), 0.8, 1e-12);
}

TEST(FluidParticipant, ClosedSlotSqueezedByMovingWallsFollowsTheBulkModulusContinuously) {
  // Walls close from 0.2 mm to 0.16 mm (one cell each) with no injection. The fluid's mass —
  // the volume the walls enclose plus what compression stores in the N fluid-holding cells —
  // is kept as the walls move through the cells, so the mean pressure is K (V0 - V) / N with V
  // the walls' volume at every window (in cells): it follows the walls, not a staircase of
  // whole rows (before, a row of 100 cells switching at once moved it by 0.1 K). Exact to
  // round-off: streaming and collision keep sum p, the hand-over keeps the rest.
  FluidParticipant fluid;
  const double dt = 4e-5;
  const int steps = 4000;
  const double T = steps * dt, rate = -4e-5 / T;
  std::ostringstream extra;
  extra.precision(17);
  extra << "opening_rate_m_per_s = " << rate << "\n";
  fluid.configure({scene(0.0) + extra.str(), 0, dt, 1, 1, 0.1, 5});
  const double K = fluid.units().bulk_modulus_pa();
  for (int k = 0; k <= steps; k += 10) {
    const protocol::AdvanceResult r = fluid.advance(window(k, dt, 10));
    const double V = 2e-3 * (2e-4 + rate * k * dt) / 4e-10;  // the walls of this window, in cells
    const double n = static_cast<double>(fluid.lattice().active_cells().size());
    EXPECT_NEAR(scalar(r.diagnostics, "mean_pressure_pa"), K * (1000 - V) / n, 1e-9 * K) << "t = " << k * dt;
  }
  // The last window started with the walls at 0.16 mm, on cell boundaries.
  EXPECT_EQ(fluid.lattice().active_cells().size(), 800u);
  double p = 0;
  for (int c : fluid.lattice().active_cells()) p += fluid.lattice().pressure(c);
  EXPECT_NEAR(fluid.units().pressure_to_pa(p / 800), K * (2e-4 / 1.6e-4 - 1), 1e-9 * K);
}

TEST(FluidParticipant, MassBalanceClosesWithWallsOpeningHalfACellPerWindow) {
  // Injection into a slot whose walls open by half a cell per window (each wall a quarter):
  // rows of cells turn fluid with every second window, partial in between. The balance
  // injected = fracture volume change + stored by compression + error closes to round-off
  // (the hand-over keeps the walls' volume plus the stored p exactly; lattice.cpp). Bound:
  // 1e-9 of the injected volume plus the fluid volume (measured 2.5e-20 m^2).
  FluidParticipant fluid;
  const double dt = 4e-5;
  const int n = 100;  // steps per window
  std::ostringstream extra;
  extra.precision(17);
  extra << "opening_rate_m_per_s = " << 0.5 * 2e-5 / (n * dt) << "\n";
  fluid.configure({scene(1e-8) + extra.str(), 0, dt, 1, 1, 0.1, 5});
  double largest = 0;
  for (int k = 0; k < 2000; k += n) {
    const protocol::AdvanceResult r = fluid.advance(window(k, dt, n));
    const double bound = 1e-9 * (scalar(r.diagnostics, "injected_m2") + scalar(r.diagnostics, "fracture_volume_m2"));
    const double error = std::abs(scalar(r.diagnostics, "mass_balance_error_m2"));
    largest = std::max(largest, error);
    EXPECT_LT(error, bound) << "window at step " << k;
  }
  EXPECT_GT(fluid.lattice().active_cells().size(), 1000u + 800u) << "the slot did not open by ten rows";
  std::printf("[ balance  ] largest |error| %.3g m^2\n", largest);
}

// A branched crack: the slot of scene() along x and a branch from its centre at 60 degrees,
// both opening at `rate`; node and element ids of the branch offset past the slot's.
protocol::WallMesh branched_crack(double t_s, double rate) {
  const double w0 = 2.0e-4;
  protocol::WallMesh m = PrescribedSlot{{-1.0e-3, 0.0}, {1.0e-3, 0.0}, w0, rate, 20}.at(t_s);
  const double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);
  const protocol::WallMesh b = PrescribedSlot{{0.0, 0.0}, {0.9e-3 * c, 0.9e-3 * s}, w0, rate, 9}.at(t_s);
  const auto node_offset = static_cast<std::uint32_t>(m.nodes.size()), element_offset = 20u;
  for (protocol::WallNode n : b.nodes) {
    n.id += node_offset;
    m.nodes.push_back(n);
  }
  for (protocol::WallSegment g : b.segments) {
    g.n1 += node_offset;
    g.n2 += node_offset;
    g.element += element_offset;
    m.segments.push_back(g);
  }
  m.injection_points = {{0.0, 0.0}};
  return m;
}

TEST(FluidParticipant, MassBalanceClosesOnABranchingCrackWhoseElementsOverlapAtTheJunction) {
  // The branch's first elements overlap the slot's around the junction: the walls' areas add
  // up to more than the region the fluid fills (a cell holds one cell of fluid however many
  // elements cover it). The balance counts the cells' volume, so it closes to round-off while
  // both cracks open by half a cell per window; the overlap is reported apart. Bound: 1e-9 of
  // the injected plus the fluid volume, as for the straight slot.
  FluidParticipant fluid;
  const double dt = 4e-5;
  const int n = 100;
  const double rate = 0.5 * 2e-5 / (n * dt);
  std::string s = scene(1e-8);
  s = s.substr(0, s.find("[slot]"));
  s.replace(s.find("window = [-1.2e-3, -0.2e-3, 2.4e-3, 0.4e-3]"), std::string("window = [-1.2e-3, -0.2e-3, 2.4e-3, 0.4e-3]").size(),
            "window = [-1.2e-3, -0.4e-3, 2.4e-3, 1.4e-3]");
  fluid.configure({s, 0, dt, 1, 1, 0.1, 5});
  double overlap = 0;
  for (int k = 0; k < 2000; k += n) {
    protocol::Advance a = window(k, dt, n);
    a.input.wall_mesh = branched_crack(k * dt, rate);
    const protocol::AdvanceResult r = fluid.advance(a);
    const double bound = 1e-9 * (scalar(r.diagnostics, "injected_m2") + scalar(r.diagnostics, "lattice_volume_m2"));
    EXPECT_LT(std::abs(scalar(r.diagnostics, "mass_balance_error_m2")), bound) << "window at step " << k;
    // The walls' sum less the cells' volume: never negative (a cell holds at most one cell).
    EXPECT_GE(scalar(r.diagnostics, "wall_overlap_m2"), -1e-9 * scalar(r.diagnostics, "lattice_volume_m2"));
    overlap = std::max(overlap, scalar(r.diagnostics, "wall_overlap_m2"));
  }
  // The junction does overlap (else the test would not test the accounting): at least a
  // fraction of one cell.
  EXPECT_GT(overlap, 0.1 * 2e-5 * 2e-5);
  // And the fluid fills the branch: cells wetted beyond the slot's walls, up the branch.
  const int nx = 120;  // 2.4 mm of 20 um cells, rows from y = -0.4 mm
  int up_the_branch = 0;
  for (int c : fluid.lattice().active_cells()) up_the_branch += -0.4e-3 + (c / nx + 0.5) * 2e-5 > 0.5e-3;
  EXPECT_GT(up_the_branch, 100);
}

TEST(FluidParticipant, SegmentLoadsMakeConservativeNodalForcesOfPTimesLength) {
  FluidParticipant fluid;
  const double dt = 4e-5;
  fluid.configure({scene(), 0, dt, 1, 1, 0.1, 5});
  protocol::AdvanceResult r;
  for (int k = 0; k < 3000; k += 500) r = fluid.advance(window(k, dt, 500));
  const protocol::WallLoads& loads = *r.output.wall_loads;
  const PrescribedSlot slot{{-1e-3, 0}, {1e-3, 0}, 2e-4, 0, 20};
  const protocol::WallMesh walls = slot.at(0);
  ASSERT_EQ(loads.segments.size(), walls.segments.size());
  // Side-1 nodes are ids 21..41, the wall at +n w/2 with n = (0, -1) (to the right of the
  // slot's direction +x): their forces along n sum to the integral of p over that wall.
  double top = 0, integral = 0;
  for (const auto& f : loads.nodal_forces)
    if (f.id >= 21) top -= f.fy;
  for (std::size_t s = 0; s < walls.segments.size(); ++s)
    if (walls.segments[s].side == 1) {
      EXPECT_TRUE(loads.segments[s].wetted);
      integral += loads.segments[s].pressure_pa * 1e-4;  // 20 segments of 0.1 mm
    }
  EXPECT_GT(integral, 0);
  EXPECT_NEAR(top, integral, 1e-12 * integral);
  // And the mean pressure on the wall is the slot's mean pressure. The wall and the cells sample
  // every column of the slot alike, so the two means differ only by the pressure's variation
  // across the slot: a lubrication flow's is (w / L)^2 of its drop along it,
  // 12 mu (Q/2) (L/2) / w^3, i.e. at most 3 mu Q / (w L) = 7.5e-6 Pa here (3e-4 of the mean;
  // measured 1e-15 of it).
  double mean = 0;
  for (int c : fluid.lattice().active_cells()) mean += fluid.lattice().pressure(c);
  mean = fluid.units().pressure_to_pa(mean / fluid.lattice().active_cells().size());
  const double mu = 1e-3, Q = 1e-9, w = 2e-4, L = 2e-3;
  EXPECT_NEAR(integral / L, mean, 3 * mu * Q / (w * L));
}

TEST(FluidParticipant, WallsAtFractionalPositionsRasteriseToTheExactArea) {
  // The slot shifted by a third of a cell: PSM cells on both walls, area still exact.
  const PrescribedSlot slot{{-1e-3, 0.33e-5}, {1e-3, 0.33e-5}, 2.07e-4, 0, 20};
  LatticeUnits u;
  u.dx_m = 2e-5;
  const Rasterized r = rasterize(slot.at(0), {-1.2e-3, -0.2e-3, 120, 20}, u);
  double fluid = 0;
  for (const CellGeometry& g : r.cells) fluid += (1 - g.solid_fraction) * u.dx_m * u.dx_m;
  EXPECT_NEAR(fluid, 2e-3 * 2.07e-4, 1e-9 * 2e-3 * 2.07e-4);
  int partial = 0;
  for (const CellGeometry& g : r.cells) partial += g.solid_fraction > 0 && g.solid_fraction < 1;
  EXPECT_EQ(partial, 2 * 100);
}

TEST(FluidParticipant, AnElementWhoseFacesHaveCrossedHoldsFluidInItsOpenPartOnly) {
  // One element from x = 0 to 1 mm, open 0.2 mm at x = 0, its faces crossed at the other end
  // (the upper face at y = -d, the lower at +d: the solid's contact penalty lets faces pass a
  // little). The open part is the triangle up to the crossing at y = 0, x_c = L h / (h + d);
  // the overlapped triangle beyond it holds nothing. Before, its bow-tie's shoelace gave the
  // element A_open - A_overlap while the cells took A_open + A_overlap.
  const double L = 1e-3, h = 1e-4, d = 0.5e-4, x_c = L * h / (h + d), open = h * x_c;
  protocol::WallMesh m;
  m.topology_version = 1;
  m.nodes = {{0, L, -d, 0, 0}, {1, 0, h, 0, 0}, {2, 0, -h, 0, 0}, {3, L, d, 0, 0}};
  m.segments = {{0, 1, 0, 0}, {2, 3, 0, 1}};
  LatticeUnits u;
  u.dx_m = 2e-5;
  const Window window{-2e-4, -2e-4, 70, 20};
  const Rasterized r = rasterize(m, window, u);
  ASSERT_EQ(r.elements.size(), 1u);
  EXPECT_NEAR(r.elements[0].area_m2, open, 1e-12 * open);
  EXPECT_NEAR(r.lattice_area_m2, open, 1e-9 * open);
  for (const CellGeometry& g : r.cells) {
    const double x0 = window.x0_m + (g.cell % window.nx) * u.dx_m;
    EXPECT_LT(x0, x_c) << "fluid in a cell wholly beyond the crossing";
  }
}

TEST(FluidParticipant, InclinedSlotRasterisesAsCellByCellClipping) {
  // A slot at 30 degrees, opening 5.3 cells: most covered cells lie wholly inside an element
  // (taken as whole cells without clipping); each cell's fluid area must equal the sum of its
  // clipped areas against every element's quadrilateral, computed here independently.
  LatticeUnits u;
  u.dx_m = 1e-5;
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  const PrescribedSlot slot{{-4e-4 * c30, -4e-4 * s30}, {4e-4 * c30, 4e-4 * s30}, 5.3e-5, 0, 16};
  const protocol::WallMesh walls = slot.at(0);
  const Window window{-5e-4, -3e-4, 100, 60};
  const Rasterized r = rasterize(walls, window, u);
  const auto index = protocol::index_nodes(walls);
  int whole = 0;
  for (const CellGeometry& g : r.cells) {
    const int i = g.cell % window.nx, j = g.cell / window.nx;
    const double x0 = window.x0_m + i * u.dx_m, y0 = window.y0_m + j * u.dx_m;
    double area = 0;
    for (const ElementRegion& e : r.elements) {
      const auto& s0 = walls.segments[e.segment[0]];
      const auto& s1 = walls.segments[e.segment[1]];
      std::vector<protocol::Point> quad;
      for (std::uint32_t id : {s0.n1, s0.n2, s1.n1, s1.n2}) quad.push_back({walls.nodes[index.at(id)].x, walls.nodes[index.at(id)].y});
      area += clipped_area(quad, x0, y0, x0 + u.dx_m, y0 + u.dx_m);
    }
    const double share = area / (u.dx_m * u.dx_m);
    // 1e-9: the rasteriser takes shares within 1e-9 of 0 or 1 as none or all (slivers).
    EXPECT_NEAR(1 - g.solid_fraction, share, 1e-9) << "cell " << i << ", " << j;
    whole += g.solid_fraction == 0;
  }
  EXPECT_GT(whole, 200);  // the fast path was taken
}

TEST(FluidParticipant, RandomConvexElementsRasteriseToEachCellsClippedArea) {
  // Row-by-row rasterisation against the plain definition: for 300 random convex elements —
  // long and thin at any angle, or small inside one cell, or spanning many rows — every cell's
  // fluid area equals the element clipped against that cell (clipped_area, cell by cell over
  // the bounding box), no cell is missed, and the areas add up to the element's (1e-9 of a cell,
  // the sliver rule's scale).
  LatticeUnits u;
  u.dx_m = 1e-5;
  const Window window{-5e-4, -5e-4, 100, 100};
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double length = 1e-6 + 4e-4 * unit(rng), opening = 1e-7 + 6e-5 * unit(rng), angle = 2 * M_PI * unit(rng);
    const double cx = -2e-4 + 4e-4 * unit(rng), cy = -2e-4 + 4e-4 * unit(rng);
    const double tx = std::cos(angle), ty = std::sin(angle), nx = -ty, ny = tx;
    // A trapezoid (ends of different openings), fluid on the left of both faces.
    const double w0 = opening, w1 = opening * (0.3 + unit(rng));
    auto at = [&](double s, double h) { return protocol::Point{cx + s * tx + h * nx, cy + s * ty + h * ny}; };
    const protocol::Point a0 = at(-0.5 * length, -0.5 * w0), a1 = at(0.5 * length, -0.5 * w1);
    const protocol::Point b0 = at(-0.5 * length, 0.5 * w0), b1 = at(0.5 * length, 0.5 * w1);
    protocol::WallMesh m;
    m.topology_version = 1;
    // Face 0 runs b1 -> b0 (top, leftwards), face 1 a0 -> a1: s0.n1, s0.n2, s1.n1, s1.n2 run round it.
    m.nodes = {{0, b1.x, b1.y, 0, 0}, {1, b0.x, b0.y, 0, 0}, {2, a0.x, a0.y, 0, 0}, {3, a1.x, a1.y, 0, 0}};
    m.segments = {{0, 1, 0, 0}, {2, 3, 0, 1}};
    const Rasterized r = rasterize(m, window, u);
    const std::vector<protocol::Point> quad = {b1, b0, a0, a1};
    const double cell = u.dx_m * u.dx_m;
    std::map<int, double> expected;
    double total = 0;
    for (int j = 0; j < window.ny; ++j)
      for (int i = 0; i < window.nx; ++i) {
        const double x0 = window.x0_m + i * u.dx_m, y0 = window.y0_m + j * u.dx_m;
        const double a = clipped_area(quad, x0, y0, x0 + u.dx_m, y0 + u.dx_m);
        if (a > 1e-9 * cell) expected[j * window.nx + i] = a;
        total += a;
      }
    ASSERT_EQ(r.elements.size(), 1u);
    EXPECT_NEAR(r.elements[0].area_m2, total, 1e-9 * cell) << "trial " << trial;
    std::size_t found = 0;
    for (const CellGeometry& g : r.cells) {
      const auto it = expected.find(g.cell);
      ASSERT_NE(it, expected.end()) << "trial " << trial << ": fluid in cell " << g.cell << " outside the element";
      EXPECT_NEAR((1 - g.solid_fraction) * cell, it->second, 1e-9 * cell) << "trial " << trial << ", cell " << g.cell;
      ++found;
    }
    EXPECT_EQ(found, expected.size()) << "trial " << trial << ": cells missed";
  }
}

TEST(FluidParticipant, PressureControlledInjectionFollowsAPressureRamp) {
  // The slot starts at rest at 0.1 Pa (the fluid begins at the injection pressure) and the
  // injection cell follows 0.1 + 0.5 t Pa. The slot's mean pressure follows with a lag (the
  // volume enters through one cell; measured 0.026 Pa at t = 0.8 s), and what it took in is
  // exactly what its pressure rise stores: (p_mean - 0.1) V / K.
  FluidParticipant fluid;
  const double dt = 4e-5;
  std::string s = scene();
  s.replace(s.find("injection_rate_m2_per_s"), std::string("injection_rate_m2_per_s = 1.0000000000000001e-09").size(),
            "injection_pressure_pa = 0.1\ninjection_pressure_rate_pa_per_s = 0.5");
  fluid.configure({s, 0, dt, 1, 1, 0.1, 5});
  protocol::AdvanceResult r;
  for (int k = 0; k < 20000; k += 1000) r = fluid.advance(window(k, dt, 1000));
  const double mean = scalar(r.diagnostics, "mean_pressure_pa");
  EXPECT_LT(mean, 0.5);   // follows from below ...
  EXPECT_GT(mean, 0.45);  // ... within 10 % of the ramp's rise
  const double V = 2e-3 * 2e-4, K = fluid.units().bulk_modulus_pa();
  EXPECT_NEAR(scalar(r.diagnostics, "injected_m2"), (mean - 0.1) * V / K, 1e-9 * V / K);
  EXPECT_NEAR(scalar(r.diagnostics, "mass_balance_error_m2"), 0.0, 1e-9 * V / K);
}

TEST(FluidParticipant, CheckpointRestoreReturnsToTheSameState) {
  FluidParticipant fluid;
  const double dt = 4e-5;
  fluid.configure({scene(), 0, dt, 1, 1, 0.1, 5});
  fluid.advance(window(0, dt, 200));
  fluid.checkpoint(3);
  const double first = scalar(fluid.advance(window(200, dt, 200)).diagnostics, "injection_pressure_pa");
  fluid.advance(window(400, dt, 200));
  fluid.restore(3);
  EXPECT_EQ(scalar(fluid.advance(window(200, dt, 200)).diagnostics, "injection_pressure_pa"), first);
}

TEST(FluidParticipant, AdvanceRestoreAdvanceIsBitForBitIdenticalWithMovingWalls) {
  // Walls opening by a third of a cell per window, so that cells change solid fraction and
  // new cells fill inside the repeated windows: populations and geometry must both come back.
  FluidParticipant fluid;
  const double dt = 4e-5;
  std::string s = scene(1e-8);
  s.replace(s.find("elements = 20"), 13, "elements = 20\nopening_rate_m_per_s = 0.0016667");
  fluid.configure({s, 0, dt, 1, 1, 0.1, 5});
  for (int k = 0; k < 400; k += 100) fluid.advance(window(k, dt, 100));
  fluid.checkpoint(9);
  auto windows = [&] {
    std::vector<protocol::AdvanceResult> out;
    for (int k = 400; k < 1000; k += 100) out.push_back(fluid.advance(window(k, dt, 100)));
    return out;
  };
  const auto first = windows();
  EXPECT_GT(scalar(first.back().diagnostics, "wetted_cells"), scalar(first.front().diagnostics, "wetted_cells"))
      << "the repeated windows did not change the geometry";
  fluid.restore(9);
  const auto again = windows();
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_TRUE(testing::bitwise_equal(first[i], again[i])) << "window " << i;
}

TEST(FluidParticipant, ARestartFileContinuesTheRunBitForBitInANewParticipant) {
  // As above, but the state goes through a file into a fresh participant (a new process).
  const double dt = 4e-5;
  std::string s = scene(1e-8);
  s.replace(s.find("elements = 20"), 13, "elements = 20\nopening_rate_m_per_s = 0.0016667");
  const std::string path = testing::scratch_dir("fluid_restart") + "/fluid.state";
  FluidParticipant original;
  original.configure({s, 0, dt, 1, 1, 0.1, 5});
  for (int k = 0; k < 400; k += 100) original.advance(window(k, dt, 100));
  original.write_restart(path);
  auto windows = [&](FluidParticipant& f) {
    std::vector<protocol::AdvanceResult> out;
    for (int k = 400; k < 1000; k += 100) out.push_back(f.advance(window(k, dt, 100)));
    return out;
  };
  const auto reference = windows(original);
  EXPECT_GT(scalar(reference.back().diagnostics, "wetted_cells"), scalar(reference.front().diagnostics, "wetted_cells"))
      << "the windows after the restart point did not change the geometry";
  FluidParticipant restarted;
  restarted.configure({s, 0, dt, 1, 1, 0.1, 5});
  restarted.read_restart(path);
  const auto again = windows(restarted);
  for (std::size_t i = 0; i < reference.size(); ++i)
    EXPECT_TRUE(testing::bitwise_equal(reference[i], again[i])) << "window " << i << " after the restart";
}

TEST(FluidParticipant, AutoTimeStepMeetsTheCompressibilityTargetAndTheMachLimit) {
  // dt = 0 in Configure: the fluid picks the step. Stiffness: p_max / K = target exactly.
  FluidParticipant fluid;
  const protocol::Ack ack =
      fluid.configure({scene() + "[auto_dt]\nexpected_pressure_pa = 0.5\ntarget_compressibility = 0.01\n", 0, 0.0, 1, 1, 0.1, 5});
  // Checked against the formulas, not against the participant's own units (DESIGN §6):
  // K = rho dx^2 / (3 dt^2) with rho 1000, dx 2e-5 m, and the step the Ack announced.
  const double dt = scalar(ack.diagnostics, "dt_s");
  EXPECT_EQ(fluid.units().dt_s, dt);  // the lattice runs the step it announced
  EXPECT_NEAR(0.5 / (1000 * 4e-10 / (3 * dt * dt)), 0.01, 1e-12);
  // Speed: with a fast expected flow the Mach limit binds instead.
  FluidParticipant fast;
  const protocol::Ack a2 = fast.configure({scene() + "[auto_dt]\nexpected_pressure_pa = 0.5\n"
                                           "expected_velocity_m_per_s = 0.1\nmax_mach = 0.05\n",
                                           0, 0.0, 1, 1, 0.1, 5});
  const double dt_fast = scalar(a2.diagnostics, "dt_s");
  EXPECT_LT(dt_fast, dt);
  // c_s = dx / (dt sqrt 3): 0.1 m/s at Mach 0.05; tau* = 3 nu dt / dx^2 + 1/2 with nu = 1e-6.
  EXPECT_NEAR(0.1 / (2e-5 / (dt_fast * std::sqrt(3.0))), 0.05, 1e-12);
  EXPECT_NEAR(scalar(a2.diagnostics, "tau"), 3 * 1e-6 * dt_fast / 4e-10 + 0.5, 1e-12);
}

TEST(FluidGuards, AutoTimeStepWithNoPressureToGoByNamesTheKey) {
  // No [fluid.auto_dt] and no initial pressure: nothing says how stiff the fluid must be.
  FluidParticipant fluid;
  try {
    fluid.configure({scene(), 0, 0.0, 1, 1, 0.1, 5});
    FAIL();
  } catch (const protocol::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid.auto_dt.expected_pressure_pa"), std::string::npos) << e.what();
  }
  // With an initial pressure the defaults apply (p_max = 1.5 p0, p_max / K = 0.1).
  FluidParticipant primed;
  std::string s = scene();
  s.insert(s.find("[slot]"), "initial_pressure_pa = 2.0\n");
  const protocol::Ack ack = primed.configure({s, 0, 0.0, 1, 1, 0.1, 5});
  const double dt = scalar(ack.diagnostics, "dt_s");
  EXPECT_NEAR(3.0 / (1000 * 4e-10 / (3 * dt * dt)), 0.1, 1e-12);
}

TEST(FluidParticipant, TrtCollisionGivesTheSameStoredVolume) {
  // The collision model changes the flow, not the mass: injection into the closed slot stores
  // the same volume with TRT as with BGK, while the pressure field differs.
  FluidParticipant bgk, trt, bad;
  bgk.configure({scene(), 0, 4e-5, 1, 1, 0.1, 5});
  std::string s = scene();
  s.insert(s.find("[slot]"), "collision = \"trt\"\ntrt_magic = 0.1875\n");
  trt.configure({s, 0, 4e-5, 1, 1, 0.1, 5});
  const auto a = trt.advance(window(0, 4e-5, 500));
  const auto b = bgk.advance(window(0, 4e-5, 500));
  EXPECT_NEAR(scalar(a.diagnostics, "mean_pressure_pa"), scalar(b.diagnostics, "mean_pressure_pa"), 1e-12);
  EXPECT_NE(scalar(a.diagnostics, "injection_pressure_pa"), scalar(b.diagnostics, "injection_pressure_pa"));
  std::string wrong = scene();
  wrong.insert(wrong.find("[slot]"), "collision = \"mrt\"\n");
  EXPECT_THROW(bad.configure({wrong, 0, 4e-5, 1, 1, 0.1, 5}), protocol::SceneError);
}

TEST(FluidGuards, ImpossibleTimeStepStopsAtConfigure) {
  FluidParticipant fluid;
  try {
    fluid.configure({scene(), 0, -1.0, 1, 1, 0.1, 5});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dt_s = -1 must be > 0"), std::string::npos) << e.what();
  }
}

TEST(FluidGuards, DoubtfulValuesWarnWithTheirNumbers) {
  FluidState s;
  s.tau = 0.505;
  s.max_mach = 0.15;
  s.compressibility_ratio = 0.5;
  const auto warnings = check(s, FluidLimits{}, 42);
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("Mach 0.15 > 0.1 at fluid step 42"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("p_max / K = 0.5"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[2].find("tau* - 1/2 = 0.005"), std::string::npos) << warnings[2];
  // The warning names the collision that runs.
  EXPECT_NE(warnings[2].find("BGK amplifies"), std::string::npos) << warnings[2];
  s.trt = true;
  const auto trt = check(s, FluidLimits{}, 42);
  EXPECT_NE(trt[2].find("TRT holds"), std::string::npos) << trt[2];
  EXPECT_EQ(trt[2].find("BGK"), std::string::npos) << trt[2];
}

TEST(FluidGuards, NonFiniteStateStops) {
  FluidState s;
  s.tau = 0.8;
  s.max_mach = NAN;
  try {
    check(s, FluidLimits{}, 7);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite value at fluid step 7"), std::string::npos) << e.what();
  }
}

TEST(FluidGuards, LargeMassBalanceErrorAndFewCellsAcrossWarnWithTheirNumbers) {
  FluidState s;
  s.tau = 0.8;
  s.cells_across = 1.5;
  s.fluid_volume_m2 = 4e-4;
  s.mass_balance_error_m2 = 8e-5;  // 20 %
  const auto warnings = check(s, FluidLimits{}, 9);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("mass balance error 20 % of the fluid volume at fluid step 9"), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[1].find("the largest opening spans 1.5 cells"), std::string::npos) << warnings[1];
  s.mass_balance_error_m2 = 4e-6;  // 1 %
  s.cells_across = 12;
  EXPECT_TRUE(check(s, FluidLimits{}, 9).empty());
}

TEST(FluidGuards, MachAboveTheLimitStopsTheRunWithTheNumber) {
  FluidParticipant fluid;
  const double dt = 4e-5;
  // 1e4 x the gentle rate: Mach passes the limit within the first windows, before anything
  // blows up (at 1e5 x the lattice is non-finite within the first window of 50 steps).
  fluid.configure({scene(1e-5), 0, dt, 1, 1, 0.1, 5});
  try {
    for (int k = 0; k < 2000; k += 50) fluid.advance(window(k, dt, 50));
    FAIL() << "no guard fired";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    // The Mach guard must fire before anything blows up: a "non-finite" stop would mean it
    // came too late.
    EXPECT_NE(msg.find("Mach number"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lower run.dt_s"), std::string::npos) << msg;
  }
}

TEST(FluidGuards, MachAboveTheLimitNearTauOneHalfNamesTau) {
  FluidState s;
  s.max_mach = 0.32;
  s.tau = 0.8;
  try {
    check(s, FluidLimits{}, 500);
    FAIL() << "no guard fired";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find("tau*"), std::string::npos) << "tau* = 0.8 is not the cause: " << e.what();
  }
  s.tau = 0.5003;
  try {
    check(s, FluidLimits{}, 500);
    FAIL() << "no guard fired";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Mach number 0.32 is above the limit 0.3 at fluid step 500"), std::string::npos) << msg;
    EXPECT_NE(msg.find("tau* - 1/2 = 0.0003 is below 0.01"), std::string::npos) << msg;
  }
}

TEST(FluidGuards, NoWallsAndNoSlotIsNamed) {
  FluidParticipant fluid;
  std::string s = scene();
  s = s.substr(0, s.find("[slot]"));
  fluid.configure({s, 0, 4e-5, 1, 1, 0.1, 5});
  EXPECT_THROW(fluid.advance(window(0, 4e-5, 1)), std::runtime_error);
}

}  // namespace
}  // namespace hydrofrac::fluid
