#pragma once
// Which fracture properties each facet gets (paper 5.2-5.4, DESIGN §5): the matrix value by
// default; a contact value on facets between two different materials (inclusion/matrix,
// mineral/mineral); and the value of a marked discontinuity line on the facets lying along it
// (a pre-existing fracture). A discontinuity line wins over a contact.
#include <map>
#include <utility>
#include <vector>

#include "hydrofrac/solid/mesh.hpp"

namespace hydrofrac::solid {

struct DiscontinuityLine {
  Vec2 a, b;              // end points, m
  int properties = 0;     // fracture property set of its facets
};

struct FacetPropertyRules {
  // Property set of facets inside material m (index m); materials not listed use `matrix`.
  std::vector<int> inside;
  int matrix = 0;
  // Property set of facets between materials (i, j), i < j; pairs not listed use
  // `default_contact` (or the matrix value when that is -1).
  std::map<std::pair<int, int>, int> contacts;
  int default_contact = -1;
  std::vector<DiscontinuityLine> lines;
  // A facet lies on a line when both its end points are within this distance of the segment;
  // <= 0 picks 1e-6 of the mesh's bounding-box diagonal.
  double line_tolerance_m = 0;
};

// One property-set index per facet, in the facet order of Topology(mesh).
std::vector<int> assign_facet_properties(const Mesh& mesh, const FacetPropertyRules& rules);

}  // namespace hydrofrac::solid
