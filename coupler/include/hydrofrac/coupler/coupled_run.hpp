#pragma once
// One coupled run from start to finish: result file, transport, participant processes,
// configure, the window loop under a coupling scheme with convergence checks, history,
// progress, finalize. On any failure the result file is marked failed with the message and
// closed readable, the peers are told to stop, and the exception propagates.
#include <cstdint>
#include <cstdio>
#include <string>

#include "hydrofrac/coupler/run_settings.hpp"

namespace hydrofrac::coupler {

struct RunOptions {
  bool external = false;          // wait for participants started elsewhere
  std::string endpoint_override;  // replaces transport.endpoint
  std::string output_override;    // replaces run.output
  std::FILE* log = stderr;        // progress and notices; nullptr for silence
  // Bind a non-loopback tcp address without CURVE: any peer that reaches it may join.
  bool insecure = false;
  // The result file of a stopped run to continue from its last complete restart point
  // (run.restart_interval_s): the history is appended to it (docs/reliability.md, "Restart").
  std::string restart_from;
};

// True for ipc:// and for tcp:// on a loopback host (127.x.x.x, localhost, ::1).
bool is_loopback_endpoint(const std::string& endpoint);

struct RunSummary {
  std::string output_path;
  std::uint64_t steps = 0;
  std::uint64_t windows = 0;
  std::uint64_t unconverged = 0;           // windows a participant left above its residual tolerance
  std::uint64_t unconverged_coupling = 0;  // implicit schemes: windows accepted at max_iterations
  double wall_s = 0;
  double comm_s = 0;
};

RunSummary run_coupled(RunSettings settings, const RunOptions& options);

}  // namespace hydrofrac::coupler
