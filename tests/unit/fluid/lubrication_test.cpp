// The lubrication fluid (fluid/lubrication/) on hand-built wall meshes: the crack network's
// openings, connections and injection cells; the cubic-law step against exact and analytic
// solutions (a closed crack's pressure under injection, pressure diffusion from a line source);
// the participant's mass balance, checkpoints, restart files and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numeric>

#include "fluid/lubrication/crack_network.hpp"
#include "fluid/lubrication/cubic_law_flow.hpp"
#include "fluid/lubrication/lubrication_fluid.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::lubrication {
namespace {

// A straight crack on y = 0 from x = -a to x = a in `elements` equal elements, opening w(x) at
// the nodes (closed tips share their node), wall velocity v_open(x) apart; side 0 the lower
// face (runs +x, fluid above), side 1 the upper face (runs -x). Injection at x = 0.
protocol::WallMesh straight_crack(int elements, double a, const std::function<double(double)>& w,
                                  const std::function<double(double)>& v_open = [](double) { return 0.0; }) {
  protocol::WallMesh m;
  m.topology_version = 1;
  const auto x_of = [&](int i) { return -a + 2.0 * a * i / elements; };
  const auto upper = [&](int i) { return (i == 0 || i == elements) ? std::uint32_t(i) : std::uint32_t(elements + 1 + i); };
  for (int i = 0; i <= elements; ++i) {
    const double x = x_of(i), half = (i == 0 || i == elements) ? 0.0 : 0.5 * w(x), vh = 0.5 * v_open(x);
    m.nodes.push_back({std::uint32_t(i), x, -half, 0.0, (i == 0 || i == elements) ? 0.0 : -vh});
    if (i != 0 && i != elements) m.nodes.push_back({upper(i), x, half, 0.0, vh});
  }
  for (int e = 0; e < elements; ++e) {
    m.segments.push_back({std::uint32_t(e), std::uint32_t(e + 1), std::uint32_t(e), 0});
    m.segments.push_back({upper(e + 1), upper(e), std::uint32_t(e), 1});
  }
  m.injection_points.push_back({0.0, 0.0});
  return m;
}

TEST(CrackNetwork, AStraightCrackHasOneCellPerElementWithItsOpeningAndItsNeighbours) {
  const auto walls = straight_crack(4, 1.0, [](double x) { return 1e-3 * (1.0 - x * x); });
  const CrackNetwork net = build_crack_network(walls);
  ASSERT_EQ(net.cells.size(), 4u);
  ASSERT_EQ(net.connections.size(), 3u);  // a chain
  // Element 1 spans x in [-0.5, 0]: its faces' midpoints are the means of the nodal openings
  // (0.75e-3 at x = -0.5, 1e-3 at 0). The faces tilt by (dw / 2) / L <= 7.5e-4, which changes
  // the normal separation and the length by its square: 6e-7 relative.
  EXPECT_NEAR(net.cells[1].opening_m, 0.875e-3, 6e-7 * 0.875e-3);
  // The tip element: 0 and 0.75e-3 at its ends.
  EXPECT_NEAR(net.cells[0].opening_m, 0.375e-3, 6e-7 * 0.375e-3);
  EXPECT_NEAR(net.cells[1].length_m, 0.5, 6e-7 * 0.5);
  // The source on the node between elements 1 and 2: half each.
  EXPECT_DOUBLE_EQ(net.cells[1].source_share, 0.5);
  EXPECT_DOUBLE_EQ(net.cells[2].source_share, 0.5);
  for (const CrackCell& c : net.cells) EXPECT_TRUE(c.wetted);
}

// The source is spread by each cell's hat function (linear interpolation along the crack): a
// point 0.3 of an element length from a node gives 0.8 and 0.2 to the two elements around it,
// and a wall moved by round-off moves the shares by round-off, not by a half (the nearest-cell
// rule switched between 1/2 + 1/2 and 1 + 0 there, which stalled implicit coupling iterations).
TEST(CrackNetwork, TheSourceIsSharedByHatFunctionsContinuouslyInTheWalls) {
  auto walls = straight_crack(4, 1.0, [](double x) { return 1e-3 * (1.0 - x * x); });
  walls.injection_points.front().x = 0.15;  // elements 2 ([0, 0.5], centre 0.25) and 1 (centre -0.25)
  CrackNetwork net = build_crack_network(walls);
  // Weights 1 - 0.1 / 0.5 = 0.8 and 1 - 0.4 / 0.5 = 0.2 (the tilt changes the length by 6e-7).
  EXPECT_NEAR(net.cells[2].source_share, 0.8, 1e-6);
  EXPECT_NEAR(net.cells[1].source_share, 0.2, 1e-6);
  EXPECT_NEAR(net.cells[0].source_share + net.cells[3].source_share, 0.0, 1e-15);

  // The symmetric source, one node moved by 1e-9 m (element 2's centre by 5e-10 m, above the old
  // rule's 1e-9 relative tie, so that rule gave element 1 all): the shares stay 1/2 to 1e-8.
  auto nudged = straight_crack(4, 1.0, [](double x) { return 1e-3 * (1.0 - x * x); });
  for (protocol::WallNode& n : nudged.nodes)
    if (std::abs(n.x - 0.5) < 1e-12) n.x += 1e-9;
  net = build_crack_network(nudged);
  EXPECT_NEAR(net.cells[1].source_share, 0.5, 1e-8);
  EXPECT_NEAR(net.cells[2].source_share, 0.5, 1e-8);
}

TEST(CrackNetwork, ABranchJoinsEveryPairAroundTheJunctionAndADisconnectedCrackStaysDry) {
  // Two elements on y = 0 meeting at x = 0 (lower copy 1, upper copy 4), and a branch element 7
  // going up from the junction to node 10. The junction has three copies: 1 (below the main
  // crack), 4 (the wedge between element 1 and the branch) and 11 (between the branch and
  // element 0), so element 0's upper face now ends at 11 and the branch runs 4 -> 10 -> 11.
  protocol::WallMesh m = straight_crack(2, 1.0, [](double) { return 1e-3; });
  m.nodes.push_back({10, 0.0, 1.0, 0, 0});
  m.nodes.push_back({11, -1e-3, 5e-4, 0, 0});
  m.segments.push_back({4, 10, 7, 0});
  m.segments.push_back({10, 11, 7, 1});
  for (auto& s : m.segments)
    if (s.element == 0 && s.side == 1) s.n1 = 11;
  // A separate crack far away.
  m.nodes.push_back({20, 5.0, 0.0, 0, 0});
  m.nodes.push_back({21, 6.0, 0.0, 0, 0});
  m.nodes.push_back({22, 5.5, 1e-3, 0, 0});
  m.segments.push_back({20, 21, 9, 0});
  m.segments.push_back({21, 22, 9, 1});
  const CrackNetwork net = build_crack_network(m);
  ASSERT_EQ(net.cells.size(), 4u);
  // 0-1 (lower copy of the junction), 1-7 (copy 4), 0-7 (copy 11): every pair around it.
  EXPECT_EQ(net.connections.size(), 3u);
  for (const CrackCell& c : net.cells) EXPECT_EQ(c.wetted, c.element != 9) << "element " << c.element;
}

TEST(CrackNetwork, RefusesAnElementWithOneFaceNoCrackAndNoInjectionPoint) {
  protocol::WallMesh m = straight_crack(2, 1.0, [](double) { return 1e-3; });
  protocol::WallMesh one_face = m;
  one_face.segments.pop_back();
  EXPECT_THROW(
      {
        try {
          build_crack_network(one_face);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("interface element 1 has no side-1 face"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
  protocol::WallMesh empty = m;
  empty.segments.clear();
  EXPECT_THROW(build_crack_network(empty), std::runtime_error);
  protocol::WallMesh no_source = m;
  no_source.injection_points.clear();
  EXPECT_THROW(build_crack_network(no_source), std::runtime_error);
}

// A rigid closed crack of volume V with mass m0 and injection rate Q0 at rho_0: its fluid mass
// is m0 + rho_0 Q0 t exactly (every step, to round-off: 1e-13), and once the injection stops
// and the pressure has equilibrated, rho(p) V = rho_0 exp(p / K) V gives the uniform pressure
// p = K ln((m0 / rho_0 + Q0 t) / V) (the density law solved exactly: 1e-9 relative).
TEST(CubicLawStep, AClosedRigidCrackFillsAtTheExactPressureOfItsDensityLaw) {
  const auto walls = straight_crack(8, 0.05, [](double x) { return 1e-4 * std::sqrt(std::max(0.0, 1 - x * x / 0.0025)); });
  const CrackNetwork net = build_crack_network(walls);
  FluidProperties water;  // 1000 kg/m^3, 1e-3 Pa s, 2.2 GPa
  std::vector<double> mass(net.cells.size()), p(net.cells.size(), 0.0);
  double volume = 0, m0 = 0;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    mass[i] = water.density_kg_per_m3 * net.cells[i].opening_m * net.cells[i].length_m;
    volume += net.cells[i].opening_m * net.cells[i].length_m;
    m0 += mass[i];
  }
  const double q0 = 1e-7, dt = 1e-3;
  for (int k = 0; k < 40; ++k) {
    const bool injecting = k < 20;
    const FlowStepResult r = cubic_law_step(net, water, mass, p, injecting ? q0 : 0.0, dt, k);
    mass = r.mass_kg_per_m, p = r.pressure_pa;
    const double total = std::accumulate(mass.begin(), mass.end(), 0.0);
    EXPECT_NEAR(total / (m0 + water.density_kg_per_m3 * q0 * dt * std::min(k + 1, 20)), 1.0, 1e-13) << "step " << k;
  }
  const double expected = water.bulk_modulus_pa * std::log((volume + q0 * 20 * dt) / volume);
  for (double pi : p) EXPECT_NEAR(pi / expected, 1.0, 1e-9);
}

// The LB's linear law: the same closed crack stores rho_0 (1 + p / K) V, so after injecting
// Q0 t into fluid at p = 0 the pressure is K Q0 t / V exactly (1e-9) — here p / K = 2.5, where the
// exponential law would give K ln(3.5) = 1.25 K instead. Below p = -0.99 K the law continues
// with the same value and slope (so across +-d the density changes by 2 d rho_0 / K to first
// order) and stays positive.
TEST(CubicLawStep, TheLinearEquationOfStateIsTheLbsAndStaysPositive) {
  const auto walls = straight_crack(8, 0.05, [](double x) { return 1e-4 * std::sqrt(std::max(0.0, 1 - x * x / 0.0025)); });
  const CrackNetwork net = build_crack_network(walls);
  FluidProperties gel;
  gel.bulk_modulus_pa = 1000;
  gel.equation_of_state = EquationOfState::Linear;
  gel.viscosity_pa_s = 1e-6;  // pressure diffusion over the crack in ~10 ms; the rest steps are 1 s
  std::vector<double> mass(net.cells.size()), p(net.cells.size(), 0.0);
  double volume = 0;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    volume += net.cells[i].opening_m * net.cells[i].length_m;
    mass[i] = gel.density_kg_per_m3 * net.cells[i].opening_m * net.cells[i].length_m;
  }
  const double q0 = 2.5 * volume / 0.02;  // 2.5 V in 20 steps of 1 ms
  for (int k = 0; k < 40; ++k) {
    const FlowStepResult r = cubic_law_step(net, gel, mass, p, k < 20 ? q0 : 0.0, k < 20 ? 1e-3 : 1.0, k);
    mass = r.mass_kg_per_m, p = r.pressure_pa;
  }
  for (double pi : p) EXPECT_NEAR(pi / (gel.bulk_modulus_pa * 2.5), 1.0, 1e-9);
  const double edge = -0.99 * gel.bulk_modulus_pa, d = 1e-6 * gel.bulk_modulus_pa;
  EXPECT_NEAR(gel.density(edge + d) - gel.density(edge - d), 2 * d * gel.density_kg_per_m3 / gel.bulk_modulus_pa,
              1e-9 * gel.density_kg_per_m3);
  EXPECT_NEAR(gel.density_slope(edge - d) / gel.density_slope(edge + d), 1.0, 1e-3);
  EXPECT_GT(gel.density(-10 * gel.bulk_modulus_pa), 0.0);
}

// The fluid lag (fluid.cavitation_pressure_pa): a rigid slot of four cells, the two middle ones
// full and fed by the source, the two tip cells empty. Without a lag the tips suck (a pressure
// below zero draws their fill); with p_cav = 0 they stay partly empty at 0 (to round-off), holding just
// what flowed in, rho_ik T p_A dt each, and the middle cells' pressure solves one scalar equation
// — rho(p) S - m_A - dt Q rho_0 / 2 + (rho(p) + rho(0)) / 2 T p dt = 0, T = w^3 / (12 mu d) —
// found here by bisection, independently of the step's Newton (1e-9 relative: both to round-off).
// The total mass is the initial plus the injected, to round-off (1e-13).
TEST(CubicLawStep, ACellTheFluidCannotFillLagsAtTheCavitationPressure) {
  const double w = 1e-4;
  const auto walls = straight_crack(4, 0.05, [&](double) { return w; });
  CrackNetwork net = build_crack_network(walls);
  for (CrackCell& c : net.cells) c.opening_m = w;  // a uniform rigid slot, the tips too
  FluidProperties water;
  const double L = net.cells[1].length_m, d = net.connections[0].distance_m, q0 = 1e-7, dt = 1e-3;
  std::vector<double> mass(4, 0.0), p(4, 0.0);
  mass[1] = mass[2] = water.density_kg_per_m3 * w * L;  // full at p = 0
  const FlowStepResult suction = cubic_law_step(net, water, mass, p, q0, dt, 0);
  EXPECT_LT(suction.pressure_pa[0], 0.0) << "without a lag the empty tip sucks";

  water.cavitation_pressure_pa = 0.0;
  const FlowStepResult r = cubic_law_step(net, water, mass, p, q0, dt, 0);
  const double T = w * w * w / (12 * water.viscosity_pa_s * d);
  auto f = [&](double pa) {
    return water.density(pa) * w * L - mass[1] - 0.5 * dt * q0 * water.density_kg_per_m3 +
           0.5 * (water.density(pa) + water.density(0.0)) * T * pa * dt;
  };
  double lo = 0, hi = 1e7;
  for (int k = 0; k < 200; ++k) (f(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  const double p_a = 0.5 * (lo + hi);
  EXPECT_NEAR(r.pressure_pa[1] / p_a, 1.0, 1e-9);
  EXPECT_NEAR(r.pressure_pa[2] / p_a, 1.0, 1e-9);
  EXPECT_NEAR(r.pressure_pa[0], 0.0, 1e-12 * p_a);
  EXPECT_NEAR(r.pressure_pa[3], 0.0, 1e-12 * p_a);
  EXPECT_EQ(r.lagging_cells, 2);
  const double inflow = 0.5 * (water.density(p_a) + water.density(0.0)) * T * p_a * dt;
  EXPECT_NEAR(r.mass_kg_per_m[0] / inflow, 1.0, 1e-9);
  EXPECT_LT(r.mass_kg_per_m[0], water.density_kg_per_m3 * w * L) << "partly empty";
  const double total = std::accumulate(r.mass_kg_per_m.begin(), r.mass_kg_per_m.end(), 0.0);
  EXPECT_NEAR(total / (mass[1] + mass[2] + dt * q0 * water.density_kg_per_m3), 1.0, 1e-13);
}

// Pressure diffusion from a line source in a long rigid slot of opening w (p << K_f, so the
// storage is linear): c dp/dt = k d2p/dx2 with c = w / K_f, k = w^3 / (12 mu) and the flux
// Q0 / 2 into each side; the source's pressure is p(0, t) = Q0 sqrt(t / (pi k c)) (Carslaw &
// Jaeger §2.9, constant flux into a half-space). Cells of h = 2 mm against the diffusion length
// sqrt(D t) = 0.29 m: the finite volumes' error is second order, (h / sqrt(D t))^2 ~ 5e-5;
// backward Euler's is first order, about dt / (4 t) = 6e-4 for a sqrt(t) growth over 400 steps
// (measured 3.2e-4 .. 4.2e-4 at the three points): 1e-3.
TEST(CubicLawStep, PressureFromALineSourceDiffusesAsTheAnalyticSolution) {
  const double w = 1e-4, a = 1.0;
  const auto walls = straight_crack(1000, a, [&](double) { return w; });
  CrackNetwork net = build_crack_network(walls);
  for (CrackCell& c : net.cells) c.opening_m = w;  // the tip elements too: a uniform slot
  FluidProperties fluid;
  fluid.bulk_modulus_pa = 1e8;
  std::vector<double> mass(net.cells.size()), p(net.cells.size(), 0.0);
  for (std::size_t i = 0; i < mass.size(); ++i) mass[i] = fluid.density_kg_per_m3 * w * net.cells[i].length_m;
  const double q0 = 1e-6, t_end = 1e-3;
  const int steps = 400;
  for (int k = 0; k < steps; ++k) {
    const FlowStepResult r = cubic_law_step(net, fluid, mass, p, q0, t_end / steps, k);
    mass = r.mass_kg_per_m, p = r.pressure_pa;
  }
  const double k = w * w * w / (12 * fluid.viscosity_pa_s), c = w / fluid.bulk_modulus_pa, D = k / c;
  const auto exact = [&](double x) {
    const double F = 0.5 * q0, s = std::sqrt(D * t_end);
    return 2 * F * std::sqrt(t_end / (M_PI * k * c)) * std::exp(-x * x / (4 * s * s)) - F * x / k * std::erfc(x / (2 * s));
  };
  for (std::size_t i : {std::size_t(500), std::size_t(550), std::size_t(600)}) {
    const double x = std::abs(net.cells[i].x);
    EXPECT_NEAR(p[i] / exact(x), 1.0, 1e-3) << "x = " << x;
  }
}

protocol::Configure configure_with(const std::string& extra = "") {
  protocol::Configure c;
  c.scene = "injection_rate_m2_per_s = 1e-6\ndensity_kg_per_m3 = 1000\nviscosity_m2_per_s = 1e-6\n"
            "bulk_modulus_pa = 1e7\ninitial_pressure_pa = 1000\n" + extra;
  c.dt_s = 1e-4;
  return c;
}

protocol::Advance window(std::uint64_t step, const protocol::WallMesh& walls, double dt = 1e-4, std::uint32_t n = 5) {
  protocol::Advance a;
  a.step = step;
  a.t_start_s = step * dt * n;
  a.dt_s = dt;
  a.n_steps = n;
  a.input.wall_mesh = walls;
  return a;
}

double scalar(const protocol::Diagnostics& d, const std::string& name) {
  for (const auto& s : d.scalars)
    if (s.name == name) return s.value;
  ADD_FAILURE() << "no scalar " << name;
  return NAN;
}

// Walls opening at a rate, the crack growing by an element each window (new cells start empty):
// the fluid's mass equals the initial mass plus the injected mass to round-off (1e-12 of the
// crack's mass).
TEST(LubricationFluid, TheMassBalanceHoldsToRoundOffAsWallsMoveAndTheCrackGrows) {
  LubricationFluid fluid;
  fluid.configure(configure_with());
  for (std::uint64_t step = 0; step < 6; ++step) {
    const int elements = 6 + 2 * static_cast<int>(step);
    const double a = 0.01 * elements;
    const auto walls = straight_crack(elements, a, [&](double x) { return 1e-4 * (1 - x * x / (a * a)) + 1e-5 * step; },
                                      [](double) { return 1e-5 / 5e-4; });
    const auto r = fluid.advance(window(step, walls));
    const double injected = scalar(r.diagnostics, "injected_m2");
    EXPECT_NEAR(scalar(r.diagnostics, "mass_balance_error_m2") / scalar(r.diagnostics, "fracture_volume_m2"), 0.0, 1e-12)
        << "step " << step;
    EXPECT_NEAR(injected, 1e-6 * 5e-4 * (step + 1), 1e-18);
    // Conservative loads: the nodal forces of each face sum to p L n (zero net force on a
    // symmetric crack, equal and opposite on its faces).
    double fy = 0;
    for (const auto& f : r.output.wall_loads->nodal_forces) fy += f.fy;
    EXPECT_NEAR(fy, 0.0, 1e-9 * std::abs(scalar(r.diagnostics, "injection_pressure_pa")));
  }
}

// The fluid at the start is the first walls' volume at the initial pressure, and an implicit
// scheme's later iterations of the first window (Restore, then other walls) start from that
// same fluid: with wider walls the mass is unchanged and the pressure falls (to ~K_f ln(V1/V2)
// below), rather than the fluid refilling the new walls.
TEST(LubricationFluid, TheFirstWindowsIterationsStartFromTheFirstWallsFluid) {
  LubricationFluid fluid;
  fluid.configure(configure_with());
  fluid.checkpoint(1);
  const auto narrow = straight_crack(10, 0.05, [](double x) { return 1e-4 * (1 - x * x / 0.0025); });
  const auto wide = straight_crack(10, 0.05, [](double x) { return 1.1e-4 * (1 - x * x / 0.0025); });
  const auto first = fluid.advance(window(0, narrow));
  fluid.restore(1);
  const auto again = fluid.advance(window(0, wide));
  // Mass: first fill + injected, both times (round-off).
  for (const auto* r : {&first, &again})
    EXPECT_NEAR(scalar(r->diagnostics, "mass_balance_error_m2") / scalar(r->diagnostics, "fracture_volume_m2"), 0.0, 1e-12);
  // The same fluid in 10 % more volume: the pressure drops by K_f ln(1.1) = 9.5e5 Pa, up to
  // the faces' tilt (their normal separation is not exactly 1.1x; ~1e-7) and the viscous
  // gradient of the window's injection (measured 7e-6 in all): 1e-4.
  const double drop = scalar(first.diagnostics, "mean_pressure_pa") - scalar(again.diagnostics, "mean_pressure_pa");
  EXPECT_NEAR(drop / (1e7 * std::log(1.1)), 1.0, 1e-4);
}

TEST(LubricationFluid, RestoringACheckpointRepeatsTheWindowBitForBit) {
  LubricationFluid fluid;
  fluid.configure(configure_with());
  const auto walls = straight_crack(10, 0.05, [](double x) { return 1e-4 * (1 - x * x / 0.0025); });
  fluid.advance(window(0, walls));
  fluid.checkpoint(7);
  const auto first = fluid.advance(window(1, walls));
  fluid.advance(window(2, walls));
  fluid.restore(7);
  const auto again = fluid.advance(window(1, walls));
  ASSERT_EQ(first.output.wall_loads->segments.size(), again.output.wall_loads->segments.size());
  for (std::size_t s = 0; s < first.output.wall_loads->segments.size(); ++s)
    EXPECT_EQ(first.output.wall_loads->segments[s].pressure_pa, again.output.wall_loads->segments[s].pressure_pa);
  EXPECT_THROW(fluid.restore(8), std::runtime_error);
}

TEST(LubricationFluid, ARestartFileContinuesTheRunBitForBitInANewParticipant) {
  const auto walls = straight_crack(10, 0.05, [](double x) { return 1e-4 * (1 - x * x / 0.0025); });
  LubricationFluid a;
  a.configure(configure_with());
  a.advance(window(0, walls));
  const std::string path = testing::scratch_dir("lubrication_restart") + "/fluid.state";
  a.write_restart(path);
  const auto expected = a.advance(window(1, walls));
  LubricationFluid b;
  b.configure(configure_with());
  b.read_restart(path);
  const auto got = b.advance(window(1, walls));
  for (std::size_t s = 0; s < expected.output.wall_loads->segments.size(); ++s)
    EXPECT_EQ(expected.output.wall_loads->segments[s].pressure_pa, got.output.wall_loads->segments[s].pressure_pa);
  EXPECT_EQ(scalar(expected.diagnostics, "mass_balance_error_m2"), scalar(got.diagnostics, "mass_balance_error_m2"));
}

TEST(LubricationFluid, RefusesAMissingWallMeshAnInjectionPointOffTheCrackAndBadKeys) {
  LubricationFluid fluid;
  fluid.configure(configure_with());
  protocol::Advance no_walls = window(0, straight_crack(4, 0.05, [](double) { return 1e-4; }));
  no_walls.input.wall_mesh.reset();
  EXPECT_THROW(fluid.advance(no_walls), std::runtime_error);
  auto far = straight_crack(4, 0.05, [](double) { return 1e-4; });
  far.injection_points[0] = {1.0, 0.0};
  try {
    fluid.advance(window(0, far));
    ADD_FAILURE() << "an injection point 0.95 m off the crack was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the crack does not reach it"), std::string::npos) << e.what();
  }
  LubricationFluid other;
  EXPECT_THROW(other.configure(configure_with("viscosity_pa_s = 1e-3\n")), std::exception);  // both viscosities
  protocol::Configure negative = configure_with();
  negative.scene = "injection_rate_m2_per_s = -1\n";
  EXPECT_THROW(other.configure(negative), std::exception);
}

}  // namespace
}  // namespace hydrofrac::lubrication
