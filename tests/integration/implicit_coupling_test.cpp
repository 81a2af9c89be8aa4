// The implicit and parallel schemes through real processes over real ZeroMQ sockets, on the
// reference pair (coupler + compliant slot + reservoir): the answer matches the closed form
// where the explicit scheme cannot run (r = K C / V0 = 1000), the parallel scheme's two
// participants compute concurrently, and the incompressible reservoir holds its volume.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "reference_run.hpp"
#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/reference_problem.hpp"

namespace hydrofrac::testing {
namespace {

// r = 1000; the quasi-static slot (relaxation 1, one sub-step per window).
SceneOptions stiff(const std::string& scheme) {
  SceneOptions o;
  o.bulk_modulus_pa = 2e9;
  o.relaxation = 1.0;
  o.substeps = 1;
  o.end_time_s = 0.5;
  o.dt_s = 5e-3;
  o.coupling_extra = "scheme = \"" + scheme + "\"\nacceleration = \"iqn-ils\"\nwalls_limit = 1e-6\nloads_limit = 1e-6\n";
  return o;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

// The implicit step's leading-order time error (ReferenceProblem::implicit_time_error, the
// bound of tests/unit/coupler/implicit_schemes_test.cpp): 1.5 times it plus the iteration's
// limit of 1e-6.
double bound(double bulk_modulus_pa, double dt, double T) {
  ReferenceProblem ref;
  ref.bulk_modulus_pa = bulk_modulus_pa;
  return 1.5 * ref.implicit_time_error(dt, T) + 1e-6;
}

TEST(ImplicitCoupling, SerialIqnIlsMatchesTheClosedFormAtRatioThousandOverTcp) {
  const SceneOptions o = stiff("serial-implicit");
  const CouplerRun run = run_coupler(scratch_dir("implicit_serial"), o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result_path);
  EXPECT_EQ(h5.string_attribute("status"), "completed");
  // Measured 2.49e-6 against the bound 4.7e-6.
  EXPECT_LT(max_pressure_error(run.result_path, o.bulk_modulus_pa), bound(o.bulk_modulus_pa, o.dt_s, o.end_time_s));
  const auto iterations = h5.column("history/coupler/iterations");
  EXPECT_LE(mean(iterations), 8.0);
  for (double c : h5.column("history/coupler/converged")) EXPECT_EQ(c, 1.0);
  for (double m : h5.column("history/coupler/loads_residual")) EXPECT_LE(m, 1e-6);
}

TEST(ImplicitCoupling, ParallelIqnIlsMatchesTheClosedFormWithBothSolversAtOnce) {
  const SceneOptions o = stiff("parallel-implicit");
  const CouplerRun run = run_coupler(scratch_dir("implicit_parallel"), o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_LT(max_pressure_error(run.result_path, o.bulk_modulus_pa), bound(o.bulk_modulus_pa, o.dt_s, o.end_time_s));
  H5Reader h5(run.result_path);
  EXPECT_LE(mean(h5.column("history/coupler/iterations")), 8.0);
}

TEST(ImplicitCoupling, ParallelExplicitMatchesTheClosedFormAtRatioHalf) {
  SceneOptions o;
  o.relaxation = 1.0;
  o.substeps = 1;
  o.coupling_extra = "scheme = \"parallel-explicit\"\n";
  const CouplerRun run = run_coupler(scratch_dir("parallel_explicit"), o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // Both sides lag one window: twice the serial explicit scheme's leading-order error
  // (dt / 2) p'(0) / p(T) (1.1e-3 here; implicit_schemes_test.cpp), 2.2e-3 (measured 2.20e-3);
  // the tolerance is 1.5 times that.
  const ReferenceProblem ref;
  const double rate0 = ref.bulk_modulus_pa * ref.injection_rate_m2_per_s / (1e-3 + ref.bulk_modulus_pa * 5e-10);
  EXPECT_LT(max_pressure_error(run.result_path), 1.5 * 2 * 0.5 * o.dt_s * rate0 / ref.pressure_pa(o.end_time_s));
}

TEST(ImplicitCoupling, ExplicitSchemeOnAStiffFluidStopsNamingTheInstability) {
  SceneOptions o = stiff("serial-explicit");
  o.coupling_extra = "";
  const CouplerRun run = run_coupler(scratch_dir("explicit_stiff"), o);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("added-compliance instability"), std::string::npos) << run.output;
  H5Reader h5(run.result_path);
  EXPECT_EQ(h5.string_attribute("status"), "failed");
}

TEST(ImplicitCoupling, IncompressibleReservoirHoldsItsVolumeUnderSerialImplicit) {
  SceneOptions o = stiff("serial-implicit");
  o.fluid_executable = "hydrofrac-incompressible-reservoir";
  o.coupling_extra = "scheme = \"serial-implicit\"\nacceleration = \"iqn-ils\"\nwalls_limit = 1e-9\nloads_limit = 1e-9\n";
  const CouplerRun run = run_coupler(scratch_dir("implicit_incompressible"), o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result_path);
  const auto t = h5.column("history/time_s");
  const auto p = h5.column("history/fluid/pressure_pa");
  const auto volume_error = h5.column("history/fluid/volume_error");
  for (std::size_t i = 0; i < t.size(); ++i) {
    // V = V0 + C p = V0 + Q t: p = Q t / C exactly. An accepted window's pressure y is within
    // |y - x| <= 1e-9 |y| (the loads limit) of the fixed point, so within 1e-9 of p(T)
    // (measured 4.9e-12); its volume misses the target by |y - x| / K_c <= 4.5e-13 relative
    // (measured 2.2e-15, round-off of the enclosed area).
    EXPECT_NEAR(p[i], 1e-3 * t[i] / 5e-10, 1e-9 * 1e-3 * t.back() / 5e-10) << "t = " << t[i];
    EXPECT_LT(std::abs(volume_error[i]), 4.5e-13);
  }
}

TEST(ImplicitCoupling, TheLbFluidOnAGrowingCrackConvergesUnderSerialIqnIls) {
  // The real solvers: kgd_verification (1 mm, the gel's real density, no load relaxation, the
  // 1 m square: support/kgd_comparison.hpp says why) with
  // its stiff LB (p / K about 0.1) for 0.01 s under serial-implicit IQN-ILS, inserting
  // elements inside the span. The fluid's answer is a continuous function of the walls (its
  // mass follows them through partial cells), so the iteration converges; before, a cell
  // switching in or out from one iteration to the next made it a step function and windows
  // stalled (docs/coupling.md). Goal of docs/coupling.md: at most 8 iterations per window on
  // average; measured 4.3 over 0.02 s (one start-up window at the limit of 30).
  std::string scene = implicit_kgd_verification_scene(0.01);
  const auto off = scene.find("fields = false");
  ASSERT_NE(off, std::string::npos);
  scene.replace(off, 14, "fields = true");  // the field files are checked at the end
  const std::string result = run_to_result(scene, "implicit_lb_kgd", kLongestRunWaitS);
  H5Reader h5(result);
  const auto iterations = h5.column("history/coupler/iterations");
  const auto converged = h5.column("history/coupler/converged");
  const auto inserted = h5.column("history/solid/inserted");
  const auto stiffness = h5.column("history/fluid/compressibility_ratio");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  const auto injected = h5.column("history/fluid/injected_m2");
  const auto volume = h5.column("history/fluid/fracture_volume_m2");
  ASSERT_GE(iterations.size(), 60u);
  EXPECT_LE(mean(iterations), 8.0);
  // The start-up (the notch at rest meeting the first injected fluid) may take max_iterations;
  // after the first 10 windows every window converges.
  for (std::size_t i = 10; i < converged.size(); ++i) EXPECT_EQ(converged[i], 1.0) << "window " << i;
  EXPECT_GT(std::accumulate(inserted.begin(), inserted.end(), 0.0), 0.0) << "no insertion inside the span";
  EXPECT_GT(*std::max_element(stiffness.begin(), stiffness.end()), 0.05) << "the LB is not stiff here";
  // The balance is exact to round-off, as in tests/integration/coupled_kgd_test.cpp.
  for (std::size_t i = 0; i < error.size(); ++i)
    EXPECT_LT(std::abs(error[i]), 1e-9 * (injected[i] + volume[i])) << "window " << i;
  // Each solver's field file holds one snapshot per output window, the accepted state's, not
  // one per coupling iteration (deferred_snapshot.hpp; before: 4-5 at each output time).
  auto snapshots = [](const H5Reader& file, const std::string& group) {
    std::size_t n = 0;
    while (file.exists(group + std::string(6 - std::to_string(n).size(), '0') + std::to_string(n))) ++n;
    return n;
  };
  const std::size_t walls = snapshots(h5, "fields/walls/");
  const std::string dir = result.substr(0, result.rfind('/'));
  ASSERT_GT(walls, 10u);
  // The coupler's crack snapshots and the solid's start with the initial state; the fluid's
  // start at the first output.
  EXPECT_EQ(snapshots(H5Reader(dir + "/run.fluid.h5"), "fields/"), walls - 1);
  EXPECT_EQ(snapshots(H5Reader(dir + "/run.solid.h5"), "fields/"), walls);
}

TEST(ImplicitCoupling, RockAndWaterAtAValidLbStepStayStableUnderSerialIqnIls) {
  // configs/kgd_rock.toml (the paper's 5.1: E 5 GPa, sigma 1 MPa, water, LB dx 10 um at
  // dt = "auto", p / K ~ 0.1) for its first 0.2 ms: 35 windows of 100 LB steps, the notch at
  // rest under 0.65 MPa below breakdown. The plain serial-explicit scheme diverges here within
  // milliseconds (the implicit-coupling issue measured the pressure swinging between -1.8 and
  // +5.2 MPa); serial-implicit IQN-ILS converges every window in a few iterations (measured:
  // 3-5), the pressure stays positive, the crack grows only at its tips and symmetrically, and
  // the fluid's mass balance is exact. The 5 ms run is in docs/coupling.md.
  std::string scene = replace_all(read_config("kgd_rock.toml"), "end_time_s = 5.0e-3          # 86 603 LB steps, 867 windows",
                                  "end_time_s = 2.0e-4\nfields = false");
  H5Reader h5(run_to_result(scene, "implicit_rock", kLongestRunWaitS));
  // The step the fluid chose and the coupler ran: p_max / K = 0.1 at the scene's expected
  // 1 MPa, K = rho dx^2 / (3 dt^2) (DESIGN §6), for water on 10 um cells.
  const double dt = 1e-5 * std::sqrt(1000 * 0.1 / (3 * 1.0e6));
  EXPECT_NEAR(h5.number_attribute("dt_s"), dt, 1e-12 * dt);
  const auto iterations = h5.column("history/coupler/iterations");
  const auto converged = h5.column("history/coupler/converged");
  const auto pressure = h5.column("history/fluid/injection_pressure_pa");
  const auto stiffness = h5.column("history/fluid/compressibility_ratio");
  const auto inserted = h5.column("history/solid/inserted");
  const auto error = h5.column("history/fluid/mass_balance_error_m2");
  const auto injected = h5.column("history/fluid/injected_m2");
  const auto volume = h5.column("history/fluid/fracture_volume_m2");
  ASSERT_GE(iterations.size(), 34u);
  EXPECT_LE(mean(iterations), 8.0);
  for (std::size_t i = 0; i < converged.size(); ++i) EXPECT_EQ(converged[i], 1.0) << "window " << i;
  // A stiff fluid: the LB's bulk modulus about ten times the crack pressure (r = K / p).
  EXPECT_GT(*std::min_element(stiffness.begin(), stiffness.end()), 0.05);
  // Stable: the pressure positive and bounded. Measured 0.75-0.87 MPa (the priming 0.65 MPa, the
  // LB's acoustic start-up and what injection adds); the bounds 0.5x-2x the priming are a
  // stability check, not an accuracy one: the diverging explicit run swung from -1.8 to
  // +5.2 MPa. And the crack grows only at its tips —
  // the cohesive zone forms at the sharp notch (measured: one element per tip and window for 13
  // windows, then arrest): the last crack snapshot lies on the notch axis, symmetric about the
  // injection point to one element (1 mm).
  for (std::size_t i = 0; i < pressure.size(); ++i) {
    EXPECT_GT(pressure[i], 0.5 * 6.5e5) << "window " << i;
    EXPECT_LT(pressure[i], 2.0 * 6.5e5) << "window " << i;
  }
  const CrackExtent crack = last_crack_extent(h5);
  EXPECT_GT(std::accumulate(inserted.begin(), inserted.end(), 0.0), 0.0) << "the cohesive zone did not form";
  EXPECT_LT(crack.y_abs, 1e-4) << "the crack left the notch axis";
  EXPECT_NEAR(crack.x_max, -crack.x_min, 1e-3) << "an asymmetric crack";
  for (std::size_t i = 0; i < error.size(); ++i)
    EXPECT_LT(std::abs(error[i]), 1e-9 * (injected[i] + volume[i])) << "window " << i;
}

}  // namespace
}  // namespace hydrofrac::testing
