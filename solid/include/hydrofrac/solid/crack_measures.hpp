#pragma once
// Lengths of a crack read from its opening profile (diagnostics; docs/solid.md).
//
// A cohesive crack has no single length: the tip-to-tip span holds the process zone, the
// facets failed at every Gauss point exclude it, and both move in steps of one facet. The
// level span is the distance between the points where the opening falls through a level on
// either side of a centre, interpolated linearly between facet ends — at the cohesive law's
// final opening delta_n it is the traction-free length without the facet's step, measured
// as scripts/cohesive_crack_reference.py measures the exact crack's.
#include <vector>

#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

// Over the given interface elements, with s = (x - centre) . axis at their facet ends and the
// normal opening there (face 1 minus face 0 along the element's normal): on each side of the
// centre, the outermost point where the opening is at least `level_m`, moved on to where it
// falls below the level along the facet beyond it (linearly); the two distances added. 0 on a
// side where no facet end reaches the level.
double opening_level_span(const SolidModel& model, const std::vector<int>& interfaces, const Vec2& centre,
                          const Vec2& axis, double level_m);

}  // namespace hydrofrac::solid
