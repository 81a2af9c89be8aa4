#pragma once
// From the solid's wall mesh to the lattice's geometry (DESIGN §6): the fluid region is the
// union of the quadrilaterals between the two faces of each interface element in the wall
// mesh (the solid sends the crack connected to the injection point). Each cell's solid
// fraction is the exact area of the cell outside that region (the cell square clipped against
// each quadrilateral), so it changes smoothly as the walls move; its wall velocity is the
// velocity of the nearest wall point, interpolated linearly along the segment. The cost is that
// of the cells the elements cover, not of the window.
#include <array>
#include <cstdint>
#include <utility>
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
  double length_m = 0;               // side 0's segment length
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

// The rasteriser a fluid keeps for its window: it runs every coupling window, so it holds its
// storage from one call to the next — the result, each element's overlaps, and a per-cell map
// of the window (one int a cell, -1 where no element covers it) that gathers what each cell gets
// from every element covering it in one pass, in the elements' order, without sorting the
// covers. Once the crack stops growing a call allocates nothing.
class WallRasterizer {
 public:
  WallRasterizer(const Window& window, const LatticeUnits& units);

  // The walls' geometry; valid until the next call. Throws protocol::ProtocolError if an element
  // has not exactly one segment per side.
  const Rasterized& operator()(const protocol::WallMesh& walls);
  const Rasterized& geometry() const { return out_; }

 private:
  // What a cell has gathered: its fluid area, and the nearest wall point so far (the segment's
  // nodes and the position along it; the velocity is formed once, for the nearest).
  struct Gathered {
    int cell, row;  // the row kept for finish()'s counting sort (one division a cell, not three)
    double area_m2, distance2, t;
    const protocol::WallNode *a, *b;
  };
  // For each of an element's overlaps covered on the threads: the nearest point of its faces.
  struct Nearest {
    double distance2, t;
    int side;
  };
  void gather(int cell, double area_m2, double distance2, double t, const protocol::WallNode* a,
              const protocol::WallNode* b);
  void finish();  // the gathered cells, ascending, into out_.cells

  Window window_;
  LatticeUnits units_;
  Rasterized out_;
  std::vector<std::pair<std::uint32_t, int>> element_segments_;  // (element, segment), by element
  std::vector<int> slot_of_cell_;                                // window-sized; -1 = not gathered
  std::vector<std::array<const protocol::WallNode*, 4>> nodes_;  // per element: s0.n1, s0.n2, s1.n1, s1.n2
  std::vector<std::vector<Nearest>> nearest_;                     // per element, per overlap
  std::vector<Gathered> gathered_;
  std::vector<int> rows_;                                        // counting sort of the cells by row
  std::vector<int> order_;
};

// One rasterisation with storage of its own (tests, tools); a fluid keeps a WallRasterizer.
Rasterized rasterize(const protocol::WallMesh& walls, const Window& window, const LatticeUnits& units);

}  // namespace hydrofrac::fluid
