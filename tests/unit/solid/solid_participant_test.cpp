// The solid participant in-process: a notch under rising prescribed pressure grows along its
// own line, symmetrically, once the pressure is high enough; wall meshes are closed and
// oriented; checkpoint/restore returns to the same state through insertions; a DR step above
// the stable one is refused at Configure with both numbers.
#include "hydrofrac/solid/solid_participant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "hydrofrac/messages/wall_geometry.hpp"
#include "support/bitwise_equal.hpp"
#include "support/notch_growth_bounds.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::solid {
namespace {

// The [solid] section of configs/notch_growth.toml, read from the file.
std::string notch_section() {
  std::ifstream in(std::string(HYDROFRAC_SOURCE_DIR) + "/configs/notch_growth.toml");
  std::stringstream text;
  text << in.rdbuf();
  const auto scene = protocol::SceneTable::parse(text.str(), "notch_growth.toml");
  return scene.section("solid").to_toml();
}

constexpr std::uint32_t kWindowId = 4;

protocol::Configure configure_request(double dt, std::uint32_t substeps) {
  return {notch_section(), 0, dt, substeps, 1, 0.1, 5};
}

// The message of the Error a fresh participant's Configure refuses `c` with ("" and a failure
// where it accepts it: `what` names what was accepted).
template <class Error>
std::string refusal(const protocol::Configure& c, const std::string& what) {
  SolidParticipant solid;
  try {
    solid.configure(c);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << what << " was accepted";
  return "";
}

double scalar(const protocol::Diagnostics& d, const std::string& name) {
  for (const auto& s : d.scalars)
    if (s.name == name) return s.value;
  throw std::runtime_error("no scalar " + name);
}

protocol::Advance step(std::uint64_t k, double dt, std::uint32_t substeps) {
  protocol::Advance a;
  a.step = k;
  a.t_start_s = k * dt;
  a.dt_s = dt;
  a.n_steps = 1;
  a.substeps = substeps;
  a.tolerance = 1.0;
  return a;
}

TEST(SolidParticipant, NotchGrowsAlongItsLineSymmetricallyUnderRisingPressure) {
  SolidParticipant solid;
  const double dt = 1e-3;
  const protocol::Ack ack = solid.configure(configure_request(dt, 500));
  ASSERT_TRUE(ack.output.wall_mesh.has_value());
  double length = 0, first_growth_pressure = -1;
  for (std::uint64_t k = 0; k < 60; ++k) {
    const protocol::AdvanceResult r = solid.advance(step(k, dt, 500));
    const double l = scalar(r.diagnostics, "crack_length_m");
    EXPECT_GE(l, length - 1e-12) << "the crack shrank at step " << k;
    if (l > 0.2 + 1e-9 && first_growth_pressure < 0) first_growth_pressure = scalar(r.diagnostics, "crack_pressure_pa");
    length = l;
  }
  ASSERT_GT(length, 0.25) << "the notch (0.2 m) did not grow";
  // The crack grows between the exact tip stress's bound and the strength
  // (tests/support/notch_growth_bounds.hpp: 0.28 .. 1 MPa for a = 0.1 m, h = 0.01 m). Measured
  // 0.82 MPa, above the LEFM breakdown K_Ic / sqrt(pi a) = 0.58 MPa: the insertion lag.
  const testing::PressureBracket bracket = testing::first_break_pressure(0.1, 0.01, 1e6);
  EXPECT_GT(first_growth_pressure, bracket.lower_pa);
  EXPECT_LE(first_growth_pressure, bracket.upper_pa);
  // Every interface of the connected crack lies on y = 0, and the crack is symmetric in x.
  const SolidModel& m = solid.model();
  double left = 0, right = 0;
  for (int i : solid.connected_interfaces()) {
    const auto o = m.topology().facets()[m.interfaces()[i].facet].origin_nodes;
    const Vec2 &p = m.mesh().nodes[o[0]], &q = m.mesh().nodes[o[1]];
    EXPECT_NEAR(p.y(), 0.0, 1e-12);
    EXPECT_NEAR(q.y(), 0.0, 1e-12);
    left = std::min({left, p.x(), q.x()});
    right = std::max({right, p.x(), q.x()});
  }
  EXPECT_NEAR(left, -right, 1e-9);
}

// notch_growth with [solid.relaxation] mass_scaling, and its stable DR step unscaled (the
// notch's interface elements bind it).
std::string mass_scaled_notch_section() { return notch_section() + "\n[relaxation]\nmass_scaling = true\n"; }
double notch_stable_step() {
  const auto section = protocol::SceneTable::parse(notch_section(), "notch_growth.toml", "solid");
  return build_model(read_solid_scene(section)).model->stable_time_step();
}

TEST(SolidParticipant, MassScalingHoldsADrStepTheNotchsPenaltyWouldRefuse) {
  const double dr_step = 1.2 * notch_stable_step();
  SolidParticipant unscaled;
  EXPECT_THROW(unscaled.configure(configure_request(dr_step, 1)), std::invalid_argument);
  SolidParticipant scaled;
  const protocol::Ack ack = scaled.configure({mass_scaled_notch_section(), 0, dr_step, 1, 1, 0.1, 5});
  const double added = scalar(ack.diagnostics, "added_mass_fraction");
  EXPECT_GT(added, 0);
  EXPECT_LE(added, SolidParticipant::kMaxAddedMassFraction);
  EXPECT_EQ(scalar(ack.diagnostics, "dr_step_s"), dr_step);
}

TEST(SolidParticipant, MassScalingThatWouldScaleTheBulkIsRefusedWithTheNumbers) {
  const std::string msg = refusal<std::runtime_error>({mass_scaled_notch_section(), 0, 10 * notch_stable_step(), 1, 1, 0.1, 5},
                                                      "a DR step 10x the stable one, held by scaling the bulk,");
  EXPECT_NE(msg.find("mass scaling"), std::string::npos) << msg;
  EXPECT_NE(msg.find("coupling.substeps"), std::string::npos) << msg;
}

TEST(SolidParticipant, OnTheThinnedGridTheNotchGrowsAsOnTheStructuredGrid) {
  // generator = "thinned" (thinned_grid.hpp): the same fine rows, the far field's columns
  // merged. The crack must grow as on the structured grid, symmetrically along y = 0.
  struct Run {
    std::vector<double> spans;
    int nodes = 0;
    double left = 0, right = 0;  // the connected crack's ends along x
  };
  auto run = [](bool thinned) {
    SolidParticipant solid;
    protocol::Configure c = configure_request(1e-3, 500);
    if (thinned) c.scene = testing::replace_all(c.scene, "'structured'", "'thinned'");
    solid.configure(c);
    Run out;
    for (std::uint64_t k = 0; k < 60; ++k)
      out.spans.push_back(scalar(solid.advance(step(k, 1e-3, 500)).diagnostics, "crack_span_m"));
    const SolidModel& m = solid.model();
    out.nodes = m.mesh().node_count();
    for (int i : solid.connected_interfaces())
      for (int n : m.topology().facets()[m.interfaces()[i].facet].origin_nodes) {
        EXPECT_NEAR(m.mesh().nodes[n].y(), 0.0, 1e-12) << "off the notch's line";
        out.left = std::min(out.left, m.mesh().nodes[n].x()), out.right = std::max(out.right, m.mesh().nodes[n].x());
      }
    return out;
  };
  const Run s = run(false), t = run(true);
  double worst = 0;
  for (std::size_t k = 0; k < s.spans.size(); ++k) worst = std::max(worst, std::abs(t.spans[k] - s.spans[k]));
  std::printf("[ measured ] nodes: structured %d, thinned %d; span at the end %.4f / %.4f m; largest span difference %.4f m\n",
              s.nodes, t.nodes, s.spans.back(), t.spans.back(), worst);
  EXPECT_LT(t.nodes, s.nodes);
  ASSERT_GT(t.spans.back(), 0.25) << "the notch (0.2 m) did not grow on the thinned grid";
  EXPECT_NEAR(t.left, -t.right, 1e-9) << "asymmetric growth on the thinned grid";
  // Measured: the same span in every window (largest difference 0: the same facets inserted
  // in the same windows; a span is a difference of grid coordinates, so equal to round-off).
  for (std::size_t k = 0; k < s.spans.size(); ++k) EXPECT_NEAR(t.spans[k], s.spans[k], 1e-12) << "window " << k;
}

TEST(SolidParticipant, CohesivePathsCarryLoadUntilStrengthThenJoinTheCrack) {
  // notch_growth with cohesive paths from both notch tips to x = +-0.3 m: 20 facets each get an
  // interface element at Configure. They are not part of the crack (no walls, no pressure)
  // until their accepted traction reaches the strength; then they join it from the tips out,
  // and the wall mesh's topology_version rises each time the walls change.
  protocol::Configure c = configure_request(1e-3, 500);
  c.scene += "\n[[cohesive_path]]\nfrom = [0.1, 0.0]\nto = [0.3, 0.0]\n"
             "\n[[cohesive_path]]\nfrom = [-0.3, 0.0]\nto = [-0.1, 0.0]\n"
             "\n[insertion]\nenabled = false\n";  // the paths alone
  SolidParticipant solid;
  const protocol::Ack ack = solid.configure(c);
  ASSERT_EQ(solid.model().interfaces().size(), 20u + 40u) << "the notch's 20 and the paths' 40";
  EXPECT_EQ(solid.connected_interfaces().size(), 20u);
  EXPECT_EQ(ack.output.wall_mesh->segments.size(), 2u * 20u);
  std::uint64_t version = ack.output.wall_mesh->topology_version;
  double length = 0.2;
  bool joined = false;
  for (std::uint64_t k = 0; k < 60; ++k) {
    const protocol::AdvanceResult r = solid.advance(step(k, 1e-3, 500));
    const std::uint64_t v = r.output.wall_mesh->topology_version;
    const double l = scalar(r.diagnostics, "crack_length_m");
    EXPECT_GE(v, version) << "step " << k;
    EXPECT_EQ(r.output.wall_mesh->segments.size(), 2 * solid.connected_interfaces().size()) << "step " << k;
    if (l > length + 1e-12) {
      EXPECT_GT(v, version) << "the walls grew at step " << k << " without a new topology_version";
      joined = true;
    }
    length = l, version = v;
  }
  EXPECT_TRUE(joined) << "no path interface reached strength by 1.2 MPa";
  // With adaptive insertion off, everything that joined lies on the paths, and every connected
  // path interface has left its penalty branch.
  const SolidModel& m = solid.model();
  for (int i : solid.connected_interfaces()) {
    const auto o = m.topology().facets()[m.interfaces()[i].facet].origin_nodes;
    EXPECT_NEAR(m.mesh().nodes[o[0]].y(), 0.0, 1e-12);
    if (i >= 20) {
      bool softened = false;
      for (const auto& h : m.interfaces()[i].history) softened = softened || h.max_normal_m > 0 || h.failed;
      EXPECT_TRUE(softened) << "interface " << i;
    }
  }
}

TEST(SolidParticipant, ACohesivePathOffTheMeshIsRefusedWithItsEnds) {
  protocol::Configure c = configure_request(1e-3, 500);
  c.scene += "\n[[cohesive_path]]\nfrom = [0.1, 0.0033]\nto = [0.3, 0.0033]\n";
  const std::string msg = refusal<std::exception>(c, "a path on no mesh edge");
  EXPECT_NE(msg.find("the cohesive path from (0.1, 0.0033) to (0.3, 0.0033) lies on no mesh edge"), std::string::npos)
      << msg;
}

// notch_growth's [solid] section under volume control: the Newton solver, and the crack's
// volume rising at Q instead of its pressure.
std::string volume_controlled_section(double rate_m2_per_s, const std::string& traction = "facet",
                                      const std::string& solver = "newton") {
  std::ifstream in(std::string(HYDROFRAC_SOURCE_DIR) + "/configs/notch_growth.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = scene.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) scene.replace(at, from.size(), to);
  };
  replace("executable = \"hydrofrac-solid\"", "executable = \"hydrofrac-solid\"\nsolver = \"" + solver + "\"");
  replace("pressure_rate_pa_per_s = 2.0e7", "volume_rate_m2_per_s = " + std::to_string(rate_m2_per_s));
  replace("[solid.loading]", "[solid.insertion]\nconnected_only = true\ntraction = \"" + traction + "\"\n\n[solid.loading]");
  return protocol::SceneTable::parse(scene, "notch_growth.toml").section("solid").to_toml();
}

TEST(SolidParticipant, VolumeControlHoldsTheCrackVolumeAndFollowsTheGrowthPastThePeak) {
  // Q = 4e-4 m^2/s for 60 windows of 1 ms: to 2.4e-5 m^2, about twice the LEFM breakdown volume
  // 2 pi a^2 p_c / E' = 7e-6 m^2 (a = 0.1 m, p_c = 0.58 MPa).
  const double Q = 4e-4, dt = 1e-3;
  SolidParticipant solid;
  solid.configure({volume_controlled_section(Q), 0, dt, 1, 1, 0.1, 5});
  double peak = 0, length = 0.2, compliance = 0;
  bool fell = false;
  for (std::uint64_t k = 0; k < 60; ++k) {
    const protocol::AdvanceResult r = solid.advance(step(k, dt, 1));
    const double V = scalar(r.diagnostics, "crack_volume_m2"), p = scalar(r.diagnostics, "crack_pressure_pa");
    const double l = scalar(r.diagnostics, "crack_length_m");
    // The constraint holds every window, to the Newton tolerance (1e-8 of V).
    ASSERT_NEAR(V, Q * dt * (k + 1), 1e-8 * V) << "window " << k;
    ASSERT_LE(r.diagnostics.residual, 1e-8) << "window " << k;
    ASSERT_GE(l, length - 1e-12) << "window " << k;
    // Before any growth the notch is linear elastic: p / V is its compliance's inverse, the same
    // in every window (to the solve's tolerance).
    if (l < 0.2 + 1e-9 && scalar(r.diagnostics, "interfaces") == 20) {
      if (compliance == 0) compliance = p / V;
      EXPECT_NEAR(p / V, compliance, 1e-6 * compliance) << "window " << k;
    }
    if (p < peak * (1 - 1e-3) && l > 0.2 + 1e-9) fell = true;
    peak = std::max(peak, p);
    length = l;
  }
  EXPECT_GT(length, 0.3) << "the crack grew under the rising volume";
  EXPECT_TRUE(fell) << "past the peak the pressure falls while the crack grows: what pressure control cannot follow";
}

TEST(SolidParticipant, VolumeControlledGrowthTakesTheExactNewtonStepThroughSoftening) {
  // The tip-force criterion breaks the facet ahead while the tip's process zone softens, so
  // the tangent is indefinite in most growth windows. Under volume control that is still a
  // well-posed step, and with J factorised by a pivoting LU every window converges like Newton
  // (a few iterations per insertion pass). LDL^T without pivoting gave a step that did not
  // even match J (|J du - r| > |r|), and windows stalled at the iteration cap with volume
  // halvings (docs/solid.md, "the Newton stall").
  const double Q = 4e-4, dt = 1e-3;
  std::string section = volume_controlled_section(Q, "tip-force");
  // sigma_max 2 MPa: l_ch = E' phi / sigma^2 = 26 mm = 2.6 elements, a zone over one or two
  // facets, like lefm_prenotch's 2 mm mesh where the stall was found.
  section.replace(section.find("sigma_max_pa = 1000000"), 22, "sigma_max_pa = 2000000");
  SolidParticipant solid;
  solid.configure({section, 0, dt, 1, 1, 0.1, 5});
  double length = 0.2;
  std::uint32_t most = 0;
  for (std::uint64_t k = 0; k < 40; ++k) {
    const protocol::AdvanceResult r = solid.advance(step(k, dt, 1));
    ASSERT_LE(r.diagnostics.residual, 1e-8) << "window " << k;
    const double inserted = scalar(r.diagnostics, "inserted");
    // Newton iterations per equilibrium solved: the window's first and one per insertion pass.
    most = std::max(most, static_cast<std::uint32_t>(r.diagnostics.substeps / (1 + inserted)));
    length = scalar(r.diagnostics, "crack_length_m");
  }
  EXPECT_GT(length, 0.3) << "the crack grew under the rising volume";
  // Measured: at most 6 per solve; without the pivoted LU 121 (window 32: 365 iterations).
  EXPECT_LE(most, 15u) << "iterations per solve: a stalled solve takes 50 (the cap) and halves the volume step";
}

TEST(SolidParticipant, AVolumeControlledRunContinuesFromARestartFileBitForBit) {
  // The restart file carries V0 and its time: the volume keeps rising from where it was, across
  // the growth (windows 20..40 insert facets).
  const double Q = 4e-4, dt = 1e-3;
  const protocol::Configure conf{volume_controlled_section(Q), 0, dt, 1, 1, 0.1, 5};
  const std::string path = testing::scratch_dir("solid_restart_volume") + "/solid.state";
  SolidParticipant original;
  original.configure(conf);
  for (std::uint64_t k = 0; k < 20; ++k) original.advance(step(k, dt, 1));
  original.write_restart(path);
  std::vector<protocol::AdvanceResult> reference, again;
  for (std::uint64_t k = 20; k < 40; ++k) reference.push_back(original.advance(step(k, dt, 1)));
  ASSERT_GT(scalar(reference.back().diagnostics, "crack_length_m"), 0.2 + 1e-9) << "no growth after the restart point";
  // Configured at the restart time (as a coupler may): the file, not Configure, says where the
  // volume's clock started.
  protocol::Configure at_restart = conf;
  at_restart.start_time_s = 20 * dt;
  SolidParticipant restarted;
  restarted.configure(at_restart);
  restarted.read_restart(path);
  for (std::uint64_t k = 20; k < 40; ++k) again.push_back(restarted.advance(step(k, dt, 1)));
  for (std::size_t i = 0; i < reference.size(); ++i)
    EXPECT_TRUE(testing::bitwise_equal(reference[i], again[i])) << "window " << 20 + i;
}

TEST(SolidParticipant, VolumeControlWithoutTheNewtonSolverIsRefused) {
  const std::string section = volume_controlled_section(4e-4, "facet", "dynamic-relaxation");
  const std::string msg = refusal<std::exception>({section, 0, 1e-3, 1, 1, 0.1, 5}, "volume control with dynamic relaxation");
  EXPECT_NE(msg.find("volume_rate_m2_per_s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs solid.solver = \"newton\""), std::string::npos) << msg;
}

TEST(SolidParticipant, MassScalingWithTheNewtonSolverIsRefusedByKey) {
  protocol::Configure conf = configure_request(1e-3, 500);
  conf.scene = "solver = \"newton\"\n" + mass_scaled_notch_section();
  const std::string msg = refusal<protocol::SceneError>(conf, "mass scaling with the Newton solver");
  EXPECT_NE(msg.find("solid.relaxation.mass_scaling"), std::string::npos) << msg;
}

TEST(SolidParticipant, AnUnknownNewtonLinearSolveIsRefusedByName) {
  protocol::Configure conf = configure_request(1e-3, 500);
  conf.scene = "solver = \"newton\"\n" + conf.scene + "\n[newton]\nlinear_solve = \"cholesky\"\n";
  const std::string msg = refusal<std::exception>(conf, "linear_solve = \"cholesky\"");
  EXPECT_NE(msg.find("linear_solve"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"cholesky\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"krylov\""), std::string::npos) << msg;
}

TEST(SolidParticipant, WallMeshIsClosedAndCounterClockwiseAroundTheCrack) {
  SolidParticipant solid;
  solid.configure(configure_request(1e-3, 500));
  protocol::Advance a = step(0, 1e-3, 500);
  a.t_start_s = 0.03;  // 0.6 MPa: open, no growth yet
  const protocol::AdvanceResult r = solid.advance(a);
  const protocol::WallMesh& w = *r.output.wall_mesh;
  // Area enclosed by the walls = the opening integrated along the crack (> 0 only if every
  // segment has the fluid on its left).
  const double area = protocol::enclosed_area(w);
  EXPECT_GT(area, 0);
  const double wellbore = scalar(r.diagnostics, "wellbore_opening_m");
  // Sneddon's profile w = w_c sqrt(1 - x^2/a^2), a = 0.1 m, sampled at the nodes (h = a/10) as
  // the walls are, with the wellbore opening taken at the midpoint of the element next to the
  // injection point as the participant does: this ratio area / (pi/2 w a) is 0.9907. The FEM's
  // profile differs from Sneddon's by the T3 error at h = a/10 (3.9 % at the centre in
  // tests/verification/solid/sneddon_test.cpp): 4 % around the sampled ratio. Measured 0.969.
  const double half = 0.1, h = 0.01;
  auto ellipse = [&](double x) { return std::sqrt(std::max(0.0, 1 - x * x / (half * half))); };
  double sampled = 0;
  for (int i = -10; i < 10; ++i) sampled += 0.5 * h * (ellipse(i * h) + ellipse((i + 1) * h));
  const double ratio = sampled / (M_PI / 2 * half * 0.5 * (ellipse(0) + ellipse(h)));
  EXPECT_NEAR(area / (M_PI / 2 * wellbore * half), ratio, 0.04);
  // Every node appears in exactly two segments: the wall is a closed loop.
  std::map<std::uint32_t, int> uses;
  for (const auto& s : w.segments) ++uses[s.n1], ++uses[s.n2];
  for (const auto& [n, count] : uses) EXPECT_EQ(count, 2) << "node " << n;
}

TEST(SolidParticipant, FluidWallPressureActsLikeThePrescribedPressure) {
  // The same 0.5 MPa, once prescribed and once as wall loads on every published segment.
  SolidParticipant prescribed, loaded;
  prescribed.configure(configure_request(1e-3, 500));
  const protocol::Ack ack = loaded.configure(configure_request(1e-3, 500));
  protocol::Advance a = step(0, 1e-3, 500);
  a.t_start_s = 0.025;  // 0.5 MPa at 2e7 Pa/s
  const auto r1 = prescribed.advance(a);
  protocol::Advance b = step(0, 1e-3, 500);
  b.input.wall_loads = protocol::uniform_pressure_loads(*ack.output.wall_mesh, 0.5e6);
  const auto r2 = loaded.advance(b);
  EXPECT_DOUBLE_EQ(scalar(r2.diagnostics, "crack_pressure_pa"), 0.5e6);
  EXPECT_NEAR(scalar(r2.diagnostics, "wellbore_opening_m"), scalar(r1.diagnostics, "wellbore_opening_m"), 1e-12);
}

TEST(SolidParticipant, PrescribedPressurePrimesTheNotchUntilTheFluidWetsIt) {
  // Loads on which no segment is wetted (a closed notch holds no lattice cell) leave the
  // prescribed pressure in charge; once a segment is wetted, the fluid's pressures rule.
  SolidParticipant primed, prescribed;
  const protocol::Ack ack = primed.configure(configure_request(1e-3, 500));
  prescribed.configure(configure_request(1e-3, 500));
  protocol::Advance a = step(0, 1e-3, 500);
  a.t_start_s = 0.025;
  protocol::WallLoads dry = protocol::uniform_pressure_loads(*ack.output.wall_mesh, 0.0);
  for (auto& seg : dry.segments) seg.wetted = false;
  a.input.wall_loads = dry;
  const auto r1 = primed.advance(a);
  a.input.wall_loads.reset();
  const auto r2 = prescribed.advance(a);
  EXPECT_DOUBLE_EQ(scalar(r1.diagnostics, "crack_pressure_pa"), 0.5e6);
  EXPECT_EQ(scalar(r1.diagnostics, "wellbore_opening_m"), scalar(r2.diagnostics, "wellbore_opening_m"));
}

TEST(SolidParticipant, RestoreReplaysInsertionsAndReturnsToTheSavedState) {
  SolidParticipant solid;
  const double dt = 1e-3;
  solid.configure(configure_request(dt, 500));
  for (std::uint64_t k = 0; k < 46; ++k) solid.advance(step(k, dt, 500));
  solid.checkpoint(1);
  const int interfaces = static_cast<int>(solid.model().interfaces().size());
  const protocol::AdvanceResult reference = solid.advance(step(46, dt, 500));
  for (std::uint64_t k = 47; k < 52; ++k) solid.advance(step(k, dt, 500));
  ASSERT_GT(static_cast<int>(solid.model().interfaces().size()), interfaces) << "nothing was inserted to undo";
  solid.restore(1);
  EXPECT_EQ(static_cast<int>(solid.model().interfaces().size()), interfaces);
  const protocol::AdvanceResult again = solid.advance(step(46, dt, 500));
  EXPECT_EQ(scalar(again.diagnostics, "wellbore_opening_m"), scalar(reference.diagnostics, "wellbore_opening_m"));
  EXPECT_EQ(scalar(again.diagnostics, "crack_length_m"), scalar(reference.diagnostics, "crack_length_m"));
  EXPECT_THROW(solid.restore(7), std::runtime_error);
}

TEST(SolidParticipant, AdvanceRestoreAdvanceIsBitForBitIdenticalThroughInsertions) {
  // What an implicit scheme does each iteration: checkpoint, advance some windows (with the
  // fluid's wall loads, inserting as the crack grows), restore, advance the same windows again.
  SolidParticipant solid;
  const double dt = 1e-3;
  const protocol::Ack ack = solid.configure(configure_request(dt, 500));
  protocol::AdvanceResult last;
  for (std::uint64_t k = 0; k < 44; ++k) last = solid.advance(step(k, dt, 500));
  solid.checkpoint(kWindowId);
  auto windows = [&] {
    std::vector<protocol::AdvanceResult> out;
    protocol::WallMesh walls = *last.output.wall_mesh;
    for (std::uint64_t k = 44; k < 52; ++k) {
      protocol::Advance a = step(k, dt, 500);
      a.input.wall_loads = protocol::uniform_pressure_loads(walls, 0.7e6 + 1e4 * static_cast<double>(k));
      out.push_back(solid.advance(a));
      walls = *out.back().output.wall_mesh;
    }
    return out;
  };
  const auto first = windows();
  ASSERT_GT(first.back().output.wall_mesh->segments.size(), last.output.wall_mesh->segments.size())
      << "nothing was inserted in the repeated windows";
  solid.restore(kWindowId);
  const auto again = windows();
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_TRUE(testing::bitwise_equal(first[i], again[i])) << "window " << i;
  (void)ack;
}

TEST(SolidParticipant, KrylovNewtonAdvanceRestoreAdvanceIsBitForBitInRepeatableWindows) {
  // The same with the Newton solver's "krylov" linear solve, whose factorisation is kept across
  // windows: in a window an implicit scheme may repeat it is refreshed at the window's start,
  // so that the answer is a function of the start state and the input, not of what the solver
  // factorised before (the windows before the checkpoint are explicit, and keep theirs).
  protocol::Configure conf = configure_request(1e-3, 500);
  conf.scene = "solver = \"newton\"\n" + conf.scene + "\n[newton]\nlinear_solve = \"krylov\"\n";
  SolidParticipant solid;
  const double dt = 1e-3;
  solid.configure(conf);
  protocol::AdvanceResult last;
  for (std::uint64_t k = 0; k < 30; ++k) last = solid.advance(step(k, dt, 500));
  solid.checkpoint(kWindowId);
  auto windows = [&] {
    std::vector<protocol::AdvanceResult> out;
    protocol::WallMesh walls = *last.output.wall_mesh;
    for (std::uint64_t k = 30; k < 36; ++k) {
      protocol::Advance a = step(k, dt, 500);
      a.repeatable = true;
      a.input.wall_loads = protocol::uniform_pressure_loads(walls, 0.5e6 + 1e4 * static_cast<double>(k));
      out.push_back(solid.advance(a));
      walls = *out.back().output.wall_mesh;
    }
    return out;
  };
  const auto first = windows();
  solid.restore(kWindowId);
  const auto again = windows();
  ASSERT_EQ(first.size(), again.size());
  double products = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_TRUE(testing::bitwise_equal(first[i], again[i])) << "window " << i;
    products += scalar(first[i].diagnostics, "newton_krylov_products");
  }
  EXPECT_GT(products, 0.0) << "GMRES never ran: the test does not test the kept factorisation";
}

// A restart: the state written to a file and read by a new participant (a new process in a
// real run), configured with the same section, continues with the same windows bit for bit —
// through insertions, with DR and with the Newton solver. A file from another section is refused.
void expect_restart_continues_bit_for_bit(const protocol::Configure& conf, const std::string& name, int windows_before,
                                          int windows_after) {
  const double dt = 1e-3;
  const std::string path = testing::scratch_dir("solid_restart_" + name) + "/solid.state";
  auto run = [&](SolidParticipant& solid, std::uint64_t from, std::uint64_t to, protocol::WallMesh walls) {
    std::vector<protocol::AdvanceResult> out;
    for (std::uint64_t k = from; k < to; ++k) {
      protocol::Advance a = step(k, dt, conf.substeps);
      a.input.wall_loads = protocol::uniform_pressure_loads(walls, 0.7e6 + 1e4 * static_cast<double>(k));
      out.push_back(solid.advance(a));
      walls = *out.back().output.wall_mesh;
    }
    return out;
  };
  SolidParticipant original;
  const protocol::Ack ack = original.configure(conf);
  const auto before = run(original, 0, windows_before, *ack.output.wall_mesh);
  original.write_restart(path);
  const auto reference = run(original, windows_before, windows_before + windows_after, *before.back().output.wall_mesh);
  ASSERT_GT(reference.back().output.wall_mesh->segments.size(), before.back().output.wall_mesh->segments.size())
      << "nothing was inserted after the restart point";
  ASSERT_GT(before.back().output.wall_mesh->segments.size(), ack.output.wall_mesh->segments.size())
      << "nothing was inserted before the restart point: no topology to replay";
  SolidParticipant restarted;
  restarted.configure(conf);
  restarted.read_restart(path);
  const auto again = run(restarted, windows_before, windows_before + windows_after, *before.back().output.wall_mesh);
  for (std::size_t i = 0; i < reference.size(); ++i)
    EXPECT_TRUE(testing::bitwise_equal(reference[i], again[i])) << name << ", window " << i << " after the restart";

  SolidParticipant other;
  protocol::Configure edited = conf;
  edited.scene = "# edited\n" + edited.scene;
  other.configure(edited);
  try {
    other.read_restart(path);
    ADD_FAILURE() << "a restart file from another [solid] section was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another [solid] section"), std::string::npos) << e.what();
  }
}

