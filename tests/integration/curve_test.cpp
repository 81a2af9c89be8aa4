// CURVE-authenticated runs (DESIGN §13) with real processes over tcp: hydrofrac-keygen writes
// key files only their owner can read; listed keys run the reference problem with the solvers
// on other loopback addresses, while a participant with an unlisted key and a plaintext one —
// started first, to race for the roles — are refused and change nothing; binding an address
// other machines can reach without CURVE needs --insecure.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "reference_run.hpp"
#include "support/h5_reader.hpp"

namespace hydrofrac::testing {
namespace {

std::string keygen(const std::string& dir, const std::vector<std::string>& names) {
  std::vector<std::string> argv{bin("hydrofrac-keygen"), dir};
  argv.insert(argv.end(), names.begin(), names.end());
  Subprocess k(argv, dir + "/keygen.log");
  const auto code = k.wait_for(10);
  EXPECT_TRUE(code.has_value() && *code == 0) << k.output();
  return k.output();
}

std::string port_of(Subprocess& coupler, const std::string& host_regex) {
  std::smatch m;
  const std::regex bound("--connect tcp://" + host_regex + ":([0-9]+)");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  std::string out;
  while (!std::regex_search(out = coupler.output(), m, bound) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return m.empty() ? "" : std::string(m[1]);
}

TEST(Curve, KeygenWritesSecretKeysReadableOnlyByTheirOwnerAndRefusesToOverwrite) {
  const std::string dir = scratch_dir("curve_keys");
  const std::string listed = keygen(dir, {"solid"});
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/solid.key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_TRUE(std::regex_search(listed, std::regex("^solid [!-~]{40}\\n")));
  Subprocess again({bin("hydrofrac-keygen"), dir, "solid"}, dir + "/again.log");
  EXPECT_NE(again.wait_for(10).value_or(0), 0);
  EXPECT_NE(again.output().find("keys are not overwritten"), std::string::npos) << again.output();
  // A secret key others can read is refused where it is used.
  ::chmod((dir + "/solid.key").c_str(), 0644);
  Subprocess solid({bin("hydrofrac-compliant-slot"), "--connect", "tcp://127.0.0.1:1", "--curve-key", dir + "/solid.key",
                    "--coupler-key", dir + "/solid.pub"},
                   dir + "/solid.log");
  EXPECT_NE(solid.wait_for(10).value_or(0), 0);
  EXPECT_NE(solid.output().find("is readable by others (mode 0644)"), std::string::npos) << solid.output();
}

TEST(Curve, ListedKeysRunAcrossLoopbackAddressesAndStrangersAreRefused) {
  const std::string dir = scratch_dir("curve_run");
  const std::string lines = keygen(dir, {"coupler", "solid", "fluid", "intruder"});
  std::ofstream(dir + "/authorized_keys.txt") << "# who may join\n"
                                                 << lines.substr(lines.find("solid "), lines.find("intruder ") - lines.find("solid "));
  SceneOptions o;
  o.endpoint = "tcp://127.0.0.2:*";
  o.transport_extra = "curve = true\nsecret_key_file = \"" + dir + "/coupler.key\"\nauthorized_keys_file = \"" + dir +
                      "/authorized_keys.txt\"\n";
  Subprocess coupler({bin("hydrofrac-coupler"), write_reference_scene(dir, o), "--external"}, dir + "/coupler.log");
  const std::string port = port_of(coupler, "127\\.0\\.0\\.2");
  ASSERT_FALSE(port.empty()) << coupler.output();
  const std::string to = "127.0.0.2:" + port, coupler_pub = dir + "/coupler.pub";
  // Strangers first: an unlisted key and no key at all, both claiming the solid role.
  Subprocess intruder({bin("hydrofrac-compliant-slot"), "--connect", "tcp://127.0.0.5:0;" + to, "--curve-key",
                       dir + "/intruder.key", "--coupler-key", coupler_pub, "--timeout", "3"},
                      dir + "/intruder.log");
  Subprocess plaintext({bin("hydrofrac-compliant-slot"), "--connect", "tcp://127.0.0.6:0;" + to, "--timeout", "3"},
                       dir + "/plaintext.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  Subprocess solid({bin("hydrofrac-compliant-slot"), "--connect", "tcp://127.0.0.3:0;" + to, "--curve-key",
                    dir + "/solid.key", "--coupler-key", coupler_pub},
                   dir + "/solid.log");
  Subprocess fluid({bin("hydrofrac-compressible-reservoir"), "--connect", "tcp://127.0.0.4:0;" + to, "--curve-key",
                    dir + "/fluid.key", "--coupler-key", coupler_pub},
                   dir + "/fluid.log");
  const auto code = coupler.wait_for(60);
  ASSERT_TRUE(code.has_value()) << coupler.output();
  ASSERT_EQ(*code, 0) << coupler.output() << solid.output() << fluid.output();
  const std::string out = coupler.output();
  EXPECT_TRUE(std::regex_search(out, std::regex("configured solid \\(pid [0-9]+ on [^,]+, from 127\\.0\\.0\\.3\\)"))) << out;
  EXPECT_NE(out.find("refused a CURVE connection from 127.0.0.5"), std::string::npos) << out;
  // The same answer as on one host without CURVE: the serial explicit scheme's own history,
  // marched by hand (reference_run.hpp), to round-off.
  EXPECT_LT(max_deviation_from_serial_explicit(dir + "/run.h5", o), kReplicaRoundOff);
  // The strangers never got in: they gave up on their own timeout.
  EXPECT_NE(intruder.wait_for(10).value_or(0), 0);
  EXPECT_NE(plaintext.wait_for(10).value_or(0), 0);
}

TEST(Curve, ReachableAddressWithoutCurveNeedsInsecure) {
  const std::string dir = scratch_dir("curve_insecure");
  SceneOptions o;
  o.connect_timeout_s = 1;
  const std::string scene = write_reference_scene(dir, o);
  Subprocess refused({bin("hydrofrac-coupler"), scene, "--external", "--endpoint", "tcp://0.0.0.0:*"}, dir + "/refused.log");
  EXPECT_NE(refused.wait_for(10).value_or(0), 0);
  EXPECT_NE(refused.output().find("pass --insecure"), std::string::npos) << refused.output();
  Subprocess allowed({bin("hydrofrac-coupler"), scene, "--external", "--insecure", "--endpoint", "tcp://0.0.0.0:*"},
                     dir + "/allowed.log");
  EXPECT_NE(allowed.wait_for(10).value_or(0), 0);  // nobody connects: the connect timeout ends it
  EXPECT_NE(allowed.output().find("transport.connect_timeout_s"), std::string::npos) << allowed.output();
}

}  // namespace
}  // namespace hydrofrac::testing
