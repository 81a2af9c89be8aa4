#pragma once
// Everything the coupler reads from a scene file, checked once at start-up. The solver
// sections ([solid], [fluid]) are passed through to their participants as TOML text.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hydrofrac/coupler/acceleration.hpp"
#include "hydrofrac/messages/protocol.hpp"
#include "hydrofrac/messages/scene_table.hpp"

namespace hydrofrac::coupler {

enum class OnUnconverged { Warn, Error };

struct ScheduleSettings {
  double end_time_s = 0;
  double dt_s = 0;                      // fluid step (0 until chosen when dt_auto)
  bool dt_auto = false;                 // run.dt_s = "auto": the fluid chooses at Configure
  std::uint32_t coupling_window = 1;    // k fluid steps per exchange
  std::uint64_t n_steps = 0;            // fluid steps to reach end_time_s
};

struct CouplingSettings {
  std::string scheme = "serial-explicit";
  std::uint32_t substeps = 1;           // n_sc = dt / dt_dr (eq. 27); 0: the solid picks it ("auto")
  bool max_substeps_given = false;
  double residual_tolerance = 1e-3;     // solid residual after each advance
  bool until_converged = false;         // iterate past n_sc until the tolerance ...
  std::uint32_t max_substeps = 0;       // ... or this cap per window
  OnUnconverged on_unconverged = OnUnconverged::Warn;
  // Under "warn", a participant unconverged in this share of the last
  // kPersistenceWindows windows stops the run: it is no longer converging at all (an unstable
  // coupling or an under-resolved solver; docs/stability.md). Above 1 never stops.
  double max_unconverged_share = 0.75;
  double load_relaxation = 1.0;         // "serial-explicit-relaxed": omega for the solid's loads

  // Implicit schemes ("serial-implicit", "parallel-implicit"; docs/coupling.md).
  AccelerationSettings acceleration;
  std::uint32_t max_iterations = 50;    // coupling iterations per window
  double walls_limit = 1e-4;            // relative change of the wall positions between iterations
  double loads_limit = 1e-4;            // relative fixed-point residual of the wall pressures
  // A window whose coupling residual exceeds this multiple of its first iteration's stops the
  // run: the iteration diverges (e.g. constant relaxation with omega above 2 / (1 + r)).
  double divergence_factor = 1e3;
  bool trace = false;                   // print every coupling iteration's measures (stderr)
  bool implicit() const { return scheme == "serial-implicit" || scheme == "parallel-implicit"; }
};

// Every scheme a scene may name, for messages.
inline constexpr const char* kKnownSchemes =
    "\"serial-explicit\", \"serial-explicit-relaxed\", \"parallel-explicit\", \"serial-implicit\", \"parallel-implicit\"";

struct TransportSettings {
  std::string endpoint = "tcp://127.0.0.1:*";
  double heartbeat_interval_s = 0.25;
  double heartbeat_timeout_s = 2.0;     // silence after which a peer is declared dead
  double connect_timeout_s = 20.0;      // all participants must have said Hello by then
  double reply_timeout_s = 600.0;       // longest a live peer may take for one answer
  // ZMQ_MAXMSGSIZE of the coupler's socket: a larger frame disconnects its sender unread.
  // 256 MiB holds the wall mesh of ~5e6 nodes (48 bytes each with its segment) with room.
  std::int64_t max_message_bytes = std::int64_t{256} << 20;
  // CURVE authentication (DESIGN §13; keys from hydrofrac-keygen): the coupler's key file, the
  // authorized-keys file ("<name> <public key>" per participant), and for the participants
  // the coupler starts itself the folder with their <role>.key files.
  bool curve = false;
  std::string secret_key_file, authorized_keys_file, participant_key_dir;
};

struct ParticipantSpec {
  protocol::Role role = protocol::Role::Solid;
  std::string executable;               // started by the coupler unless run externally
  std::vector<std::string> extra_args;
  std::string section_toml;             // handed over in Configure
};

struct RunSettings {
  std::string scene_path;
  std::string scene_text;
  std::string name;
  std::string output_path;
  ScheduleSettings schedule;
  CouplingSettings coupling;
  TransportSettings transport;
  std::vector<ParticipantSpec> participants;  // in the order [solid], [fluid]; only those present
  double progress_interval_s = 2.0;
  double output_interval_s = 0;  // crack snapshots (/fields/walls); 0: end_time_s / 50
  bool write_fields = true;      // participants write field files at the same times (run.fields)
  // Simulated seconds between restart points (run.restart_interval_s; 0: none). Each one is
  // the coupler's and every participant's whole state, beside the result file
  // (docs/reliability.md, "Restart").
  double restart_interval_s = 0;

  const ParticipantSpec* find(protocol::Role role) const;
};

// Reads and checks a scene; throws protocol::SceneError naming the key and the value.
RunSettings read_run_settings(const std::string& scene_path);
// n_steps from end_time_s and dt_s (after dt_s is known); throws SceneError when out of range.
void set_step_count(RunSettings& settings);
RunSettings read_run_settings(const std::string& scene_text, const std::string& source);

}  // namespace hydrofrac::coupler
