// hydrofrac-coupler: runs a scene. It starts the participant processes the scene needs (or,
// with --external, waits for participants started elsewhere), drives them through the
// coupling schedule and writes one HDF5 result file.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "hydrofrac/coupler/coupled_run.hpp"
#include "hydrofrac/messages/allocator_tuning.hpp"

int main(int argc, char** argv) {
  CLI::App app("hydrofrac coupler: runs a coupled hydraulic-fracturing scene");
  std::string scene_path;
  hydrofrac::coupler::RunOptions options;
  bool quiet = false;
  app.add_option("scene", scene_path, "scene file (TOML), e.g. configs/reference_slot.toml")->required();
  app.add_option("-o,--output", options.output_override, "result file (default: run.output from the scene)");
  app.add_option("--endpoint", options.endpoint_override,
                 "address to bind, e.g. tcp://0.0.0.0:5555 or ipc:///tmp/hf.sock (default: transport.endpoint)");
  app.add_flag("--external", options.external,
               "do not start participants; wait for them to connect (runs across machines)");
  app.add_flag("-q,--quiet", quiet, "no progress output");
  app.add_flag("--insecure", options.insecure,
               "allow binding an address other machines can reach without CURVE (any peer may join)");
  app.add_option("--restart", options.restart_from,
                 "continue the run whose result file this is from its last restart point (run.restart_interval_s)");
  CLI11_PARSE(app, argc, argv);
  if (quiet) options.log = nullptr;
  hydrofrac::protocol::keep_large_buffers_in_heap();

  try {
    const auto settings = hydrofrac::coupler::read_run_settings(scene_path);
    const auto summary = hydrofrac::coupler::run_coupled(settings, options);
    std::printf("hydrofrac: %llu steps in %llu windows, %.2f s (%.1f %% waiting on communication); %llu unconverged",
                static_cast<unsigned long long>(summary.steps), static_cast<unsigned long long>(summary.windows),
                summary.wall_s, summary.wall_s > 0 ? 100.0 * summary.comm_s / summary.wall_s : 0.0,
                static_cast<unsigned long long>(summary.unconverged));
    // An implicit scheme's windows accepted at coupling.max_iterations (on_unconverged = "warn").
    if (summary.unconverged_coupling)
      std::printf(", %llu windows' coupling iterations unconverged",
                  static_cast<unsigned long long>(summary.unconverged_coupling));
    std::printf("\n");
    std::printf("hydrofrac: results in %s\n", summary.output_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydrofrac-coupler: error: %s\n", e.what());
    return 1;
  }
}
