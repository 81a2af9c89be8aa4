#pragma once
// A participant's field snapshot of a window the coupler may roll back. Under an implicit
// scheme every iteration of a window advances with the same request (write_fields included)
// and all but the last are restored: written at once, the file held one snapshot per
// iteration, the unconverged ones too, several at each output time (measured on kgd_rock: 148
// for 35 windows). So a repeatable window's snapshot is only noted; it is written when the
// window is accepted — when the coupler checkpoints the next window, before a restart file,
// or when the run ends (Solver::finish) — from the state then, which is the accepted one. A
// run that stops with an error leaves its last, unaccepted window out.
#include <functional>
#include <optional>
#include <utility>

namespace hydrofrac::protocol {

class DeferredSnapshot {
 public:
  // `write(t_s)` writes the participant's fields as they are now, at time t_s.
  explicit DeferredSnapshot(std::function<void(double)> write) : write_(std::move(write)) {}
  DeferredSnapshot(const DeferredSnapshot&) = delete;
  DeferredSnapshot& operator=(const DeferredSnapshot&) = delete;

  // After an advance that asked for fields, ending at t_end_s.
  void requested(double t_end_s, bool repeatable) {
    if (repeatable) due_ = t_end_s;
    else write_(t_end_s);
  }
  // The state now is an accepted one: write what is due.
  void accepted() {
    if (!due_) return;
    const double t = *due_;
    due_.reset();
    write_(t);
  }
  void discard() { due_.reset(); }  // a new configure

 private:
  std::function<void(double)> write_;
  std::optional<double> due_;
};

}  // namespace hydrofrac::protocol
