// Three real processes (coupler + reference solid + reference fluid) over real ZeroMQ sockets:
// the coupled answer matches the closed form over tcp and ipc, and the error falls as n_sc or
// the number of steps grows.
#include <gtest/gtest.h>

#include <algorithm>

#include "reference_run.hpp"
#include "support/h5_reader.hpp"
#include "support/reference_problem.hpp"

namespace hydrofrac::testing {
namespace {

// Two checks of different kinds. (1) The run is the serial explicit scheme exactly: its
// pressures equal a march of the scheme done here by hand (reference_run.hpp) to round-off,
// kReplicaRoundOff. (2) The scheme's own error against the closed form is first order:
// at most (1 + K C / V0) dt / T = 3e-3 for dt = 2e-3, T = 1 (the lag of one window in the
// volume rate, amplified by the stiffness ratio r = K C / V0 = 0.5); measured 1.1e-3.
constexpr double kSchemeErrorBound = (1 + 0.5) * 2e-3 / 1.0;

double replica_error_against_closed_form(const SceneOptions& o) {
  const ReferenceProblem ref;
  double worst = 0;
  const auto replica = serial_explicit_replica(o);
  for (std::size_t i = 0; i < replica.size(); ++i) {
    const double t = static_cast<double>(i + 1) * o.dt_s * o.window;
    worst = std::max(worst, std::abs(replica[i].pressure_pa - ref.pressure_pa(t)) / ref.pressure_pa(o.end_time_s));
  }
  return worst;
}

void expect_matches_closed_form(const SceneOptions& o, const std::string& dir) {
  const CouplerRun run = run_coupler(dir, o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result_path);
  EXPECT_EQ(h5.string_attribute("status"), "completed");
  EXPECT_LT(max_deviation_from_serial_explicit(run.result_path, o), kReplicaRoundOff);
  EXPECT_LT(replica_error_against_closed_form(o), kSchemeErrorBound);
  EXPECT_LT(max_pressure_error(run.result_path), kSchemeErrorBound);
  EXPECT_NE(h5.string_dataset("scene").find("[fluid]"), std::string::npos);
}

TEST(CoupledReference, MatchesTheClosedFormOverTcp) {
  expect_matches_closed_form({}, scratch_dir("coupled_tcp"));
}

TEST(CoupledReference, MatchesTheClosedFormOverIpc) {
  const std::string dir = scratch_dir("coupled_ipc");
  SceneOptions o;
  o.endpoint = "ipc://" + dir + "/coupler.sock";
  expect_matches_closed_form(o, dir);
}

TEST(CoupledReference, ErrorFallsWithMoreSubsteps) {
  // Same set-up as the in-process scheme test (omega = 0.2: 4.1e-3 at n_sc = 1, 1.1e-3 at 16);
  // the transport must not change the ratio.
  SceneOptions one, many;
  one.relaxation = many.relaxation = 0.2;
  one.substeps = 1;
  many.substeps = 16;
  const auto a = run_coupler(scratch_dir("coupled_nsc1"), one);
  const auto b = run_coupler(scratch_dir("coupled_nsc16"), many);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const double e1 = max_pressure_error(a.result_path), e16 = max_pressure_error(b.result_path);
  EXPECT_GT(e1 / e16, 3.0) << e1 << " vs " << e16;
}

TEST(CoupledReference, ErrorFallsFirstOrderWithTheNumberOfSteps) {
  SceneOptions coarse, fine;
  coarse.dt_s = 4e-3;
  coarse.substeps = fine.substeps = 16;
  fine.dt_s = 1e-3;
  const auto a = run_coupler(scratch_dir("coupled_dt4"), coarse);
  const auto b = run_coupler(scratch_dir("coupled_dt1"), fine);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const double ec = max_pressure_error(a.result_path), ef = max_pressure_error(b.result_path);
  EXPECT_GT(ec / ef, 3.0) << ec << " vs " << ef;  // first order: 4x
}

TEST(CoupledReference, HistoryHoldsConsistentTimingsAndTheSolidsResiduals) {
  const SceneOptions o;
  const auto run = run_coupler(scratch_dir("coupled_history"), o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result_path);
  for (const char* c : {"coupler/wall_s", "coupler/window_s", "coupler/comm_s", "solid/residual", "solid/compute_s",
                        "solid/comm_wait_s", "fluid/compute_s", "fluid/comm_wait_s", "solid/substeps", "fluid/volume_m2"})
    ASSERT_TRUE(h5.exists(std::string("history/") + c)) << c;
  // The residual each window is the slot's after n_sc relaxation sub-steps of the replica
  // (1e-9: the residual is a difference of nearly equal forces, ~1e-3 of each).
  const auto residual = h5.column("history/solid/residual");
  const auto substeps = h5.column("history/solid/substeps");
  const auto replica = serial_explicit_replica(o);
  ASSERT_EQ(residual.size(), replica.size());
  for (std::size_t i = 0; i < residual.size(); ++i) {
    ASSERT_NEAR(residual[i], replica[i].solid_residual, 1e-9) << "window " << i;
    ASSERT_EQ(substeps[i], o.substeps) << "the solid ran the n_sc the coupler sent, window " << i;
  }
  // Timings: the serial scheme's two round trips lie inside the window's wall time, the
  // coupler's comm time is the sum of the waits, and the run's clock advances by at least each
  // window's time (1 ms of slack: the clocks are read at different points).
  const auto wall = h5.column("history/coupler/wall_s"), window = h5.column("history/coupler/window_s");
  const auto comm = h5.column("history/coupler/comm_s");
  const auto sc = h5.column("history/solid/compute_s"), sw = h5.column("history/solid/comm_wait_s");
  const auto fc = h5.column("history/fluid/compute_s"), fw = h5.column("history/fluid/comm_wait_s");
  for (std::size_t i = 0; i < wall.size(); ++i) {
    for (double t : {sc[i], sw[i], fc[i], fw[i]}) ASSERT_GE(t, 0.0) << "window " << i;
    ASSERT_LE(sc[i] + sw[i] + fc[i] + fw[i], window[i] + 1e-3) << "window " << i;
    ASSERT_NEAR(comm[i], sw[i] + fw[i], 1e-12) << "window " << i;
    if (i > 0) ASSERT_GE(wall[i] - wall[i - 1], window[i] - 1e-3) << "window " << i;
  }
}

TEST(CoupledReference, UnconvergedSolidStopsTheRunWhenThePolicyIsError) {
  SceneOptions o;
  o.substeps = 1;
  o.relaxation = 0.2;
  o.residual_tolerance = 1e-3;
  o.coupling_extra = "on_unconverged = \"error\"";
  const auto run = run_coupler(scratch_dir("coupled_unconverged"), o);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("participant 'solid' residual"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("> coupling.residual_tolerance 0.001"), std::string::npos) << run.output;
  H5Reader h5(run.result_path);
  EXPECT_EQ(h5.string_attribute("status"), "failed");
}

TEST(CoupledReference, UntilConvergedMeetsTheToleranceEveryWindow) {
  SceneOptions o;
  o.substeps = 1;
  o.relaxation = 0.2;
  o.residual_tolerance = 1e-4;
  o.coupling_extra = "until_converged = true\nmax_substeps = 500\non_unconverged = \"error\"";
  const auto run = run_coupler(scratch_dir("coupled_until_converged"), o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result_path);
  for (double r : h5.column("history/solid/residual")) EXPECT_LE(r, 1e-4);
  const auto substeps = h5.column("history/solid/substeps");
  EXPECT_GT(*std::max_element(substeps.begin(), substeps.end()), 1.0);
}

}  // namespace
}  // namespace hydrofrac::testing
