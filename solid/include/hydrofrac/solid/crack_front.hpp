#pragma once
// Which facets a connected crack may break next (the insertion check's candidates).
//
// A crack's facets: every facet with an end on one of the crack's interface elements
// (solid.insertion.connected_only). Its front: the facets at its tips (a node with one of the
// crack's elements), kinks (two elements meeting more than kFrontKinkDeg off straight) and
// junctions (three or more) — not those at the nodes inside a straight stretch
// (solid.insertion.front_only). Inside a long cohesive zone (rock: l_ch 0.05-0.10 m, its
// tractions near sigma_max) the averaged stress of the facets leaving a straight stretch
// reaches the strength a row beside the crack and grew parallel cracks (kgd_rock_lubrication:
// 278 elements on a 0.15 m span at 34 ms, docs/lubrication.md); a straight crack grows only at
// its ends, and where it meets a discontinuity its tip is on it, so capture and crossing start
// from the front too.
#include <vector>

#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

inline constexpr double kFrontKinkDeg = 30.0;

enum class CrackFacets { Connected, Front };

// The facets (ids, increasing) with an end at the chosen nodes of `crack` (interface element ids).
//
// `max_tip_kink_deg` (solid.insertion.max_tip_kink_deg; 180 = no limit) bounds the turn a tip
// may take into a facet of its own law: a facet leaving a tip more than that off the tip
// element's direction is no candidate there. Along mesh facets a crack's tip in a long cohesive
// zone sees nearly the same traction on the facet straight ahead and on those across it
// (kgd_rock_lubrication, front only, from 162 ms: a facet at 90 degrees to the tip broke and
// two parallel cracks grew from its ends, docs/lubrication.md); in a continuum a mode I tip
// turns by the hoop stress's maximum, not by 90 degrees. A facet of another law (a
// discontinuity, an inclusion's contact) is exempt: a crack turns onto a weaker interface.
std::vector<int> crack_candidate_facets(const SolidModel& model, const std::vector<int>& crack, CrackFacets which,
                                        double max_tip_kink_deg = 180.0);

}  // namespace hydrofrac::solid
