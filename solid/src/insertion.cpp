#include "hydrofrac/solid/insertion.hpp"

#include <algorithm>

namespace hydrofrac::solid {

std::vector<FacetCandidate> facets_at_strength(const SolidModel& model, double threshold) {
  std::vector<FacetCandidate> out;
  const auto& facets = model.topology().facets();
  for (int f = 0; f < static_cast<int>(facets.size()); ++f) {
    if (facets[f].boundary() || facets[f].cracked()) continue;
    const FractureProperties& p = model.fracture_properties(model.facet_properties(f));
    const Eigen::Vector2d t = model.facet_traction(f);  // (sigma_n, tau), PHYSICS §2
    const double ratio = std::max(std::max(t[0], 0.0) / p.sigma_max_pa, std::abs(t[1]) / p.tau_max_pa);
    if (ratio >= threshold) out.push_back({f, ratio, t[0], t[1]});
  }
  std::sort(out.begin(), out.end(), [](const FacetCandidate& a, const FacetCandidate& b) { return a.ratio > b.ratio; });
  return out;
}

InsertRelaxResult insert_and_relax(SolidModel& model, DynamicRelaxation& dr, const InsertionSettings& settings) {
  InsertRelaxResult result;
  result.relaxation = dr.run_until_converged(settings.max_relax_steps);
  model.commit();
  for (; result.passes < settings.max_passes; ++result.passes) {
    const std::vector<FacetCandidate> over = facets_at_strength(model);
    if (over.empty()) return result;
    const double cut = over.front().ratio * (1.0 - settings.simultaneous);
    for (const FacetCandidate& c : over) {
      if (c.ratio < cut) break;
      model.insert_interface(c.facet);
      result.facets.push_back(c.facet);
      ++result.inserted;
    }
    dr.model_changed();
    result.relaxation = dr.run_until_converged(settings.max_relax_steps);
    model.commit();
  }
  result.limit_reached = !facets_at_strength(model).empty();
  return result;
}

}  // namespace hydrofrac::solid
