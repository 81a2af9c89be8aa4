// libFuzzer harness: the wall-mesh input of the fluid's rasteriser. The bytes become a wall
// mesh (node count, segment count, then per node x, y, vx, vy as doubles and per segment two
// node indices, an element and a side), which must pass the decoder's semantic validation, as
// every wall mesh a fluid receives does; then rasterize() onto a 64 x 64 window must return or
// throw ProtocolError — for any geometry: crossing, degenerate, huge or far outside.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hydrofrac/fluid/lattice_units.hpp"
#include "hydrofrac/fluid/wall_rasterizer.hpp"
#include "hydrofrac/messages/errors.hpp"
#include "hydrofrac/messages/message_validation.hpp"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  bool take(void* out, std::size_t k) {
    if (at_ + k > n_) return false;
    std::memcpy(out, d_ + at_, k);
    at_ += k;
    return true;
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_, at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydrofrac;
  Bytes in(data, size);
  std::uint8_t nodes = 0, segments = 0;
  if (!in.take(&nodes, 1) || !in.take(&segments, 1)) return 0;
  protocol::WallMesh walls;
  walls.topology_version = 1;
  for (std::uint32_t i = 0; i < nodes; ++i) {
    protocol::WallNode n;
    n.id = i;
    if (!in.take(&n.x, 8) || !in.take(&n.y, 8) || !in.take(&n.vx, 8) || !in.take(&n.vy, 8)) return 0;
    walls.nodes.push_back(n);
  }
  for (std::uint32_t s = 0; s < segments; ++s) {
    std::uint8_t a = 0, b = 0, element = 0, side = 0;
    if (!in.take(&a, 1) || !in.take(&b, 1) || !in.take(&element, 1) || !in.take(&side, 1)) return 0;
    walls.segments.push_back({a, b, element == 255 ? 0xFFFFFFFFu : element % 16u, static_cast<std::uint8_t>(side & 1)});
  }
  walls.injection_points.push_back({0, 0});
  protocol::Advance carrier;
  carrier.dt_s = 1;
  carrier.input.wall_mesh = walls;
  try {
    protocol::validate(protocol::Message{1, carrier});
  } catch (const protocol::ProtocolError&) {
    return 0;  // not a wall mesh a fluid can receive
  }
  fluid::LatticeUnits units;
  units.dx_m = 1e-3;
  units.dt_s = 1e-3;
  units.density_kg_per_m3 = 1000;
  units.viscosity_m2_per_s = 1e-4;
  const fluid::Window window{-0.032, -0.032, 64, 64};
  try {
    (void)fluid::rasterize(walls, window, units);
  } catch (const protocol::ProtocolError&) {
  }
  return 0;
}
