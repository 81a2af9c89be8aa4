#pragma once
// The crack network a lubrication fluid flows on, built from the solid's wall mesh (protocol:
// each open interface element publishes two wall segments, its faces, with the element's id and
// side 0 / 1). One finite-volume cell per interface element:
//
//   * opening w = the faces' normal separation at their midpoints (negative: interpenetration),
//   * length = the mean of the two faces' lengths, centre = the midpoint of the four nodes,
//   * neighbours = the elements it shares a wall node with. Along a crack two consecutive
//     elements share the duplicated node on each side; where cracks meet (a branch, a crack
//     reaching a discontinuity) the copies of the junction node join every pair of elements
//     around it, so a junction is the set of pairwise connections between its elements.
//   * the cells that take the injection: the source spread by each cell's hat function,
//     weight max(0, 1 - d / L) at distance d from its centre, normalised (linear interpolation
//     along the crack: a source on the node between two elements, as in a symmetric KGD, gives
//     each half; continuous in the wall positions, as an implicit coupling iteration needs).
//
// Only the cells connected to an injection cell are wetted; the rest (cracks the fluid cannot
// reach) carry no load.
#include <cstdint>
#include <vector>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::lubrication {

struct CrackCell {
  std::uint32_t element = 0;     // the interface element's id (stable across topology changes)
  std::int32_t face[2] = {-1, -1};  // the segments (index in WallMesh::segments) of sides 0 and 1
  double opening_m = 0;          // at the end of the window
  double opening_rate_m_per_s = 0;  // from the wall velocities
  double length_m = 0;
  double x = 0, y = 0;           // centre
  double tx = 1, ty = 0;         // unit direction along the cell (perpendicular to its opening)
  bool wetted = false;           // connected to an injection cell
  double source_share = 0;       // fraction of the injection rate it takes
};

struct CrackConnection {
  std::uint32_t a = 0, b = 0;  // cell indices
  double distance_m = 0;       // between the cells' centres
};

struct CrackNetwork {
  std::vector<CrackCell> cells;
  std::vector<CrackConnection> connections;  // each pair once, a < b
};

// Builds the network; throws std::runtime_error naming the segment, element or point when the
// mesh has an element without both faces, a face listed twice, no element at all, no
// injection point, or an injection point farther from the nearest element's centre than that
// element's length (the crack does not reach it).
CrackNetwork build_crack_network(const protocol::WallMesh& walls);

}  // namespace hydrofrac::lubrication
