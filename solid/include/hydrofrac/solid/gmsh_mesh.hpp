#pragma once
// Meshes from Gmsh (through its C++ API, libgmsh): read a .msh file (v4), or generate one from
// a scene's geometry — a rectangle, embedded lines (a notch or initial crack, pre-existing
// discontinuities: they become chains of mesh edges), circular inclusions (their own material)
// and refinement boxes (the paper's nested refinement levels). OpenCASCADE fragments all
// pieces, so the mesh is conforming across every line and circle.
#include <string>
#include <vector>

#include "hydrofrac/solid/mesh.hpp"

namespace hydrofrac::solid {

struct Segment {
  Vec2 a, b;
};

struct Inclusion {
  Vec2 centre;
  double radius_m = 0;
  int material = 1;
};

struct RefinementBox {
  Vec2 lower_left, upper_right;
  double element_size_m = 0;
};

struct GeometrySpec {
  Vec2 lower_left{0, 0};
  double width_m = 1, height_m = 1;
  double element_size_m = 0.05;           // away from refinement boxes
  std::vector<Segment> lines;             // embedded: notch, initial cracks, discontinuities
  std::vector<Inclusion> inclusions;      // material 0 is the matrix
  std::vector<RefinementBox> refinements; // smallest size wins where boxes overlap
  double size_transition_m = 0;           // distance over which sizes blend outside a box (0 = 3 x the box size)
};

// Generates the mesh (counter-clockwise triangles, materials set). Throws std::runtime_error
// with Gmsh's message if the geometry cannot be meshed.
Mesh generate_mesh(const GeometrySpec& spec);

// Reads a Gmsh mesh file; the material of a triangle is the first physical tag of its surface
// (0 without physical groups; physical tags start at 1 in Gmsh, so tag t -> material t - 1).
// Surfaces meshed clockwise are turned counter-clockwise; a surface with mixed orientation is an
// error naming the Gmsh element.
Mesh read_gmsh(const std::string& path);

}  // namespace hydrofrac::solid
