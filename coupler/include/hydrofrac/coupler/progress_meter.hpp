#pragma once
// Progress lines on long runs: step, simulated time, share done, elapsed and estimated time
// left, at most one line per interval.
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace hydrofrac::coupler {

class ProgressMeter {
 public:
  ProgressMeter(std::uint64_t total_steps, double interval_s, std::FILE* out)
      : total_(total_steps), interval_s_(interval_s), out_(out), start_(Clock::now()), last_(start_) {}

  void update(std::uint64_t steps_done, double time_s);
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_;
  double interval_s_;
  std::FILE* out_;
  Clock::time_point start_, last_;
};

}  // namespace hydrofrac::coupler
