#pragma once
// From the solid's wall mesh to the lattice's geometry (DESIGN §6): the fluid region is the
// union of the quadrilaterals between the two faces of each interface element in the wall
// mesh (the solid sends the crack connected to the injection point). Each cell's solid
// fraction is the exact area of the cell outside that region (the cell square clipped against
// each quadrilateral), so it changes smoothly as the walls move; its wall velocity is the
// velocity of the nearest wall point, interpolated linearly along the segment. The cost is that
// of the cells the elements cover, not of the window.
#include <vector>

#include "hydrofrac/fluid/lattice_units.hpp"
#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::fluid {

struct Window {
  double x0_m = 0, y0_m = 0;  // lower-left corner of cell (0, 0)
  int nx = 0, ny = 0;
};

struct CellOverlap {
  int cell = 0;
  double area_m2 = 0;  // area of the cell inside the element's quadrilateral
};

struct ElementRegion {
  std::uint32_t element = 0;
  int segment[2] = {-1, -1};         // wall-mesh segments of side 0 and side 1
  std::vector<CellOverlap> overlaps;
  double area_m2 = 0;                // the open region's area (the opening times the length)
};

// A cell the fluid region touches: its solid fraction (< 1) and wall velocity.
struct CellGeometry {
  int cell = 0;
  double solid_fraction = 1;
  double wall_ux_lb = 0, wall_uy_lb = 0;
};

// Sparse, so that its cost follows the crack, not the window: every cell not listed is wall
// (solid fraction 1, no wall velocity).
struct Rasterized {
  std::vector<CellGeometry> cells;  // by cell index
  std::vector<ElementRegion> elements;
  double fluid_area_m2 = 0;     // the elements' areas added up
  double lattice_area_m2 = 0;   // what the cells hold: sum of (1 - eps) dx^2 (capped at a whole cell)
};

// The part of an element's quadrilateral (s0.n1, s0.n2, s1.n1, s1.n2) that holds fluid: the
// quadrilateral, or where two opposite edges cross (faces that have passed each other at one
// end) the counter-clockwise lobe; empty where nothing is open.
std::vector<protocol::Point> open_region(const std::vector<protocol::Point>& quad);

// Area of the intersection of a polygon with an axis-aligned rectangle (Sutherland-Hodgman).
double clipped_area(const std::vector<protocol::Point>& polygon, double x0, double y0, double x1, double y1);

// Throws protocol::ProtocolError if an element has not exactly one segment per side.
Rasterized rasterize(const protocol::WallMesh& walls, const Window& window, const LatticeUnits& units);

}  // namespace hydrofrac::fluid
