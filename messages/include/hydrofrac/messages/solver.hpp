#pragma once
// What a solver implements to take part in a coupled run. The participant runtime
// (participant_runtime.hpp) calls these in the protocol's order:
//
//   configure  once, with the scene section; returns the initial interface data
//   advance    repeatedly; returns the interface data at the end of the window
//   checkpoint / restore   any time after configure (implicit schemes), in memory
//   finish     when the run ends (Finalize): the last window is accepted
//   write_restart / read_restart   between windows (run.restart_interval_s): the whole state
//                  to / from a file (state_file.hpp), so that a new process continues the run
//                  bit for bit; read_restart follows configure with the same scene
//
// A solver throws std::exception with a message the user can act on; the runtime reports it
// to the coupler as an Error naming the step.
#include <cstdint>
#include <string>
#include <vector>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

class Solver {
 public:
  virtual ~Solver() = default;

  virtual Role role() const = 0;
  virtual std::vector<std::string> capabilities() const { return {"checkpoint"}; }

  virtual Ack configure(const Configure& request) = 0;
  virtual AdvanceResult advance(const Advance& request) = 0;
  virtual void checkpoint(std::uint32_t id) = 0;
  virtual void restore(std::uint32_t id) = 0;
  // The run ended with the last window accepted (before the Ack of Finalize): what waits for
  // acceptance is written now, e.g. a deferred field snapshot.
  virtual void finish() {}
  // Solvers without restart files keep these defaults (they refuse; the coupler then says
  // which participant cannot restart) and leave "restart" out of capabilities().
  virtual void write_restart(const std::string& path);
  virtual void read_restart(const std::string& path);
};

}  // namespace hydrofrac::protocol
