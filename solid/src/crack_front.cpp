#include "hydrofrac/solid/crack_front.hpp"

#include <cmath>

namespace hydrofrac::solid {

std::vector<int> crack_candidate_facets(const SolidModel& model, const std::vector<int>& crack, CrackFacets which,
                                        double max_tip_kink_deg) {
  const auto& facets = model.topology().facets();
  const auto& nodes = model.mesh().nodes;
  // Per origin node (facets name their ends in the input numbering): how many of the crack's
  // elements end there, and the sum of their unit directions away from it — two elements in
  // line sum to ~0, a kink to 2 cos(half its angle) and more.
  std::vector<int> count(nodes.size(), 0);
  std::vector<Vec2> away(nodes.size(), Vec2::Zero());
  std::vector<int> law(nodes.size(), -1);  // at a tip: its element's fracture properties
  for (int i : crack) {
    const int facet = model.interfaces()[i].facet;
    const auto& o = facets[facet].origin_nodes;
    const Vec2 d = (nodes[o[1]] - nodes[o[0]]).normalized();
    ++count[o[0]], ++count[o[1]];
    away[o[0]] += d;
    away[o[1]] -= d;
    law[o[0]] = law[o[1]] = model.facet_properties(facet);
  }
  // Two unit vectors at angle theta sum to 2 cos(theta / 2); straight is theta = 180 deg.
  const double kink = 2.0 * std::cos(0.5 * (180.0 - kFrontKinkDeg) * M_PI / 180.0);
  std::vector<char> chosen(nodes.size(), 0);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    chosen[n] = count[n] > 0 &&
                (which == CrackFacets::Connected || count[n] == 1 || count[n] >= 3 || away[n].norm() > kink);
  // A facet leaving tip n in direction e turns by the angle between e and the tip's own
  // direction, -away[n] (a tip's away is its one element's unit vector into the crack).
  const bool limited = which == CrackFacets::Front && max_tip_kink_deg < 180.0;
  const double cos_limit = std::cos(max_tip_kink_deg * M_PI / 180.0);
  auto from = [&](int f, int end) {
    const int n = facets[f].origin_nodes[end], other = facets[f].origin_nodes[1 - end];
    if (!chosen[n]) return false;
    if (!limited || count[n] != 1 || model.facet_properties(f) != law[n]) return true;
    return (nodes[other] - nodes[n]).normalized().dot(-away[n]) >= cos_limit - 1e-12;
  };
  std::vector<int> out;
  for (int f = 0; f < static_cast<int>(facets.size()); ++f)
    if (from(f, 0) || from(f, 1)) out.push_back(f);
  return out;
}

}  // namespace hydrofrac::solid
