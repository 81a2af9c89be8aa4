// Failures across process boundaries: a participant killed mid-run, one that never connects,
// a connection that sends garbage, a participant that cannot start or rejects its scene.
// Each ends with a non-zero exit, a message naming the peer, and a readable result file.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <regex>
#include <thread>
#include <zmq.hpp>

#include "reference_run.hpp"
#include "support/h5_reader.hpp"

namespace hydrofrac::testing {
namespace {

using Clock = std::chrono::steady_clock;

// Waits until `p` has printed `text` (or exited); false after `timeout_s`.
bool wait_for_output(const Subprocess& p, const std::string& text, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline) {
    if (p.output().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The result file of a failed run: opens, says failed and why, and holds every step up to the
// failure.
void expect_failed_file_with_steps(const std::string& path, const std::string& why) {
  H5Reader h5(path);
  EXPECT_EQ(h5.string_attribute("status"), "failed");
  EXPECT_NE(h5.string_attribute("message").find(why), std::string::npos) << h5.string_attribute("message");
  const auto steps = h5.column("history/step");
  ASSERT_FALSE(steps.empty());
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i], double(i + 1)) << "row " << i;
  EXPECT_EQ(steps.back(), h5.number_attribute("failed_at_step"));
}

SceneOptions long_run(const std::string& endpoint) {
  SceneOptions o;
  o.endpoint = endpoint;
  o.end_time_s = 1e4;  // far more than the test waits for
  o.dt_s = 1e-3;
  return o;
}

// Starts coupler (--external), solid and fluid as three processes on one ipc endpoint and
// waits until the run is under way.
struct ExternalRun {
  std::string dir;
  SceneOptions options;
  std::unique_ptr<Subprocess> coupler, solid, fluid;

  explicit ExternalRun(const std::string& name) : dir(scratch_dir(name)) {
    const std::string endpoint = "ipc://" + dir + "/c.sock";
    options = long_run(endpoint);
    coupler = std::make_unique<Subprocess>(
        std::vector<std::string>{bin("hydrofrac-coupler"), write_reference_scene(dir, options), "--external"},
        dir + "/coupler.log");
    solid = std::make_unique<Subprocess>(
        std::vector<std::string>{bin("hydrofrac-compliant-slot"), "--connect", endpoint, "--timeout", "5"},
        dir + "/solid.log");
    fluid = std::make_unique<Subprocess>(
        std::vector<std::string>{bin("hydrofrac-compressible-reservoir"), "--connect", endpoint, "--timeout", "5"},
        dir + "/fluid.log");
  }
};

TEST(PeerFailure, KilledParticipantIsNamedWithinAFewHeartbeats) {
  ExternalRun run("killed_external");
  ASSERT_TRUE(wait_for_output(*run.coupler, "[coupler] step", 20)) << run.coupler->output();
  run.fluid->kill(SIGKILL);
  const auto killed = Clock::now();
  const auto code = run.coupler->wait_for(10);
  ASSERT_TRUE(code.has_value()) << "the coupler hangs after the fluid died:\n" << run.coupler->output();
  EXPECT_NE(*code, 0);
  EXPECT_LT(seconds_since(killed), run.options.heartbeat_timeout_s + 1.0);
  const std::string out = run.coupler->output();
  EXPECT_NE(out.find("participant 'fluid'"), std::string::npos) << out;
  // Either the closed connection is seen on the next send, or the heartbeats stop first.
  EXPECT_TRUE(out.find("is not connected any more") != std::string::npos ||
              out.find("heartbeat timeout") != std::string::npos)
      << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("of step [0-9]+"))) << out;
  // The survivor is told to stop and leaves on its own.
  EXPECT_TRUE(run.solid->wait_for(5).has_value()) << run.solid->output();
  expect_failed_file_with_steps(run.dir + "/run.h5", "participant 'fluid'");
}