TEST(SolidParticipant, ARestartFileContinuesTheRunBitForBitThroughInsertions) {
  expect_restart_continues_bit_for_bit(configure_request(1e-3, 500), "dr", 48, 6);
  protocol::Configure newton = configure_request(1e-3, 500);
  newton.scene = "solver = \"newton\"\n" + newton.scene;
  expect_restart_continues_bit_for_bit(newton, "newton", 12, 3);
  // "krylov" keeps a factorisation across windows that a restart file does not hold: writing
  // the file drops it in the running solver too, so that both continue alike.
  protocol::Configure krylov = newton;
  krylov.scene += "\n[newton]\nlinear_solve = \"krylov\"\n";
  expect_restart_continues_bit_for_bit(krylov, "krylov", 12, 3);
  // Mass scaling: the restarted run replays the insertions and scales the same masses again.
  const std::uint32_t scaled_substeps = 330;  // a DR step of 3.0e-6 s, 1.04x the notch's stable step
  ASSERT_GT(1e-3 / scaled_substeps, notch_stable_step());
  expect_restart_continues_bit_for_bit({mass_scaled_notch_section(), 0, 1e-3, scaled_substeps, 1, 0.1, 5}, "scaled", 48, 6);
}

TEST(SolidParticipant, NewtonSolverGivesDrsEquilibriaAndGrowsThroughSoftening) {
  // notch_growth under rising pressure, once with DR relaxed to a tight tolerance every window
  // and once with solid.solver = "newton". Before breakdown both are the same static states:
  // equal to DR's tolerance. Past it the quasi-static solver runs the insert-relax loop to the
  // end (pressure control: the crack runs, the opening jumps), through softening elements whose
  // tangent is indefinite — every window still converged.
  protocol::Configure dr_conf = configure_request(1e-3, 500), newton_conf = configure_request(1e-3, 500);
  newton_conf.scene = "solver = \"newton\"\n" + newton_conf.scene;  // a top-level key: before the tables
  SolidParticipant dr, newton;
  dr.configure(dr_conf);
  newton.configure(newton_conf);
  double max_pre_breakdown_difference = 0, modified = 0;
  bool grew = false;
  for (std::uint64_t k = 0; k < 60; ++k) {
    protocol::Advance a = step(k, 1e-3, 500);
    a.until_converged = true;
    a.max_substeps = 400000;
    a.tolerance = 1e-7;
    const auto rn = newton.advance(a);
    EXPECT_LE(rn.diagnostics.residual, 1e-8) << "window " << k;
    grew = grew || scalar(rn.diagnostics, "inserted") > 0;
    modified += scalar(rn.diagnostics, "newton_modified_tangents");
    if (grew) continue;  // DR's pseudo-dynamics grows at its own rate from here: compared before
    const auto rd = dr.advance(a);
    ASSERT_EQ(scalar(rd.diagnostics, "inserted"), 0.0) << "DR inserted before Newton at window " << k;
    const double w = scalar(rd.diagnostics, "wellbore_opening_m");
    if (w > 0) max_pre_breakdown_difference = std::max(max_pre_breakdown_difference,
                                                       std::abs(scalar(rn.diagnostics, "wellbore_opening_m") - w) / w);
  }
  EXPECT_TRUE(grew) << "no growth within 60 windows";
  EXPECT_GT(modified, 0.0) << "softening never made the tangent indefinite";
  // DR stops at a relative residual of 1e-7; its opening is within a few times that of the
  // equilibrium (the notch's lowest mode carries the error): 1e-6, ten times the residual
  // (measured 1.3e-7).
  EXPECT_LT(max_pre_breakdown_difference, 1e-6);
}

