#pragma once
// Interface data as flat vectors, for the implicit schemes' accelerations (DESIGN §11). The
// coupler learns no physics here: a vector is the values the participants exchanged, in a
// layout of keys, one block per key.
//
//   loads: one block [pressure_pa, shear_pa] per wall segment, keyed by (interface element,
//          side) — stable ids across insertions; a segment without an element (kNoElement)
//          is keyed by its position;
//   walls: one block [x, y, vx, vy] per wall node, keyed by node id.
//
// A vector moves to another layout by keys: blocks found in both keep their values, new ones
// take a given fill. That is how a window's iterates keep one layout while the solid inserts
// interface elements (docs/coupling.md, "topology").
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hydrofrac/messages/protocol.hpp"
#include "hydrofrac/messages/state_file.hpp"

namespace hydrofrac::coupler {

struct InterfaceLayout {
  std::vector<std::uint64_t> keys;  // one per block
  int width = 1;                    // values per block
  std::size_t size() const { return keys.size() * static_cast<std::size_t>(width); }
  bool operator==(const InterfaceLayout& o) const { return width == o.width && keys == o.keys; }
};

// Restart files: a layout under `key`.
void save_layout(protocol::StateWriter& w, const std::string& key, const InterfaceLayout& layout);
InterfaceLayout load_layout(const protocol::StateReader& r, const std::string& key);

// Loads ------------------------------------------------------------------------------------
InterfaceLayout segment_layout(const protocol::WallMesh& walls);
// `loads` was computed on `loads_walls` (same segment order); the result is in `layout`.
// Segments of `layout` that `loads` does not have are zero and dry (`wetted` gets 0).
Eigen::VectorXd load_values(const protocol::WallLoads& loads, const protocol::WallMesh& loads_walls,
                            const InterfaceLayout& layout, std::vector<char>* wetted);
// Loads on `walls` (whose layout the values are in): pressures and shears per segment, the
// wetted flags, and conservative nodal forces rebuilt from the pressures (wall_geometry.hpp).
protocol::WallLoads loads_from_values(const protocol::WallMesh& walls, const Eigen::VectorXd& values,
                                      const std::vector<char>& wetted);

// Walls ------------------------------------------------------------------------------------
InterfaceLayout node_layout(const protocol::WallMesh& walls);
Eigen::VectorXd wall_values(const protocol::WallMesh& walls);
// `walls` with its node positions and velocities replaced by `values` (in its own layout).
protocol::WallMesh walls_from_values(const protocol::WallMesh& walls, const Eigen::VectorXd& values);

// Moves `values` (in layout `from`) to layout `to`; blocks `from` lacks come from `fill` (in `to`).
Eigen::VectorXd remap(const Eigen::VectorXd& values, const InterfaceLayout& from, const InterfaceLayout& to,
                      const Eigen::VectorXd& fill);

}  // namespace hydrofrac::coupler