TEST(PeerFailure, HungParticipantIsDetectedByTheHeartbeatTimeout) {
  ExternalRun run("hung_external");
  ASSERT_TRUE(wait_for_output(*run.coupler, "[coupler] step", 20)) << run.coupler->output();
  run.solid->kill(SIGSTOP);  // connection stays open, nothing answers
  const auto stopped = Clock::now();
  const auto code = run.coupler->wait_for(10);
  run.solid->kill(SIGKILL);
  ASSERT_TRUE(code.has_value()) << "the coupler hangs on a stopped participant:\n" << run.coupler->output();
  EXPECT_NE(*code, 0);
  // The protocol's rule (session.cpp): a peer is dead once it has been silent for
  // heartbeat_timeout_s since its last message, checked every min(interval / 2, 50 ms). Its last
  // heartbeat left at most one interval before the SIGSTOP, so the detection comes between
  // timeout - interval and timeout + one poll after it; the upper margin of 1 s is for the
  // coupler to write the result file and exit beside other tests (this test runs serially:
  // tests/CMakeLists.txt).
  const double detected_after = seconds_since(stopped);
  EXPECT_GT(detected_after, run.options.heartbeat_timeout_s - run.options.heartbeat_interval_s - 0.01);
  EXPECT_LT(detected_after, run.options.heartbeat_timeout_s + 1.0);
  const std::string out = run.coupler->output();
  EXPECT_NE(out.find("participant 'solid'"), std::string::npos) << out;
  EXPECT_NE(out.find("heartbeat timeout"), std::string::npos) << out;
  expect_failed_file_with_steps(run.dir + "/run.h5", "participant 'solid'");
}

TEST(PeerFailure, KilledLaunchedParticipantIsReportedWithItsSignal) {
  const std::string dir = scratch_dir("killed_launched");
  const SceneOptions o = long_run("tcp://127.0.0.1:*");
  Subprocess coupler({bin("hydrofrac-coupler"), write_reference_scene(dir, o)}, dir + "/coupler.log");
  ASSERT_TRUE(wait_for_output(coupler, "[coupler] step", 20)) << coupler.output();
  std::smatch m;
  const std::string log = coupler.output();
  ASSERT_TRUE(std::regex_search(log, m, std::regex("configured solid \\(pid ([0-9]+)"))) << log;
  ::kill(std::stoi(m[1]), SIGKILL);
  const auto killed = Clock::now();
  const auto code = coupler.wait_for(10);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  EXPECT_NE(*code, 0);
  EXPECT_LT(seconds_since(killed), o.heartbeat_timeout_s + 1.0);
  const std::string out = coupler.output();
  EXPECT_NE(out.find("participant 'solid'"), std::string::npos) << out;
  EXPECT_NE(out.find("signal 9"), std::string::npos) << out;
  expect_failed_file_with_steps(dir + "/run.h5", "participant 'solid'");
}

TEST(PeerFailure, ParticipantThatNeverConnectsTimesOut) {
  const std::string dir = scratch_dir("never_connects");
  const std::string endpoint = "ipc://" + dir + "/c.sock";
  SceneOptions o;
  o.endpoint = endpoint;
  o.connect_timeout_s = 1.0;
  Subprocess coupler({bin("hydrofrac-coupler"), write_reference_scene(dir, o), "--external"}, dir + "/coupler.log");
  Subprocess solid({bin("hydrofrac-compliant-slot"), "--connect", endpoint, "--timeout", "5"}, dir + "/solid.log");
  const auto start = Clock::now();
  const auto code = coupler.wait_for(10);
  ASSERT_TRUE(code.has_value()) << "the coupler hangs waiting for a participant:\n" << coupler.output();
  EXPECT_NE(*code, 0);
  EXPECT_LT(seconds_since(start), o.connect_timeout_s + 2.0);
  const std::string out = coupler.output();
  EXPECT_NE(out.find("no fluid participant connected"), std::string::npos) << out;
  EXPECT_NE(out.find("connect_timeout_s"), std::string::npos) << out;
  EXPECT_TRUE(solid.wait_for(5).has_value()) << "the solid was not told to stop";
  H5Reader h5(dir + "/run.h5");
  EXPECT_EQ(h5.string_attribute("status"), "failed");
}

