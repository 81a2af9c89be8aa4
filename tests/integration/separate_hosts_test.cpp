// Solvers started by hand on "other machines": the coupler binds one loopback address, each
// solver connects from a different one (ZeroMQ's "source;destination" endpoint), as the README
// shows for real hosts. The run completes with the closed-form answer and the coupler names
// the address each solver came from.
#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <thread>

#include "reference_run.hpp"
#include "support/h5_reader.hpp"

namespace hydrofrac::testing {
namespace {

TEST(SeparateHosts, SolversOnOtherLoopbackAddressesRunTheCoupledProblem) {
  const std::string dir = scratch_dir("separate_hosts");
  SceneOptions o;
  o.endpoint = "tcp://127.0.0.2:*";
  Subprocess coupler({bin("hydrofrac-coupler"), write_reference_scene(dir, o), "--external"}, dir + "/coupler.log");
  // The coupler prints the endpoint it bound (the port is chosen by the system).
  std::smatch m;
  const std::regex bound("--connect tcp://127\\.0\\.0\\.2:([0-9]+)");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  std::string out;
  while (!std::regex_search(out = coupler.output(), m, bound) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(m.empty()) << out;
  const std::string port = m[1];
  Subprocess solid({bin("hydrofrac-compliant-slot"), "--connect", "tcp://127.0.0.3:0;127.0.0.2:" + port}, dir + "/solid.log");
  Subprocess fluid({bin("hydrofrac-compressible-reservoir"), "--connect", "tcp://127.0.0.4:0;127.0.0.2:" + port},
                   dir + "/fluid.log");
  const auto code = coupler.wait_for(60);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  ASSERT_EQ(*code, 0) << coupler.output() << solid.output() << fluid.output();
  out = coupler.output();
  EXPECT_NE(out.find("configured solid"), std::string::npos);
  EXPECT_TRUE(std::regex_search(out, std::regex("configured solid \\(pid [0-9]+ on [^,]+, from 127\\.0\\.0\\.3\\)"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("configured fluid \\(pid [0-9]+ on [^,]+, from 127\\.0\\.0\\.4\\)"))) << out;
  EXPECT_TRUE(solid.wait_for(5).has_value());
  EXPECT_TRUE(fluid.wait_for(5).has_value());
  // The same answer as on one host without CURVE: the serial explicit scheme's own history,
  // marched by hand (reference_run.hpp), to round-off.
  EXPECT_LT(max_deviation_from_serial_explicit(dir + "/run.h5", o), kReplicaRoundOff);
}

}  // namespace
}  // namespace hydrofrac::testing
