#include "hydrofrac/solid/insertion.hpp"

#include <algorithm>

#include "hydrofrac/solid/tip_force_traction.hpp"

namespace hydrofrac::solid {

namespace {

// Area-weighted mean stress (sxx, syy, sxy) of each node's fan.
std::vector<Eigen::Vector3d> nodal_stress(const SolidModel& model) {
  const Mesh& mesh = model.mesh();
  std::vector<Eigen::Vector3d> sum(mesh.node_count(), Eigen::Vector3d::Zero());
  std::vector<double> area(mesh.node_count(), 0.0);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const double a = mesh.signed_area(t);
    const Eigen::Vector3d s = a * model.stress(t);
    for (int n : mesh.triangles[t]) sum[n] += s, area[n] += a;
  }
  for (int n = 0; n < mesh.node_count(); ++n)
    if (area[n] > 0) sum[n] /= area[n];
  return sum;
}

Eigen::Vector2d traction(const Eigen::Vector3d& s, const InterfaceGeometry& g) {
  Eigen::Matrix2d sigma;
  sigma << s[0], s[2], s[2], s[1];
  const Vec2 t = sigma * g.normal;
  return {g.normal.dot(t), g.tangent.dot(t)};
}

}  // namespace

std::vector<FacetCandidate> facets_at_strength(const SolidModel& model, double threshold, TractionEstimate estimate,
                                               const std::vector<int>* only) {
  std::vector<FacetCandidate> out;
  const auto& facets = model.topology().facets();
  const std::vector<Eigen::Vector3d> at_node =
      estimate == TractionEstimate::NodalAverage ? nodal_stress(model) : std::vector<Eigen::Vector3d>{};
  const std::vector<Eigen::Vector2d> tip_force =
      estimate == TractionEstimate::TipForce ? tip_force_tractions(model, only) : std::vector<Eigen::Vector2d>{};
  const int count = only ? static_cast<int>(only->size()) : static_cast<int>(facets.size());
  for (int k = 0; k < count; ++k) {
    const int f = only ? (*only)[k] : k;
    if (facets[f].boundary() || facets[f].cracked()) continue;
    const FractureProperties& p = model.fracture_properties(model.facet_properties(f));
    auto ratio_of = [&](const Eigen::Vector2d& t) {
      return std::max(std::max(t[0], 0.0) / p.sigma_max_pa, std::abs(t[1]) / p.tau_max_pa);
    };
    // (sigma_n, tau), PHYSICS §2
    Eigen::Vector2d t = estimate == TractionEstimate::TipForce ? tip_force[f] : model.facet_traction(f);
    if (estimate == TractionEstimate::NodalAverage) {
      // The facet's current end nodes, from its first triangle (origin nodes may have copies).
      const Triangle& tri = model.mesh().triangles[facets[f].triangle[0]];
      const int k = facets[f].local_edge[0];
      const int a = tri[k], b = tri[(k + 1) % 3];
      const InterfaceGeometry g = InterfaceGeometry::from_nodes(model.mesh().nodes[a], model.mesh().nodes[b]);
      const Eigen::Vector2d ta = traction(at_node[a], g), tb = traction(at_node[b], g);
      t = ratio_of(ta) >= ratio_of(tb) ? ta : tb;
    }
    const double ratio = ratio_of(t);
    if (ratio >= threshold) out.push_back({f, ratio, t[0], t[1]});
  }
  // Ties (a symmetric crack's two tips) in facet order, so that the order does not depend on
  // which facets were examined.
  std::sort(out.begin(), out.end(), [](const FacetCandidate& a, const FacetCandidate& b) {
    return a.ratio != b.ratio ? a.ratio > b.ratio : a.facet < b.facet;
  });
  return out;
}

InsertRelaxResult insert_and_relax(SolidModel& model, DynamicRelaxation& dr, const InsertionSettings& settings) {
  InsertRelaxResult result;
  result.relaxation = dr.run_until_converged(settings.max_relax_steps);
  model.commit();
  for (; result.passes < settings.max_passes; ++result.passes) {
    const std::vector<FacetCandidate> over = facets_at_strength(model, 1.0, settings.traction);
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
  result.limit_reached = !facets_at_strength(model, 1.0, settings.traction).empty();
  return result;
}

}  // namespace hydrofrac::solid