TEST(SolidParticipant, OnKgdVerificationsSolidNewtonGivesDrsEquilibrium) {
  // configs/kgd_verification.toml's [solid] (the thinned 1 mm mesh, 11 249 nodes, the gel's
  // real density, mass scaling): both start at rest under the notch's 2 300 Pa (the scene's
  // start_in_equilibrium), then one window at 2 450 Pa; DR relaxed until its relative residual
  // is 1e-7 (~1 min: the 4 m square's lowest mode is slow), Newton to 1e-10.
  std::ifstream in(std::string(HYDROFRAC_SOURCE_DIR) + "/configs/kgd_verification.toml");
  std::stringstream text;
  text << in.rdbuf();
  // Insertion off: at the sharp notch the tip-force traction is at the strength already under
  // the start's 2 300 Pa (both solvers insert the same two facets in the first window, DR after
  // its relaxation, Newton then re-equilibrates: not the same state).
  const std::string scene = testing::replace_all(text.str(), "[solid.insertion]\n", "[solid.insertion]\nenabled = false\n");
  const std::string dr_section = protocol::SceneTable::parse(scene, "kgd_verification.toml").section("solid").to_toml();
  std::string newton_section = "solver = \"newton\"\n" + dr_section;
  const std::string scaling = "[relaxation]\nmass_scaling = true\n";
  ASSERT_NE(newton_section.find(scaling), std::string::npos) << newton_section;
  newton_section.erase(newton_section.find(scaling), scaling.size());
  const double dt = 4e-5;
  SolidParticipant dr, newton;
  dr.configure({dr_section, 0, dt, 1, 1, 0.1, 5});
  const protocol::Ack ack = newton.configure({newton_section, 0, dt, 1, 1, 0.1, 5});
  protocol::Advance a = step(0, dt, 1);
  a.until_converged = true;
  a.max_substeps = 2000000;
  a.tolerance = 1e-7;
  a.input.wall_loads = protocol::uniform_pressure_loads(*ack.output.wall_mesh, 2450.0);
  const auto rd = dr.advance(a), rn = newton.advance(a);
  ASSERT_LE(rd.diagnostics.residual, 1e-7) << "DR did not converge";
  ASSERT_LE(rn.diagnostics.residual, 1e-8);
  // DR's displacement error is about its relative residual (1e-7) where the residual sits in the
  // lowest mode: held to that; measured 2.9e-9 on all three (the residual's share in that mode
  // is small here).
  for (const char* measure : {"wellbore_opening_m", "crack_volume_m2", "max_opening_m"}) {
    const double d = scalar(rd.diagnostics, measure), n = scalar(rn.diagnostics, measure);
    EXPECT_LT(std::abs(n - d), 1e-7 * std::abs(d)) << measure << ": Newton " << n << ", DR " << d;
  }
}

