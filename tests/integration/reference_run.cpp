#include "reference_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "support/h5_reader.hpp"
#include "support/reference_problem.hpp"

namespace hydrofrac::testing {

std::string write_reference_scene(const std::string& dir, const SceneOptions& o) {
  const std::string path = dir + "/scene.toml";
  std::ofstream f(path);
  f << "[run]\nname = \"reference\"\noutput = \"" << dir << "/run.h5\"\n"
    << "end_time_s = " << o.end_time_s << "\ndt_s = " << o.dt_s << "\ncoupling_window = " << o.window
    << "\nprogress_interval_s = 0.2\n"
    << "[coupling]\nsubsteps = " << o.substeps << "\nresidual_tolerance = " << o.residual_tolerance << "\n" << o.coupling_extra << "\n"
    << "[transport]\nendpoint = \"" << o.endpoint << "\"\nheartbeat_interval_s = " << o.heartbeat_interval_s
    << "\nheartbeat_timeout_s = " << o.heartbeat_timeout_s << "\nconnect_timeout_s = " << o.connect_timeout_s << "\n"
    << o.transport_extra << "\n"
    << "[solid]\nexecutable = \"" << o.solid_executable << "\"\nlength_m = 1.0\nopening_m = 1e-3\n"
    << "compliance_m_per_pa = 5e-10\nrelaxation = " << o.relaxation << "\nwall_nodes = 21\n";
  if (o.with_fluid)
    f << "[fluid]\nexecutable = \"" << o.fluid_executable << "\"\n"
      << (o.fluid_executable == "hydrofrac-compressible-reservoir" ? "bulk_modulus_pa = " + std::to_string(o.bulk_modulus_pa) + "\n" : "")
      << "injection_rate_m2_per_s = 1e-3\n" << o.fluid_extra << "\n";
  return path;
}

CouplerRun run_coupler(const std::string& dir, const SceneOptions& o, double timeout_s) {
  const std::string scene = write_reference_scene(dir, o);
  Subprocess coupler({bin("hydrofrac-coupler"), scene}, dir + "/coupler.log");
  const auto code = coupler.wait_for(timeout_s);
  CouplerRun run;
  run.output = coupler.output();
  run.result_path = dir + "/run.h5";
  EXPECT_TRUE(code.has_value()) << "the coupler did not finish within " << timeout_s << " s:\n" << run.output;
  run.exit_code = code.value_or(-1);
  return run;
}

std::vector<ReplicaWindow> serial_explicit_replica(const SceneOptions& o) {
  const double L = 1.0, w0 = 1e-3, c = 5e-10, Q = 1e-3, K = o.bulk_modulus_pa;  // write_reference_scene's
  const long windows = std::lround(o.end_time_s / (o.dt_s * o.window));
  double p = 0, w = w0, rate = 0;  // the slot starts at w0 at rest
  std::vector<ReplicaWindow> out;
  for (long n = 0; n < windows; ++n) {
    // Fluid: k forward-Euler steps on the walls of the last window, volume moved along its rate.
    for (int j = 0; j < o.window; ++j) p += o.dt_s * K * (Q - L * rate) / (L * w + L * rate * o.dt_s * j);
    // Solid: k n_sc relaxation sub-steps towards w0 + c p, the rate over the window.
    const double target = w0 + c * p, start = w;
    for (int s = 0; s < o.window * o.substeps; ++s) w += o.relaxation * (target - w);
    rate = (w - start) / (o.dt_s * o.window);
    // The slot's residual: |p - (w - w0) / c| / max(|p|, |(w - w0) / c|).
    const double internal = (w - w0) / c, scale = std::max(std::abs(p), std::abs(internal));
    out.push_back({p, w, scale > 0 ? std::abs(p - internal) / scale : 0.0});
  }
  return out;
}

double max_deviation_from_serial_explicit(const std::string& result_path, const SceneOptions& o) {
  H5Reader h5(result_path);
  const auto p = h5.column("history/fluid/pressure_pa");
  const auto replica = serial_explicit_replica(o);
  EXPECT_EQ(p.size(), replica.size()) << "windows in the run and in the replica";
  double worst = 0;
  for (std::size_t i = 0; i < std::min(p.size(), replica.size()); ++i)
    worst = std::max(worst, std::abs(p[i] - replica[i].pressure_pa) / replica.back().pressure_pa);
  return worst;
}

double max_pressure_error(const std::string& result_path, double bulk_modulus_pa) {
  H5Reader h5(result_path);
  const auto t = h5.column("history/time_s");
  const auto p = h5.column("history/fluid/pressure_pa");
  ReferenceProblem ref;
  ref.bulk_modulus_pa = bulk_modulus_pa;
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    worst = std::max(worst, std::abs(p[i] - ref.pressure_pa(t[i])) / ref.pressure_pa(t.back()));
  return worst;
}

}  // namespace hydrofrac::testing
