#pragma once
// Test support: a child process with its stdout and stderr captured to a file, waited on
// with a timeout so that a hanging child fails the test instead of hanging it.
#include <signal.h>
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace hydrofrac::testing {

class Subprocess {
 public:
  Subprocess(const std::vector<std::string>& argv, const std::string& log_path);
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  ~Subprocess();  // kills the child if it still runs

  pid_t pid() const { return pid_; }
  // Exit code (128 + signal if killed), or nullopt if still running after `timeout_s`.
  std::optional<int> wait_for(double timeout_s);
  void kill(int sig = SIGKILL);
  std::string output() const;  // what it printed so far

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string log_path_;
};

// Path of an executable built by this project (bin folder of the build tree).
std::string bin(const std::string& name);

// A fresh, empty folder for one test, removed by nobody: it stays for inspection.
std::string scratch_dir(const std::string& test_name);

// The longest a test waits for a coupled run: below the integration tests' ctest TIMEOUT of
// 400 s (tests/CMakeLists.txt), so that the test itself reports a run that does not finish,
// with the coupler's output, rather than ctest killing it without either.
inline constexpr double kLongestRunWaitS = 380;

// The text of configs/<file> in the source tree (tests derive reduced scenes from it); throws
// if it cannot be read.
std::string read_config(const std::string& file);

// `text` with every `from` replaced by `to`; throws if `from` is not there (a scene edit that
// no longer applies must fail the test, not run the unedited scene).
std::string replace_all(std::string text, const std::string& from, const std::string& to);

}  // namespace hydrofrac::testing