TEST(SolidParticipant, NewtonWithTheKrylovSolveGrowsTheCrackTheDirectSolveGrows) {
  // notch_growth as above with solid.newton.linear_solve = "krylov" (GMRES on a kept
  // factorisation) against "direct" (each tangent factorised): before and through breakdown,
  // and through the first bursts of growth, the same windows converge to the same states
  // within their tolerance and insert the same facets, with far fewer factorisations; where the
  // crack then runs under the prescribed pressure, every window of both still converges.
  protocol::Configure direct_conf = configure_request(1e-3, 500), krylov_conf = configure_request(1e-3, 500);
  direct_conf.scene = "solver = \"newton\"\n" + direct_conf.scene;
  krylov_conf.scene = "solver = \"newton\"\n" + krylov_conf.scene + "\n[newton]\nlinear_solve = \"krylov\"\n";
  SolidParticipant direct, krylov;
  direct.configure(direct_conf);
  krylov.configure(krylov_conf);
  // Until either solve meets an indefinite tangent: the largest relative difference of the
  // wellbore opening, and the factorisations.
  double definite = 0, direct_factorizations = 0, krylov_factorizations = 0, products = 0, inserted = 0;
  int softening_windows = 0;
  for (std::uint64_t k = 0; k < 60; ++k) {
    const protocol::Advance a = step(k, 1e-3, 500);
    const auto rd = direct.advance(a);
    const auto rk = krylov.advance(a);
    EXPECT_LE(rk.diagnostics.residual, 1e-8) << "window " << k;
    EXPECT_LE(rd.diagnostics.residual, 1e-8) << "window " << k;
    inserted += scalar(rk.diagnostics, "inserted");
    products += scalar(rk.diagnostics, "newton_krylov_products");
    if (scalar(rd.diagnostics, "newton_modified_tangents") + scalar(rk.diagnostics, "newton_modified_tangents") > 0)
      ++softening_windows;
    if (softening_windows > 0) continue;
    ASSERT_EQ(scalar(rk.diagnostics, "inserted"), scalar(rd.diagnostics, "inserted")) << "window " << k;
    const double w = scalar(rd.diagnostics, "wellbore_opening_m");
    if (w > 0) definite = std::max(definite, std::abs(scalar(rk.diagnostics, "wellbore_opening_m") - w) / w);
    direct_factorizations += scalar(rd.diagnostics, "newton_factorizations");
    krylov_factorizations += scalar(rk.diagnostics, "newton_factorizations");
  }
  EXPECT_GT(inserted, 100.0) << "the crack did not run within 60 windows";
  EXPECT_GT(softening_windows, 0) << "the run never met softening: the fallback is not tested";
  EXPECT_GT(products, 0.0);
  // Both stop at a relative residual of 1e-8: 1e-6 of the opening, as DR's comparison above
  // (measured 5.5e-10, windows 0-54, 130 facets inserted in the same windows).
  EXPECT_LT(definite, 1e-6);
  // Not compared from the first window with an indefinite tangent on (55: the crack runs, 10-30
  // facets a window): a window's equations then have several equilibria close together, and
  // the two solves, stepping differently (inexact or exact steps, the modified tangent at once
  // or after a line search), converge to different ones and insert different facets from them
  // (measured: 21 against 23 in window 56, 3.6e-6 .. 1e-4 of the opening in earlier versions).
  // Measured 38 against 368 ("krylov" refactorises at insertions, which change the topology).
  EXPECT_LT(krylov_factorizations, 0.2 * direct_factorizations);
}

