#include "hydrofrac/solid/facet_properties.hpp"

#include <algorithm>
#include <cmath>

#include "hydrofrac/solid/topology.hpp"

namespace hydrofrac::solid {

namespace {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::vector<int> assign_facet_properties(const Mesh& mesh, const FacetPropertyRules& rules) {
  Mesh copy = mesh;  // Topology may renumber; the facet order depends only on the input mesh
  const Topology topo(copy);
  double tolerance = rules.line_tolerance_m;
  if (tolerance <= 0) {
    Vec2 lo = mesh.nodes.front(), hi = mesh.nodes.front();
    for (const Vec2& p : mesh.nodes) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    tolerance = 1e-6 * (hi - lo).norm();
  }
  std::vector<int> out(topo.facet_count());
  for (int f = 0; f < topo.facet_count(); ++f) {
    const Facet& facet = topo.facets()[f];
    const int ma = mesh.material[facet.triangle[0]];
    const int mb = facet.boundary() ? ma : mesh.material[facet.triangle[1]];
    int set = rules.matrix;
    if (ma == mb) {
      if (ma < static_cast<int>(rules.inside.size()) && rules.inside[ma] >= 0) set = rules.inside[ma];
    } else {
      auto it = rules.contacts.find(std::minmax(ma, mb));
      set = it != rules.contacts.end() ? it->second : (rules.default_contact >= 0 ? rules.default_contact : rules.matrix);
    }
    const Vec2 &p = mesh.nodes[facet.origin_nodes[0]], &q = mesh.nodes[facet.origin_nodes[1]];
    for (const DiscontinuityLine& line : rules.lines)
      if (distance_to_segment(p, line.a, line.b) <= tolerance && distance_to_segment(q, line.a, line.b) <= tolerance)
        set = line.properties;
    out[f] = set;
  }
  return out;
}

}  // namespace hydrofrac::solid
