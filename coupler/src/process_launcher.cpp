#include "hydrofrac/coupler/process_launcher.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <linux/close_range.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::coupler {

std::string executable_dir() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

namespace {

std::string resolve(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const auto beside = std::filesystem::path(executable_dir()) / program;
  if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  return program;  // execvp searches PATH
}

}  // namespace

std::vector<std::string> participant_environment(char** environment) {
  std::vector<std::string> env;
  bool has_wait_policy = false;
  for (char** e = environment; e && *e; ++e) {
    env.emplace_back(*e);
    has_wait_policy = has_wait_policy || env.back().rfind("OMP_WAIT_POLICY=", 0) == 0;
  }
  // The solvers take turns (serial coupling): a solver's idle OpenMP threads spinning in
  // libgomp took a quarter of the CPU samples of a kgd_small run on 2 cores, from the solid
  // that was computing meanwhile. Passive waiting made that run 22 % faster (10.3 -> 8.0 s).
  // A user's own setting is kept.
  if (!has_wait_policy) env.emplace_back("OMP_WAIT_POLICY=PASSIVE");
  return env;
}

void ProcessLauncher::start(const std::string& label, const std::string& program,
                            const std::vector<std::string>& args) {
  const std::string path = resolve(program);
  std::vector<std::string> argv_storage{path};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Built before fork: the child of a threaded process (ZeroMQ's I/O threads) may only call
  // async-signal-safe functions, so it gets a ready environment for execvpe.
  std::vector<std::string> env_storage = participant_environment(environ);
  std::vector<char*> envp;
  for (auto& e : env_storage) envp.push_back(e.data());
  envp.push_back(nullptr);

  // A pipe with close-on-exec tells the parent whether exec succeeded.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot fork to start " + label + ": " + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the coupler died before prctl
    // The participant inherits none of the coupler's files: an open result file would keep
    // its HDF5 lock after the coupler died, and a restart could not reopen it.
    if (::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC) != 0)
      for (int fd = 3; fd < 4096; ++fd) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
    ::execvpe(argv[0], argv.data(), envp.data());
    const int err = errno;
    (void)!::write(fds[1], &err, sizeof err);
    ::_exit(127);
  }
  ::close(fds[1]);
  int err = 0;
  const ssize_t n = ::read(fds[0], &err, sizeof err);
  ::close(fds[0]);
  if (n == sizeof err) {
    ::waitpid(pid, nullptr, 0);
    throw std::runtime_error("cannot start the " + label + " participant '" + program + "' (tried '" + path +
                             "'): " + std::strerror(err) + "; check [" + label + "].executable in the scene");
  }
  children_.push_back(Child{label, program, pid});
}

std::string ProcessLauncher::describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "was killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  }
  return "stopped";
}

void ProcessLauncher::release(const std::string& label) {
  for (Child& c : children_)
    if (c.label == label) c.released = true;
}

void ProcessLauncher::check(const std::string& context) {
  for (Child& c : children_) {
    if (c.released) continue;
    // An exited child keeps being reported until it is released: the caller may read the
    // messages it sent before exiting first and ask again.
    if (!c.exited && ::waitpid(c.pid, &c.status, WNOHANG) == c.pid) c.exited = true;
    if (c.exited)
      throw protocol::PeerError("participant '" + c.label + "' (" + c.program + ", pid " + std::to_string(c.pid) +
                                ") " + describe_exit(c.status) + " " + context);
  }
}

void ProcessLauncher::stop_all(double grace_s) {
  using Clock = std::chrono::steady_clock;
  auto reap = [this] {
    bool all = true;
    for (Child& c : children_) {
      if (c.exited) continue;
      if (::waitpid(c.pid, &c.status, WNOHANG) == c.pid) c.exited = true;
      else all = false;
    }
    return all;
  };
  const auto deadline = Clock::now() + std::chrono::duration<double>(grace_s);
  while (!reap() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  for (int sig : {SIGTERM, SIGKILL}) {
    if (reap()) return;
    for (Child& c : children_)
      if (!c.exited) ::kill(c.pid, sig);
    const auto until = Clock::now() + std::chrono::seconds(1);
    while (!reap() && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (Child& c : children_)
    if (!c.exited && ::waitpid(c.pid, &c.status, 0) == c.pid) c.exited = true;
}

ProcessLauncher::~ProcessLauncher() { stop_all(0.0); }

}  // namespace hydrofrac::coupler