TEST(PeerFailure, CorruptedBufferFromAStrangerIsDroppedWithTheReason) {
  // A stranger's frame never ends a run (rogue_frames_test.cpp checks a running one): it is
  // dropped and logged with the verifier's reason, and the coupler goes on waiting for its
  // participants — here until its connect timeout, which is what then stops it.
  const std::string dir = scratch_dir("corrupted");
  const std::string endpoint = "ipc://" + dir + "/c.sock";
  SceneOptions o;
  o.endpoint = endpoint;
  o.connect_timeout_s = 3;
  Subprocess coupler({bin("hydrofrac-coupler"), write_reference_scene(dir, o), "--external"}, dir + "/coupler.log");
  ASSERT_TRUE(wait_for_output(coupler, "waiting for the solid", 10)) << coupler.output();
  zmq::context_t ctx;
  zmq::socket_t rogue(ctx, zmq::socket_type::dealer);
  rogue.set(zmq::sockopt::linger, 0);
  rogue.connect(endpoint);
  // Right size prefix and identifier, garbage inside: only the verifier can catch it.
  std::string garbage("\x44\x00\x00\x00\x40\x00\x00\x00HFRC", 12);
  garbage += std::string(60, '\xee');
  rogue.send(zmq::buffer(garbage), zmq::send_flags::none);
  ASSERT_TRUE(wait_for_output(coupler, "fails FlatBuffers verification", 5)) << coupler.output();
  EXPECT_NE(coupler.output().find("dropped a frame of 72 bytes from address "), std::string::npos)
      << coupler.output();
  const auto code = coupler.wait_for(10);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  EXPECT_NE(*code, 0);
  EXPECT_NE(coupler.output().find("within 3 s (transport.connect_timeout_s)"), std::string::npos) << coupler.output();
}

TEST(PeerFailure, MissingExecutableIsNamed) {
  SceneOptions o;
  o.solid_executable = "no-such-hydrofrac-solver";
  const auto run = run_coupler(scratch_dir("missing_exe"), o, 20);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("no-such-hydrofrac-solver"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("[solid].executable"), std::string::npos) << run.output;
}

TEST(PeerFailure, ParticipantSceneErrorReachesTheCouplerWithTheKey) {
  SceneOptions o;
  o.fluid_extra = "initial_pressure_pa = -5.0";
  const auto run = run_coupler(scratch_dir("participant_scene_error"), o, 20);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("participant 'fluid'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("'fluid.initial_pressure_pa' = -5 is out of range"), std::string::npos) << run.output;
}

TEST(PeerFailure, SceneErrorNamesTheKeyBeforeAnythingStarts) {
  const std::string dir = scratch_dir("bad_scene");
  {
    std::ofstream f(dir + "/scene.toml");
    f << "[run]\nend_time_s = 1.0\ndt_s = -1e-3\n[solid]\nexecutable = \"hydrofrac-compliant-slot\"\n";
  }
  Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml"}, dir + "/coupler.log");
  const auto code = coupler.wait_for(10);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 1);
  EXPECT_NE(coupler.output().find("'run.dt_s' = -0.001 is out of range: must be > 0"), std::string::npos)
      << coupler.output();
}

TEST(PeerFailure, SolidAloneRunsWithoutStartingAFluid) {
  SceneOptions o;
  o.with_fluid = false;
  const auto run = run_coupler(scratch_dir("solid_alone"), o);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("configured fluid"), std::string::npos) << run.output;
  H5Reader h5(run.result_path);
  EXPECT_FALSE(h5.exists("history/fluid"));
  EXPECT_TRUE(h5.exists("history/solid/residual"));
}

}  // namespace
}  // namespace hydrofrac::testing
