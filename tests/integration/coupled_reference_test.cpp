// Three real processes (coupler + reference solid + reference fluid) over real ZeroMQ sockets:
// the coupled answer matches the closed form over tcp and ipc, and the error falls as n_sc or
// the number of steps grows.
#include <gtest/gtest.h>

#include <algorithm>

#include "reference_run.hpp"
#include "support/h5_reader.hpp"

namespace hydrofrac::testing {
namespace {

// The serial explicit scheme is first order: error ~ (1 + K C / V0) dt / T = 3e-3 at most for
// dt = 2e-3, T = 1 (measured 1.1e-3 in-process). 3e-3 is that bound; transport must add nothing.
constexpr double kTolerance = 3e-3;

void expect_matches_closed_form(const SceneOptions& o, const std::string& dir) {
  const CouplerRun run = run_coupler(dir, o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result_path);
  EXPECT_EQ(h5.string_attribute("status"), "completed");
  EXPECT_EQ(h5.column("history/time_s").size(), 500u);
  EXPECT_LT(max_pressure_error(run.result_path), kTolerance);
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

TEST(CoupledReference, HistoryHoldsTimingsAndResiduals) {
  const auto run = run_coupler(scratch_dir("coupled_history"), {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  H5Reader h5(run.result_path);
  for (const char* c : {"coupler/wall_s", "coupler/comm_s", "solid/residual", "solid/compute_s",
                        "solid/comm_wait_s", "fluid/compute_s", "solid/substeps", "fluid/volume_m2"})
    EXPECT_TRUE(h5.exists(std::string("history/") + c)) << c;
  const auto substeps = h5.column("history/solid/substeps");
  EXPECT_EQ(substeps.front(), 8.0);
  const auto wall = h5.column("history/coupler/wall_s");
  EXPECT_GT(wall.back(), wall.front());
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
