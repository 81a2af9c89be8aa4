// Restart (docs/reliability.md, "Restart"): a run killed with SIGKILL at a random window — the
// coupler itself, or one participant — and continued with `hydrofrac-coupler SCENE --restart
// RESULT.h5` ends with the same physical history as the run that was never interrupted, bit
// for bit; the killed run's result file is readable up to its last flushed window. All real
// processes over real sockets, the history read back from the HDF5 files.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

namespace fs = std::filesystem;

// Wall-clock columns differ from run to run; everything else is physics and must not.
bool timing_column(const std::string& c) {
  for (const char* t : {"wall_s", "window_s", "comm_s", "compute_s", "comm_wait_s"}) {
    const std::string suffix = std::string("/") + t;
    if (c.size() >= suffix.size() && c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0) return true;
  }
  return false;
}

void expect_same_history(const std::string& uninterrupted, const std::string& restarted) {
  H5Reader a(uninterrupted), b(restarted);
  const auto columns = a.datasets("history");
  ASSERT_EQ(columns, b.datasets("history"));
  int compared = 0;
  for (const std::string& c : columns) {
    if (timing_column(c)) continue;
    const auto x = a.column("history/" + c), y = b.column("history/" + c);
    ASSERT_EQ(x.size(), y.size()) << c;
    std::size_t first = x.size();
    for (std::size_t i = 0; i < x.size() && first == x.size(); ++i)
      if (std::memcmp(&x[i], &y[i], sizeof(double)) != 0) first = i;
    EXPECT_EQ(first, x.size()) << c << " differs first at row " << first << ": " << x[first] << " against " << y[first];
    ++compared;
  }
  EXPECT_GT(compared, 10);
  EXPECT_EQ(b.string_attribute("status"), "completed");
  if (a.exists("fields/walls")) {
    EXPECT_EQ(a.datasets("fields/walls"), b.datasets("fields/walls"));
    EXPECT_EQ(a.column("fields/walls/000003/xy"), b.column("fields/walls/000003/xy"));
  }
}

std::string uninterrupted_run(const std::string& scene, const std::string& name) {
  return run_to_result(scene, name, 300);
}

