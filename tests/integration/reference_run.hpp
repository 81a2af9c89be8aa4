#pragma once
// Integration-test support: writes a reference-problem scene into a scratch folder and runs
// the real coupler executable on it (which starts the real participant executables).
#include <string>
#include <vector>

#include "support/subprocess.hpp"

namespace hydrofrac::testing {

struct SceneOptions {
  std::string endpoint = "tcp://127.0.0.1:*";
  double end_time_s = 1.0;
  double dt_s = 2e-3;
  int substeps = 8;
  double relaxation = 0.5;
  double residual_tolerance = 1.0;  // loose: most tests do not check convergence
  int window = 1;
  double heartbeat_interval_s = 0.1;
  double heartbeat_timeout_s = 0.6;
  double connect_timeout_s = 20;
  std::string solid_executable = "hydrofrac-compliant-slot";
  std::string fluid_executable = "hydrofrac-compressible-reservoir";
  double bulk_modulus_pa = 1e6;  // the compressible reservoir's K (r = K C / V0 = K / 2e6)
  std::string fluid_extra;  // appended to the [fluid] section
  bool with_fluid = true;
  std::string coupling_extra;  // appended to the [coupling] section
  std::string transport_extra;  // appended to the [transport] section
};

// Writes <dir>/scene.toml (result file <dir>/run.h5) and returns its path.
std::string write_reference_scene(const std::string& dir, const SceneOptions& o);

// Runs the coupler to completion (at most `timeout_s`); fails the test on a hang.
struct CouplerRun {
  int exit_code = -1;
  std::string output;
  std::string result_path;
};
CouplerRun run_coupler(const std::string& dir, const SceneOptions& o, double timeout_s = 60);

// Largest |p - p_exact| / p_exact(end) over the history of a finished run.
double max_pressure_error(const std::string& result_path, double bulk_modulus_pa = 1e6);

// The serial explicit scheme on the reference problem, marched here by hand from the
// participants' documented updates (compressible_reservoir.hpp, compliant_slot.hpp) and the
// scheme's order (serial_explicit_scheme.hpp: the fluid first on the last walls, then the solid
// under those loads): the state after every window. Shares no code with the coupler.
struct ReplicaWindow {
  double pressure_pa, opening_m, solid_residual;
};
std::vector<ReplicaWindow> serial_explicit_replica(const SceneOptions& o);

// The largest |p_run - p_replica| over the windows, relative to the replica's last pressure.
double max_deviation_from_serial_explicit(const std::string& result_path, const SceneOptions& o);
// Its bound for a run of the scheme: doubles cross the transport unchanged, and the fluid sums
// the slot's volume and volume rate over its wall segments where the replica multiplies L w
// (~1e-15 per window; measured 1e-15 over 500 windows). 1e-10 of p(T).
constexpr double kReplicaRoundOff = 1e-10;

}  // namespace hydrofrac::testing
