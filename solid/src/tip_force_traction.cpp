#include "hydrofrac/solid/tip_force_traction.hpp"

#include <algorithm>

namespace hydrofrac::solid {

namespace {

// Internal force of triangle t on its local node k: A (B^T sigma) at that node, with the
// gradients of the linear shape functions from the reference coordinates.
Vec2 triangle_force_at(const SolidModel& model, int t, int k) {
  const Mesh& mesh = model.mesh();
  const Triangle& tri = mesh.triangles[t];
  const Vec2 &p0 = mesh.nodes[tri[0]], &p1 = mesh.nodes[tri[1]], &p2 = mesh.nodes[tri[2]];
  const double two_a = (p1 - p0).x() * (p2 - p0).y() - (p2 - p0).x() * (p1 - p0).y();
  const Vec2& pj = mesh.nodes[tri[(k + 1) % 3]];
  const Vec2& pk = mesh.nodes[tri[(k + 2) % 3]];
  const double dndx = (pj.y() - pk.y()) / two_a, dndy = (pk.x() - pj.x()) / two_a;
  const Eigen::Vector3d s = model.stress(t);  // sxx, syy, sxy
  const double area = 0.5 * two_a;
  return area * Vec2(dndx * s[0] + dndy * s[2], dndy * s[1] + dndx * s[2]);
}

int local_index(const Triangle& tri, int node) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == node) return k;
  return -1;
}

}  // namespace

std::vector<Eigen::Vector2d> tip_force_tractions(const SolidModel& model) {
  const auto& facets = model.topology().facets();
  const Mesh& mesh = model.mesh();
  const int n_facets = static_cast<int>(facets.size());
  std::vector<Eigen::Vector2d> out(n_facets);
  for (int f = 0; f < n_facets; ++f) out[f] = model.facet_traction(f);
  // Interfaces at each current node (a tip node is shared by both faces of the one behind it).
  std::vector<std::vector<int>> interfaces_at(mesh.node_count());
  for (int i = 0; i < static_cast<int>(model.interfaces().size()); ++i) {
    const InterfaceNodes nodes = model.interface_nodes(i);
    for (int n : {nodes.face0[0], nodes.face0[1], nodes.face1[0], nodes.face1[1]})
      if (std::find(interfaces_at[n].begin(), interfaces_at[n].end(), i) == interfaces_at[n].end())
        interfaces_at[n].push_back(i);
  }
  for (int f = 0; f < n_facets; ++f) {
    const Facet& facet = facets[f];
    if (facet.boundary() || facet.cracked()) continue;
    // The facet's current end nodes, from its first triangle.
    const Triangle& t0 = mesh.triangles[facet.triangle[0]];
    const int a = t0[facet.local_edge[0]], b = t0[(facet.local_edge[0] + 1) % 3];
    const bool at_a = interfaces_at[a].size() == 1, at_b = interfaces_at[b].size() == 1;
    if (at_a == at_b) continue;  // no tip here, or a crack at both ends
    const int n = at_a ? a : b, far = at_a ? b : a;
    const int behind = interfaces_at[n].front();
    const InterfaceNodes in = model.interface_nodes(behind);
    if (!(in.face0[0] == in.face1[0] && in.face0[0] == n) && !(in.face0[1] == in.face1[1] && in.face0[1] == n))
      continue;  // n is not the closed end of the interface behind: not a tip
    // The wedge S of n's fan on the side of f's first triangle: across edges through n other
    // than f (cracked edges separate by themselves: their nodes are duplicated).
    const std::vector<int>& fan = model.topology().fan(n);
    std::vector<int> wedge{facet.triangle[0]};
    for (std::size_t q = 0; q < wedge.size(); ++q) {
      const Triangle& t = mesh.triangles[wedge[q]];
      for (int u : fan) {
        if (std::find(wedge.begin(), wedge.end(), u) != wedge.end()) continue;
        const Triangle& v = mesh.triangles[u];
        for (int k = 0; k < 3; ++k) {
          const int x = t[k];
          if (x == n || x == far || local_index(v, x) < 0) continue;
          wedge.push_back(u);  // shares the edge (n, x), which is not f
          break;
        }
      }
    }
    if (std::find(wedge.begin(), wedge.end(), facet.triangle[1]) != wedge.end()) continue;  // fan not split
    Vec2 internal(0, 0);
    for (int t : wedge) internal += triangle_force_at(model, t, local_index(mesh.triangles[t], n));
    // The interface behind acts on S through the face whose triangle lies in S.
    const Facet& cracked = facets[model.interfaces()[behind].facet];
    const int face = std::find(wedge.begin(), wedge.end(), cracked.triangle[0]) != wedge.end() ? 0 : 1;
    const Eigen::Matrix<double, 8, 1> load = model.interface_load(behind, model.u);
    const int k = (face == 0 ? in.face0[0] : in.face1[0]) == n ? 0 : 1;
    const Vec2 on_face = load.segment<2>(2 * (2 * face + k));
    // Residual form r = f_ext - f_int + f_interface: at equilibrium of S at n, the force
    // across f on S is f_int,S(n) - f_interface,S(n).
    const Vec2 across = internal - on_face;
    // Outward normal of S on f: away from S's first triangle.
    const InterfaceGeometry g = InterfaceGeometry::from_nodes(mesh.nodes[a], mesh.nodes[b]);
    const Vec2 centroid = (mesh.nodes[t0[0]] + mesh.nodes[t0[1]] + mesh.nodes[t0[2]]) / 3.0;
    const Vec2 outward = (0.5 * (mesh.nodes[a] + mesh.nodes[b]) - centroid).dot(g.normal) > 0 ? g.normal : Vec2(-g.normal);
    const Vec2 traction = across / (0.5 * g.length_m);
    out[f] = {traction.dot(outward), traction.dot(g.tangent)};
  }
  return out;
}

}  // namespace hydrofrac::solid
