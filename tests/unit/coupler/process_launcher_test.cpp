// The launcher's environment for participants: idle OpenMP threads wait passively unless the
// user chose otherwise; checked on a real child process that writes what it was given.
#include "hydrofrac/coupler/process_launcher.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/subprocess.hpp"

namespace hydrofrac::coupler {
namespace {

std::string child_wait_policy(const std::string& dir) {
  const std::string out = dir + "/policy.txt";
  ProcessLauncher launcher;
  launcher.start("probe", "/bin/sh", {"-c", "echo \"${OMP_WAIT_POLICY:-unset}\" > " + out});
  for (int k = 0; k < 200 && launcher.size(); ++k) {  // until the child has written and left
    std::ifstream f(out);
    std::string line;
    if (std::getline(f, line) && !line.empty()) {
      launcher.release("probe");
      return line;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  launcher.release("probe");
  return "no answer";
}

TEST(ProcessLauncher, ParticipantsGetPassiveOpenMpWaitingByDefault) {
  ::unsetenv("OMP_WAIT_POLICY");
  EXPECT_EQ(child_wait_policy(testing::scratch_dir("launcher_env_default")), "PASSIVE");
}

TEST(ProcessLauncher, AUsersOwnOpenMpWaitPolicyIsKept) {
  ::setenv("OMP_WAIT_POLICY", "ACTIVE", 1);
  const std::string policy = child_wait_policy(testing::scratch_dir("launcher_env_user"));
  ::unsetenv("OMP_WAIT_POLICY");
  EXPECT_EQ(policy, "ACTIVE");
  char a[] = "PATH=/bin", b[] = "OMP_WAIT_POLICY=active";
  char* env[] = {a, b, nullptr};
  const auto e = participant_environment(env);
  EXPECT_EQ(e, (std::vector<std::string>{"PATH=/bin", "OMP_WAIT_POLICY=active"}));
}

}  // namespace
}  // namespace hydrofrac::coupler
