// The paper's 5.2-5.4 scenes at their configured size, decided from the crack path.
// discontinuity_* and inclusions run the scene file without its [fluid] section, under a
// uniform crack pressure rising at 4 kPa/s from the notch's priming pressure: the toughness
// regime's limit (zero viscosity, so the fluid pressure is uniform), with the solid process
// under the real coupler. granite runs as it is (its pressure rises steadily; no fluid).
// What decides the path — strengths and toughness of matrix, discontinuity, contacts,
// minerals, and the mesh — is each scene's own.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <tuple>
#include <algorithm>

#include "support/crack_paths.hpp"
#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

// configs/<name>.toml without its fluid, under a rising pressure, for end_s seconds.
std::string read_scene(const std::string& name) { return read_config(name + ".toml"); }

std::unique_ptr<Subprocess> start(const std::string& scene, const std::string& dir) {
  std::ofstream(dir + "/scene.toml") << scene;
  return std::make_unique<Subprocess>(
      std::vector<std::string>{bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5", "-q"},
      dir + "/coupler.log");
}

// configs/<name>.toml without its fluid, under a rising pressure, for end_s seconds.
std::unique_ptr<Subprocess> start_dry(const std::string& name, const std::string& dir, double end_s) {
  std::string scene = read_scene(name);
  scene = scene.substr(0, scene.find("\n[fluid]"));
  scene = replace_all(scene, "start_in_equilibrium = true", "start_in_equilibrium = true\npressure_rate_pa_per_s = 4000.0");
  scene = replace_all(scene, "end_time_s = 3.0", "end_time_s = " + std::to_string(end_s));
  return start(scene, dir);
}

void expect_completed(Subprocess& run) {
  const auto code = run.wait_for(300);
  ASSERT_TRUE(code.has_value()) << run.output();
  ASSERT_EQ(*code, 0) << run.output();
}

double last(const H5Reader& h5, const std::string& column) { return h5.column(column).back(); }

// The LB's mass balance over the run: injected = change of the volume the cells hold + stored by
// compression + error, the error at every window within 1e-9 of the fluid volume then (round-off
// over 1 500 windows; measured 1.7e-12 in both scenes, docs/fluid.md "Mass balance"). Before the
// crossed faces and the overlap were traced it was 0.06 % and 0.01 %. The walls' overlap at the
// junctions (their summed areas less the cells' volume) is held to what is documented: never
// negative, below 0.1 % (measured 4.0e-4 and 8.8e-5).
void expect_mass_balance_as_documented(const H5Reader& h5) {
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  const auto volume = h5.column("history/fluid/lattice_volume_m2");
  const auto overlap = h5.column("history/fluid/wall_overlap_m2");
  double worst = 0, most_overlap = 0;
  for (std::size_t i = 0; i < error.size(); ++i) {
    const double relative = std::abs(error[i]) / volume[i];
    ASSERT_TRUE(std::isfinite(relative)) << "window " << i << ": error " << error[i] << ", volume " << volume[i];
    worst = std::max(worst, relative);
    EXPECT_GE(overlap[i], -1e-9 * volume[i]) << "window " << i;
    most_overlap = std::max(most_overlap, overlap[i] / volume[i]);
  }
  EXPECT_LT(worst, 1e-9) << "largest |mass balance error| / fluid volume";
  EXPECT_LT(most_overlap, 1e-3) << "largest walls' overlap / fluid volume";
}

TEST(PaperScenes, WeakDiscontinuityCapturesTheCrackAndAStrongOneIsCrossed) {
  // Discontinuities at x = +-0.08 m, |y| <= 0.06 m; 2.5 mm elements; openings ~6 mm.
  const std::string weak_dir = scratch_dir("discontinuity_weak"), strong_dir = scratch_dir("discontinuity_strong");
  auto weak = start_dry("discontinuity_weak", weak_dir, 0.5);
  auto strong = start_dry("discontinuity_strong", strong_dir, 0.5);
  expect_completed(*weak);
  expect_completed(*strong);
  // Weak: the same outcome as with the fluid (crack_paths.hpp: along both discontinuities to
  // within two elements of their ends, nothing beyond them on the axis, opened over their length).
  const H5Reader w(weak_dir + "/run.h5"), s(strong_dir + "/run.h5");
  expect_capture_by_both_weak_discontinuities(w);
  // Strong: crossed on both sides, not turned into (crack_paths.hpp; the discontinuity opened at
  // the crossing only: measured 0.03 m of it).
  expect_crossing_of_both_strong_discontinuities(s);
}

TEST(PaperScenes, CrackGoesAroundStiffInclusionsAlongTheirContacts) {
  // Inclusions of radius 0.02 m at x = +-0.085 m on the path.
  const std::string dir = scratch_dir("inclusions");
  auto run = start_dry("inclusions", dir, 0.5);
  expect_completed(*run);
  H5Reader h5(dir + "/run.h5");
  EXPECT_EQ(last(h5, "history/solid/crack_by_law_m/inclusion"), 0.0) << "no interface element inside an inclusion";
  // To pass an inclusion along its contact the crack runs from the pole facing it to the far
  // one on at least one side: half the contact, less an element (2.5 mm) at each pole — for both
  // inclusions, half of all contact facets less four elements (measured 0.19 of 0.25 m).
  const double contact = last(h5, "history/solid/crack_by_law_m/contact");
  const double contact_total = last(h5, "history/solid/facets_by_law_m/contact");
  EXPECT_GT(contact, 0.5 * contact_total - 4 * 0.0025)
      << "the crack follows the contacts (" << contact << " of " << contact_total << " m)";
  const auto xy = last_crack_nodes(h5);
  for (double side : {1.0, -1.0})
    EXPECT_GT(count_nodes(xy, side, 0.085 + 0.02, 1.0, 0.0, 1.0), 0) << "past the inclusion, side " << side;
}

// The coupled scenes as they are — coupler, solid and the LB fluid — for their 3 s: the paper's
// outcome early, with the fluid in the crack (about 30 s and 18 s alone on 2 cores).
TEST(PaperScenes, WithTheLbFluidAWeakDiscontinuityCapturesTheCrack) {
  const std::string dir = scratch_dir("discontinuity_weak_lb");
  auto run = start(replace_all(read_scene("discontinuity_weak"), "output_interval_s", "fields = false\noutput_interval_s"), dir);
  expect_completed(*run);
  const H5Reader h5(dir + "/run.h5");
  expect_capture_by_both_weak_discontinuities(h5);  // measured: 0.24 m opened, |y| up to 0.061 m
  expect_mass_balance_as_documented(h5);
}

TEST(PaperScenes, WithTheLbFluidTheCrackDeflectsAlongAnInclusionsContact) {
  // Inclusions of radius r = 0.02 m at x = +-0.085 m on the path. In 3 s the crack reaches the
  // right inclusion only (the Gmsh mesh is not symmetric; docs/results.md): no element inside
  // an inclusion, and the crack runs along the contact over at least a quarter of the
  // circumference, pi r / 2 = 0.031 m (measured 0.079 m); the left tip grows too.
  const std::string dir = scratch_dir("inclusions_lb");
  auto run = start(replace_all(read_scene("inclusions"), "end_time_s = 3.0", "end_time_s = 3.0\nfields = false"), dir);
  expect_completed(*run);
  const H5Reader h5(dir + "/run.h5");
  EXPECT_EQ(last(h5, "history/solid/crack_by_law_m/inclusion"), 0.0) << "no interface element inside an inclusion";
  EXPECT_GT(last(h5, "history/solid/crack_by_law_m/contact"), M_PI * 0.02 / 2) << "along the contact";
  // Growth on both sides of the injection point: crack nodes at least two elements (2.5 mm)
  // beyond each end of the notch (|x| = 0.05 m; measured: the left tip at x = -0.062 m).
  const auto xy = last_crack_nodes(h5);
  for (double side : {1.0, -1.0})
    EXPECT_GT(count_nodes(xy, side, 0.05 + 2 * 0.0025, 1.0, 0.0, 1.0), 0) << "grown past the notch, side " << side;
  expect_mass_balance_as_documented(h5);
}

TEST(PaperScenes, GraniteFracturesStartAtBothFlawsRunAlongWeakGrainsAndJoin) {
  // configs/granite.toml as it is (no fluid: the pressure rises steadily, to 24 MPa at 2.4 ms),
  // the image found from the source tree.
  const std::string dir = scratch_dir("granite");
  std::string scene = replace_all(read_scene("granite"), "path = \"configs/granite_minerals.png\"",
                       "path = \"" + std::string(HYDROFRAC_SOURCE_DIR) + "/configs/granite_minerals.png\"");
  auto run = start(scene, dir);
  expect_completed(*run);
  H5Reader h5(dir + "/run.h5");
  const auto groups = h5.column("history/solid/crack_groups");
  EXPECT_EQ(groups.front(), 2.0) << "two separate flaws at the start";
  EXPECT_EQ(groups.back(), 1.0) << "the cracks from the two flaws have joined";

  // Cracks started at both flaws: crack nodes off each flaw's line, within 3 mm of it. A new crack
  // of k elements (h = 0.5 mm) puts about 2k - 1 wall nodes (both faces, one tip) beyond 0.5 mm
  // from its flaw: more than 4 means at least three elements, 1.5 mm, grown at each flaw.
  const auto xy = last_crack_nodes(h5);
  for (const auto& [x0, x1, y] : {std::tuple{-0.007, -0.002, 0.001}, std::tuple{0.002, 0.007, -0.001}}) {
    int grown = 0;
    for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
      const double dx = std::max({x0 - xy[i], 0.0, xy[i] - x1}), dy = xy[i + 1] - y;
      const double d = std::hypot(dx, dy);
      grown += d > 0.5e-3 && d < 3e-3;
    }
    EXPECT_GT(grown, 4) << "new crack at the flaw on y = " << y;
  }

  // The new crack runs on the weak facets (contacts and biotite) more than their share.
  double weak_new = 0, all_new = 0, weak_facets = 0, all_facets = 0;
  for (const char* law : {"quartz", "feldspar", "biotite", "quartz_feldspar_contact", "biotite_contact"}) {
    const auto crack = h5.column(std::string("history/solid/crack_by_law_m/") + law);
    const double facets = h5.column(std::string("history/solid/facets_by_law_m/") + law).back();
    const bool weak = std::string(law) != "quartz" && std::string(law) != "feldspar";
    (weak ? weak_new : all_new) += crack.back() - crack.front();
    (weak ? weak_facets : all_facets) += facets;
  }
  all_new += weak_new;
  all_facets += weak_facets;
  ASSERT_GT(all_new, 0.01);
  EXPECT_GT(weak_new / all_new, weak_facets / all_facets)
      << "crack on contacts and biotite: " << weak_new << " of " << all_new << " m; their facets: " << weak_facets
      << " of " << all_facets << " m";
}

TEST(PaperScenes, PaperKgdParametersStopAtTheMachGuardWithWhatToChange) {
  // configs/kgd.toml has the paper's 5.1 parameters: Q = 7.6e-5 m^2/s through a notch under
  // four 10-um cells wide is close to the lattice's sound speed; the fluid must stop the run
  // early, name the number and what to change, and leave a readable, failed result file.
  const std::string dir = scratch_dir("kgd_paper");
  auto run = start(read_scene("kgd"), dir);
  const auto code = run->wait_for(120);
  ASSERT_TRUE(code.has_value()) << run->output();
  EXPECT_NE(*code, 0);
  const std::string out = run->output();
  EXPECT_NE(out.find("Mach number"), std::string::npos) << out;
  EXPECT_NE(out.find("lower run.dt_s"), std::string::npos) << out;
  H5Reader h5(dir + "/run.h5");
  EXPECT_EQ(h5.string_attribute("status"), "failed");
  EXPECT_LT(h5.number_attribute("failed_at_step"), 1000.0) << "early, not after a long run";
}

}  // namespace
}  // namespace hydrofrac::testing
