#include "hydrofrac/solid/crack_front.hpp"

#include <cmath>

namespace hydrofrac::solid {

std::vector<int> crack_candidate_facets(const SolidModel& model, const std::vector<int>& crack, CrackFacets which) {
  const auto& facets = model.topology().facets();
  const auto& nodes = model.mesh().nodes;
  // Per origin node (facets name their ends in the input numbering): how many of the crack's
  // elements end there, and the sum of their unit directions away from it — two elements in
  // line sum to ~0, a kink to 2 cos(half its angle) and more.
  std::vector<int> count(nodes.size(), 0);
  std::vector<Vec2> away(nodes.size(), Vec2::Zero());
  for (int i : crack) {
    const auto& o = facets[model.interfaces()[i].facet].origin_nodes;
    const Vec2 d = (nodes[o[1]] - nodes[o[0]]).normalized();
    ++count[o[0]], ++count[o[1]];
    away[o[0]] += d;
    away[o[1]] -= d;
  }
  // Two unit vectors at angle theta sum to 2 cos(theta / 2); straight is theta = 180 deg.
  const double kink = 2.0 * std::cos(0.5 * (180.0 - kFrontKinkDeg) * M_PI / 180.0);
  std::vector<char> chosen(nodes.size(), 0);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    chosen[n] = count[n] > 0 &&
                (which == CrackFacets::Connected || count[n] == 1 || count[n] >= 3 || away[n].norm() > kink);
  std::vector<int> out;
  for (int f = 0; f < static_cast<int>(facets.size()); ++f)
    if (chosen[facets[f].origin_nodes[0]] || chosen[facets[f].origin_nodes[1]]) out.push_back(f);
  return out;
}

}  // namespace hydrofrac::solid