TEST(SolidParticipant, UnstableDrStepIsRefusedWithBothNumbers) {
  // 2e-4 s, far above the stable step
  const std::string msg = refusal<std::invalid_argument>(configure_request(1e-3, 5), "a DR step of 2e-4 s");
  EXPECT_NE(msg.find("0.0002 s is above the stable step"), std::string::npos) << msg;
  EXPECT_NE(msg.find("raise coupling.substeps to at least"), std::string::npos) << msg;
}

TEST(SolidParticipant, AThinnedGridWithANonPositiveRatioIsRefusedByKey) {
  protocol::Configure c = configure_request(1e-3, 500);
  c.scene = testing::replace_all(c.scene, "generator = 'structured'", "generator = 'thinned'\nthinning = 0");
  const std::string msg = refusal<protocol::SceneError>(c, "thinning = 0");
  EXPECT_NE(msg.find("solid.mesh.thinning"), std::string::npos) << msg;
}

TEST(SolidParticipant, SceneErrorsNameTheKey) {
  protocol::Configure c = configure_request(1e-3, 500);
  c.scene += "\n[[fracture]]\nname = \"bad\"\nsigma_max_pa = -1\nphi_n_j_per_m2 = 1\n";
  const std::string msg = refusal<protocol::SceneError>(c, "sigma_max_pa = -1");
  EXPECT_NE(msg.find("'solid.fracture[1].sigma_max_pa' = -1"), std::string::npos) << msg;
}

