#include "reference_run.hpp"

#include <gtest/gtest.h>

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
