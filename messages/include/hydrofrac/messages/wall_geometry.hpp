#pragma once
// Geometry of a wall mesh that every fluid participant needs: enclosed area, its rate of
// change, and the conservative nodal forces of a pressure load. Uses the protocol's segment
// orientation (fluid on the left of n1 -> n2, normal (dy, -dx)/len into the solid).
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

inline constexpr std::uint32_t kNoElement = std::numeric_limits<std::uint32_t>::max();

// Maps wall node ids to their index in mesh.nodes; throws ProtocolError on a segment that
// names an unknown node or on a duplicate id.
std::unordered_map<std::uint32_t, std::size_t> index_nodes(const WallMesh& mesh);

// Area enclosed by the segments (shoelace), m^2 per unit thickness. Positive for a closed,
// correctly oriented wall.
double enclosed_area(const WallMesh& mesh);

// d(area)/dt = integral of v.n over the walls (velocities linear along each segment).
double area_rate(const WallMesh& mesh);

// Segment loads for the given pressure per segment (wetted segments only carry it), and the
// conservative nodal forces they make: each segment puts p n len / 2 on each of its nodes, so
// the forces sum to the integral of p n over the wetted walls.
WallLoads pressure_loads(const WallMesh& mesh, const std::vector<double>& pressure_pa, const std::vector<char>& wetted);

// The same for one pressure on every segment.
WallLoads uniform_pressure_loads(const WallMesh& mesh, double pressure_pa);

}  // namespace hydrofrac::protocol