TEST(SolidParticipant, AnInitialStressIsReadAndOneOfTheWrongSizeIsRefusedByKey) {
  protocol::Configure c = configure_request(1e-3, 500);
  c.scene = "initial_stress_pa = [-1.0e6, -2.0e6, 0.0]\n" + notch_section();  // top-level: before the tables
  const auto section = protocol::SceneTable::parse(c.scene, "test", "solid");
  EXPECT_EQ(read_solid_scene(section).settings.initial_stress_pa, Eigen::Vector3d(-1.0e6, -2.0e6, 0.0));
  c.scene = "initial_stress_pa = [-1.0e6, -2.0e6]\n" + notch_section();
  const std::string msg = refusal<protocol::SceneError>(c, "a two-component initial stress");
  EXPECT_NE(msg.find("initial_stress_pa"), std::string::npos) << msg;
}

TEST(SolidParticipant, FrontOnlyInsertionWithoutTheConnectedCrackIsRefusedByKey) {
  protocol::Configure c = configure_request(1e-3, 500);
  c.scene += "\n[insertion]\nfront_only = true\n";
  const std::string msg = refusal<protocol::SceneError>(c, "front_only without connected_only");
  EXPECT_NE(msg.find("'solid.insertion.front_only' = true needs 'solid.insertion.connected_only'"), std::string::npos)
      << msg;
}

TEST(SolidParticipant, ATipKinkLimitWithoutFrontOnlyInsertionIsRefusedByKey) {
  protocol::Configure c = configure_request(1e-3, 500);
  c.scene += "\n[insertion]\nconnected_only = true\nmax_tip_kink_deg = 60\n";
  const std::string msg = refusal<protocol::SceneError>(c, "max_tip_kink_deg without front_only");
  EXPECT_NE(msg.find("'solid.insertion.max_tip_kink_deg' limits the turn at the crack's tips: it needs "
                     "'solid.insertion.front_only' = true"),
            std::string::npos)
      << msg;
}

}  // namespace
}  // namespace hydrofrac::solid