// Runs `scene` in a folder of its own and kills `victim` ("coupler", "solid" or "fluid") with
// SIGKILL at a random moment after the first restart point is complete; then continues the
// run with --restart, whose result file is `result`.
void kill_and_restart(const std::string& scene, const std::string& name, const std::string& victim, std::string& result) {
  const std::string dir = scratch_dir(name);
  std::ofstream(dir + "/scene.toml") << scene;
  result = dir + "/run.h5";
  std::random_device seed;
  std::mt19937 random(seed());
  const double delay_s = std::uniform_real_distribution<double>(0.0, 0.4)(random);
  std::printf("[ restart  ] %s: killing the %s %.3f s after the first restart point\n", name.c_str(), victim.c_str(),
              delay_s);
  {
    Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", result}, dir + "/coupler.log");
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(dir + "/run.restart/coupler.state") && std::chrono::steady_clock::now() < until) {
      if (coupler.wait_for(0.0)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(fs::exists(dir + "/run.restart/coupler.state")) << coupler.output();
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
    if (victim == "coupler") {
      ASSERT_FALSE(coupler.wait_for(0.0)) << "the run ended before it could be killed:\n" << coupler.output();
      coupler.kill(SIGKILL);
      EXPECT_EQ(coupler.wait_for(10.0), 128 + SIGKILL);
    } else {
      // The coupler logs each participant's pid: "configured solid (pid 1234 on ...".
      const std::string log = coupler.output(), key = "configured " + victim + " (pid ";
      const auto at = log.find(key);
      ASSERT_NE(at, std::string::npos) << log;
      const pid_t pid = static_cast<pid_t>(std::stol(log.substr(at + key.size())));
      ASSERT_FALSE(coupler.wait_for(0.0)) << "the run ended before it could be killed:\n" << coupler.output();
      ASSERT_EQ(::kill(pid, SIGKILL), 0);
      const auto code = coupler.wait_for(60.0);
      ASSERT_TRUE(code) << "the coupler did not notice the killed " << victim;
      EXPECT_EQ(*code, 1) << coupler.output();
    }
  }
  {
    // What the killed run wrote is readable: equal columns up to its last flushed window.
    H5Reader killed(result);
    const auto columns = killed.datasets("history");
    ASSERT_FALSE(columns.empty());
    const std::size_t rows = killed.column("history/" + columns.front()).size();
    EXPECT_GT(rows, 0u);
    for (const std::string& c : columns) EXPECT_EQ(killed.column("history/" + c).size(), rows) << c;
    EXPECT_EQ(killed.string_attribute("status"), victim == "coupler" ? "running" : "failed");
  }
  Subprocess restarted({bin("hydrofrac-coupler"), dir + "/scene.toml", "--restart", result}, dir + "/restart.log");
  const auto code = restarted.wait_for(300);
  EXPECT_TRUE(code && *code == 0) << restarted.output();
  EXPECT_NE(restarted.output().find("continuing from the restart point at step"), std::string::npos) << restarted.output();
}

std::string kgd_small_scene() {
  // Explicit scheme, LB fluid and DR solid with insertions in the span (as the determinism test).
  return replace_all(read_config("kgd_small.toml"), "end_time_s = 2.0",
                     "end_time_s = 0.1\nfields = false\nrestart_interval_s = 0.02");
}

TEST(Restart, AKilledCouplerContinuesToTheUninterruptedHistoryBitForBit) {
  const std::string scene = kgd_small_scene();
  const std::string a = uninterrupted_run(scene, "restart_kgd_uninterrupted");
  std::string b;
  kill_and_restart(scene, "restart_kgd_coupler_killed", "coupler", b);
  if (HasFatalFailure()) return;
  expect_same_history(a, b);
  H5Reader h(a);
  double inserted = 0;
  for (double v : h.column("history/solid/inserted")) inserted += v;
  EXPECT_GT(inserted, 0) << "no insertion in the run: the restart would not cover replayed topology";
}

std::string implicit_reference_scene() {
  // Serial-implicit IQN-ILS reusing columns of earlier windows (a scheme memory a restart must
  // carry) on the closed-form pair at r = K C / V0 = 10.
  std::string s = read_config("reference_slot.toml");
  s = replace_all(s, "scheme = \"serial-explicit\"",
                  "scheme = \"serial-implicit\"\nacceleration = \"iqn-ils\"\nwindows_reused = 8\n"
                  "max_iterations = 30\nwalls_limit = 1e-8\nloads_limit = 1e-8");
  s = replace_all(s, "bulk_modulus_pa = 1.0e6", "bulk_modulus_pa = 2.0e7");
  s = replace_all(s, "end_time_s = 1.0", "end_time_s = 1.0\nrestart_interval_s = 0.1");
  return s;
}

TEST(Restart, AKilledParticipantUnderAnImplicitSchemeContinuesBitForBit) {
  const std::string scene = implicit_reference_scene();
  const std::string a = uninterrupted_run(scene, "restart_implicit_uninterrupted");
  std::string b;
  kill_and_restart(scene, "restart_implicit_fluid_killed", "fluid", b);
  if (HasFatalFailure()) return;
  expect_same_history(a, b);
  H5Reader h(a);
  double reused = 0;
  for (double v : h.column("history/coupler/qn_columns")) reused = std::max(reused, v);
  EXPECT_GT(reused, 0) << "IQN-ILS used no columns: the scheme's memory would not be tested";
}

// What a user meets when a restart cannot continue the run: the reason, with the file.
TEST(Restart, ARunWithoutARestartPointOrWithAnotherSceneIsRefusedAndItsFileKept) {
  const std::string dir = scratch_dir("restart_refused");
  std::string scene = implicit_reference_scene();
  scene = replace_all(scene, "end_time_s = 1.0\nrestart_interval_s = 0.1", "end_time_s = 0.2");
  std::ofstream(dir + "/scene.toml") << scene;
  {
    Subprocess run({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5", "-q"}, dir + "/run.log");
    ASSERT_EQ(run.wait_for(120), 0) << run.output();
  }
  const auto rows = H5Reader(dir + "/run.h5").column("history/step").size();
  {
    Subprocess again({bin("hydrofrac-coupler"), dir + "/scene.toml", "--restart", dir + "/run.h5"}, dir + "/again.log");
    EXPECT_EQ(again.wait_for(60), 1);
    EXPECT_NE(again.output().find("no restart point for '" + dir + "/run.h5'"), std::string::npos) << again.output();
  }
  // A run with restart points, continued with an edited scene.
  std::ofstream(dir + "/scene.toml") << replace_all(scene, "end_time_s = 0.2", "end_time_s = 0.2\nrestart_interval_s = 0.05");
  {
    Subprocess run({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5", "-q"}, dir + "/run2.log");
    ASSERT_EQ(run.wait_for(120), 0) << run.output();
  }
  std::ofstream(dir + "/edited.toml")
      << replace_all(scene, "end_time_s = 0.2", "end_time_s = 0.3\nrestart_interval_s = 0.05");
  Subprocess edited({bin("hydrofrac-coupler"), dir + "/edited.toml", "--restart", dir + "/run.h5"}, dir + "/edited.log");
  EXPECT_EQ(edited.wait_for(60), 1);
  EXPECT_NE(edited.output().find("differs from the one the run in"), std::string::npos) << edited.output();
  H5Reader kept(dir + "/run.h5");
  EXPECT_EQ(kept.column("history/step").size(), rows) << "the refused restart changed the result file";
  EXPECT_EQ(kept.string_attribute("status"), "completed");
}

}  // namespace
}  // namespace hydrofrac::testing
