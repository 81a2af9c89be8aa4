#pragma once
// Starts the participant processes a scene needs and watches them: a child that exits early
// is reported with its exit status or signal; at the end children get a grace period to
// leave on their own before they are terminated. Children die with the coupler
// (PR_SET_PDEATHSIG), so a killed coupler leaves no orphans computing.
#include <sys/types.h>

#include <string>
#include <vector>

namespace hydrofrac::coupler {

// The environment a started participant gets: the coupler's own, plus
// OMP_WAIT_POLICY=PASSIVE unless it is set (idle OpenMP threads must not spin while the other
// solver computes).
std::vector<std::string> participant_environment(char** environment);

class ProcessLauncher {
 public:
  ProcessLauncher() = default;
  ProcessLauncher(const ProcessLauncher&) = delete;
  ProcessLauncher& operator=(const ProcessLauncher&) = delete;
  ~ProcessLauncher();  // terminates what is still running

  // Starts `program` with `args` in participant_environment(environ). A program without '/' is
  // looked up beside the coupler's own executable first, then on PATH. Throws
  // std::runtime_error if it cannot be started.
  void start(const std::string& label, const std::string& program, const std::vector<std::string>& args);

  // The child `label` has been finalized: its exit is expected from now on.
  void release(const std::string& label);

  // Throws protocol::PeerError if a child has exited (any status) before being released, on
  // every call until it is released; `context` says what the coupler was doing.
  void check(const std::string& context);

  // Waits up to `grace_s` for all children to exit, then sends SIGTERM, then SIGKILL.
  void stop_all(double grace_s);

  std::size_t size() const { return children_.size(); }

 private:
  struct Child {
    std::string label;
    std::string program;
    pid_t pid = -1;
    bool exited = false;
    bool released = false;
    int status = 0;
  };
  static std::string describe_exit(int status);
  std::vector<Child> children_;
};

// Directory holding the running executable (from /proc/self/exe).
std::string executable_dir();

}  // namespace hydrofrac::coupler
