// Strangers on the coupler's port change nothing (DESIGN §13): during a coupled reference run
// a program that never registered sends junk, a forged Hello for a role already taken, a
// valid message without a Hello, and a 300 MB frame. The run completes, each frame is logged
// with its source, and the physical history equals an undisturbed run's bit for bit.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <zmq.hpp>

#include "hydrofrac/messages/codec.hpp"
#include "reference_run.hpp"
#include "support/h5_reader.hpp"

namespace hydrofrac::testing {
namespace {

std::string free_tcp_endpoint() {
  zmq::context_t ctx;
  zmq::socket_t probe(ctx, zmq::socket_type::router);
  probe.bind("tcp://127.0.0.1:*");
  return probe.get(zmq::sockopt::last_endpoint);  // closed on return: the port is free again
}

// 5000 windows (about 3 s): long enough for the stranger to arrive mid-run.
SceneOptions long_run(const std::string& endpoint) {
  SceneOptions o;
  o.endpoint = endpoint;
  o.dt_s = 2e-4;
  o.heartbeat_timeout_s = 2.0;
  return o;
}

TEST(RogueFrames, StrangersOnThePortChangeNothing) {
  const std::string quiet_dir = scratch_dir("rogue_undisturbed"), noisy_dir = scratch_dir("rogue_disturbed");
  const CouplerRun quiet = run_coupler(quiet_dir, long_run(free_tcp_endpoint()));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;

  const std::string endpoint = free_tcp_endpoint();
  const std::string scene = write_reference_scene(noisy_dir, long_run(endpoint));
  Subprocess coupler({bin("hydrofrac-coupler"), scene}, noisy_dir + "/coupler.log");
  {
    zmq::context_t ctx;
    zmq::socket_t rogue(ctx, zmq::socket_type::dealer);
    rogue.set(zmq::sockopt::linger, 2000);
    rogue.connect(endpoint);
    // Mid-run: after the participants have registered and windows are running.
    for (int i = 0; i < 100 && coupler.output().find("step ") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::string junk(1000, '\0');
    for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>(i * 131 + 7);
    rogue.send(zmq::buffer(junk));
    protocol::Encoder encoder;
    const auto hello = encoder.encode(protocol::Message{1, protocol::Hello{protocol::Role::Solid, "solid", {"checkpoint"}, 4242, "rogue", false}});
    rogue.send(zmq::const_buffer(hello.data(), hello.size()));
    const auto beat = encoder.encode(protocol::Message{2, protocol::Heartbeat{"rogue"}});
    rogue.send(zmq::const_buffer(beat.data(), beat.size()));
    // Above the default transport.max_message_bytes (256 MiB): ZeroMQ drops the connection
    // before the frame is read.
    zmq::message_t huge(300u << 20);
    std::memset(huge.data(), 0x5a, huge.size());
    rogue.send(huge, zmq::send_flags::none);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  const auto code = coupler.wait_for(60);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  ASSERT_EQ(*code, 0) << coupler.output();
  const std::string log = coupler.output();
  EXPECT_NE(log.find("dropped a frame of 1000 bytes from address 127.0.0.1: not a hydrofrac message"), std::string::npos) << log;
  EXPECT_NE(log.find("a Hello for the solid role, which is taken"), std::string::npos) << log;
  EXPECT_NE(log.find("Heartbeat from a connection that never said Hello"), std::string::npos) << log;
  EXPECT_EQ(log.find("314572800 bytes"), std::string::npos) << "the 300 MB frame was read";

  H5Reader a(quiet.result_path), b(noisy_dir + "/run.h5");
  EXPECT_EQ(b.string_attribute("status"), "completed");
  for (const char* column : {"time_s", "step", "fluid/pressure_pa", "fluid/volume_m2", "fluid/volume_rate_m2_per_s",
                             "fluid/injected_m2", "solid/opening_m", "solid/wall_pressure_pa", "solid/residual",
                             "solid/substeps"}) {
    const auto x = a.column(std::string("history/") + column), y = b.column(std::string("history/") + column);
    ASSERT_EQ(x.size(), y.size()) << column;
    EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(double) * x.size()), 0) << column << " differs";
  }
}

}  // namespace
}  // namespace hydrofrac::testing
