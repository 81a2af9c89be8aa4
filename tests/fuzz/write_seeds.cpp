// Writes a starting corpus for the decoder harness: one encoded message of each kind, with
// interface data (scripts/fuzz.sh runs it once); with a second folder also one for the
// restart-file harness (a state file without its checksum, which the harness appends).
// Usage: hydrofrac-fuzz-seeds DIR [STATE_DIR]
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "hydrofrac/messages/codec.hpp"
#include "hydrofrac/messages/state_file.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

int main(int argc, char** argv) {
  using namespace hydrofrac::protocol;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  WallMesh walls;
  walls.topology_version = 2;
  walls.nodes = {{0, 0, 0, 0, 0}, {1, 1e-2, 0, 0, 1e-4}, {2, 1e-2, 1e-3, 0, -1e-4}, {3, 0, 1e-3, 0, 0}};
  walls.segments = {{0, 1, 0, 0}, {1, 2, kNoElement, 0}, {2, 3, 0, 1}, {3, 0, kNoElement, 0}};
  walls.injection_points = {{5e-3, 5e-4}};
  const WallLoads loads = uniform_pressure_loads(walls, 1e5);
  Advance advance;
  advance.dt_s = 1e-4;
  advance.n_steps = 4;
  advance.input.wall_mesh = walls;
  advance.input.wall_loads = loads;
  AdvanceResult result;
  result.t_end_s = 4e-4;
  result.output.wall_loads = loads;
  result.diagnostics.scalars = {{"pressure_pa", 1e5}};
  Ack ack;
  ack.output.wall_mesh = walls;
  Encoder e;
  int k = 0;
  auto put = [&](const Message& m) {
    const auto bytes = e.encode(m);
    std::ofstream(std::string(argv[1]) + "/seed" + std::to_string(k++), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  };
  put({1, Hello{Role::Solid, "solid", {"checkpoint"}, 42, "host", false}});
  put({2, Configure{"dx_m = 1e-3\n", 0, 1e-4, 4, 1, 0.25, 2}});
  put({3, advance});
  put({4, result});
  put({5, ack});
  put({6, Checkpoint{1, {}}});
  put({8, Checkpoint{0, "run.restart/solid.40.state"}});
  put({7, Restore{1, {}}});
  put({8, Finalize{"done"}});
  put({9, Error{"stop", 3}});
  put({10, Heartbeat{"fluid"}});
  if (argc > 2) {
    StateWriter w;
    w.put("solid/u", std::vector<double>{0.0, 1e-3, -2e-3});
    w.put_integers("ids", std::vector<int>{3, 1, 4});
    w.put_text("run/columns", "time_s\nstep\n");
    InterfaceData d;
    d.wall_mesh = walls;
    w.put_interface("scheme/walls", d);
    const std::string path = std::string(argv[2]) + "/seed.state";
    w.write(path);
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 8));
  }
  return 0;
}
