#pragma once
// Runs a Solver as a participant process: connect, Hello, serve commands until Finalize,
// with heartbeats on a second connection so the coupler can tell "busy" from "dead".
#include <functional>
#include <memory>
#include <string>

#include "hydrofrac/messages/solver.hpp"

namespace hydrofrac::protocol {

struct ParticipantOptions {
  std::string endpoint;        // the coupler's address, e.g. tcp://10.0.0.5:5555
  std::string name;            // unique per run; defaults to the role
  double peer_timeout_s = 30;  // silence from the coupler after which this process gives up
  double heartbeat_interval_s = 0.25;  // until Configure says otherwise
  // CURVE (DESIGN §13): this participant's key file (hydrofrac-keygen) and the coupler's
  // public key (its .pub file or the key itself); both or neither.
  std::string curve_key_file;
  std::string coupler_public_key;
};

// Serves `solver` until Finalize (returns 0) or a failure (reports it to the coupler, prints
// it, returns 1).
int run_participant(Solver& solver, const ParticipantOptions& options);

// The whole main() of a participant executable: parses --connect/--name/--timeout and
// --curve-key/--coupler-key, builds
// the solver with `make`, runs it, and turns every exception into a message and exit code.
int participant_main(int argc, char** argv, const std::string& description,
                     const std::function<std::unique_ptr<Solver>()>& make);

}  // namespace hydrofrac::protocol
