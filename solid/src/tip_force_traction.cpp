#include "hydrofrac/solid/tip_force_traction.hpp"

#include <algorithm>
#include <climits>
#include <optional>
#include <utility>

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

double triangle_area(const Mesh& mesh, int t) {
  const Triangle& tri = mesh.triangles[t];
  const Vec2 &p0 = mesh.nodes[tri[0]], &p1 = mesh.nodes[tri[1]], &p2 = mesh.nodes[tri[2]];
  return 0.5 * ((p1 - p0).x() * (p2 - p0).y() - (p2 - p0).x() * (p1 - p0).y());
}

// The facet's geometry from its current end nodes (those of its first triangle).
InterfaceGeometry facet_geometry(const SolidModel& model, int f) {
  const Mesh& mesh = model.mesh();
  const Facet& facet = model.topology().facets()[f];
  const Triangle& t0 = mesh.triangles[facet.triangle[0]];
  return InterfaceGeometry::from_nodes(mesh.nodes[t0[facet.local_edge[0]]], mesh.nodes[t0[(facet.local_edge[0] + 1) % 3]]);
}

int local_index(const Triangle& tri, int node) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == node) return k;
  return -1;
}

// Interfaces at each current node (a tip node is shared by both faces of the one behind it),
// as (node, interface) pairs sorted by node: only the
// crack's few hundred nodes have any, so no per-node table of the whole mesh is made at each
// insertion check (it was a vector per node, ~1 % of a coupled KGD's solid time in allocation).
class InterfacesAtNodes {
 public:
  explicit InterfacesAtNodes(const SolidModel& model) {
    for (int i = 0; i < static_cast<int>(model.interfaces().size()); ++i) {
      const InterfaceNodes nodes = model.interface_nodes(i);
      for (int n : {nodes.face0[0], nodes.face0[1], nodes.face1[0], nodes.face1[1]}) pairs_.emplace_back(n, i);
    }
    std::sort(pairs_.begin(), pairs_.end());
    pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
  }
  // The interfaces at node n, in increasing order.
  struct Range {
    const std::pair<int, int>* first;
    const std::pair<int, int>* last;
    struct Iterator {
      const std::pair<int, int>* p;
      int operator*() const { return p->second; }
      Iterator& operator++() { return ++p, *this; }
      bool operator!=(const Iterator& o) const { return p != o.p; }
    };
    Iterator begin() const { return {first}; }
    Iterator end() const { return {last}; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
    int front() const { return first->second; }
  };
  Range operator[](int n) const {
    const auto lo = std::lower_bound(pairs_.begin(), pairs_.end(), std::pair{n, INT_MIN});
    auto hi = lo;
    while (hi != pairs_.end() && hi->first == n) ++hi;
    return {pairs_.data() + (lo - pairs_.begin()), pairs_.data() + (hi - pairs_.begin())};
  }

 private:
  std::vector<std::pair<int, int>> pairs_;
};

// The force across facet f on the wedge of its triangle `side` at the crack tip, and f's
// outward normal from that wedge; nullopt where f does not start at a tip.
std::optional<std::pair<Vec2, Vec2>> force_across(const SolidModel& model, int f, int side,
                                                  const InterfacesAtNodes& interfaces_at) {
  const Mesh& mesh = model.mesh();
  const Facet& facet = model.topology().facets()[f];
  if (facet.boundary() || facet.cracked()) return std::nullopt;
  // The facet's current end nodes, from its first triangle.
  const Triangle& t0 = mesh.triangles[facet.triangle[0]];
  const int a = t0[facet.local_edge[0]], b = t0[(facet.local_edge[0] + 1) % 3];
  const bool at_a = interfaces_at[a].size() == 1, at_b = interfaces_at[b].size() == 1;
  if (at_a == at_b) return std::nullopt;  // no tip here, or a crack at both ends
  const int n = at_a ? a : b, far = at_a ? b : a;
  const int behind = interfaces_at[n].front();
  const InterfaceNodes in = model.interface_nodes(behind);
  if (!(in.face0[0] == in.face1[0] && in.face0[0] == n) && !(in.face0[1] == in.face1[1] && in.face0[1] == n))
    return std::nullopt;  // n is not the closed end of the interface behind: not a tip
  // The wedge S of n's fan on the side of f's triangle `side`: across edges through n other
  // than f (cracked edges separate by themselves: their nodes are duplicated).
  const std::vector<int>& fan = model.topology().fan(n);
  std::vector<int> wedge{facet.triangle[side]};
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
  if (std::find(wedge.begin(), wedge.end(), facet.triangle[1 - side]) != wedge.end()) return std::nullopt;
  Vec2 internal(0, 0);
  for (int t : wedge) internal += triangle_force_at(model, t, local_index(mesh.triangles[t], n));
  // The interface behind acts on S through the face whose triangle lies in S.
  const Facet& cracked = model.topology().facets()[model.interfaces()[behind].facet];
  const int face = std::find(wedge.begin(), wedge.end(), cracked.triangle[0]) != wedge.end() ? 0 : 1;
  const Eigen::Matrix<double, 8, 1> load = model.interface_load(behind, model.u);
  const int k = (face == 0 ? in.face0[0] : in.face1[0]) == n ? 0 : 1;
  const Vec2 on_face = load.segment<2>(2 * (2 * face + k));
  // Residual form r = f_ext - f_int + f_interface: at equilibrium of S at n, the force
  // across f on S is f_int,S(n) - f_interface,S(n). Out of equilibrium (a few DR sub-steps)
  // n moves as one point, m_n a = r_n, and S's share of its mass m_S a is the rest of S's
  // balance: F = f_int,S - f_interface,S + (m_S / m_n) r_n — exact for the lumped-mass
  // equations of motion, damped or not (m (a + c v) = r splits the same way), and the two
  // wedges' forces are then equal and opposite, as the facet's must be. The shares are of the
  // physical masses: a node whose mass is scaled (SolidModel::scale_masses_to_step) has all of
  // its triangles' shares scaled alike, so S's share is m_S over the fan's, as unscaled.
  Vec2 across = internal - on_face;
  if (model.mass()[2 * n] > 0) {
    Vec2 r_n(0, 0);
    double m_s = 0, m_n = 0;
    for (int t : fan) {
      r_n -= triangle_force_at(model, t, local_index(mesh.triangles[t], n));
      const double m_t = model.material_of(t).density_kg_per_m3 * triangle_area(mesh, t) / 3.0;
      m_n += m_t;
      if (std::find(wedge.begin(), wedge.end(), t) != wedge.end()) m_s += m_t;
    }
    for (int i : interfaces_at[n]) {
      const InterfaceNodes nodes = model.interface_nodes(i);
      const Eigen::Matrix<double, 8, 1> fi = model.interface_load(i, model.u);
      const int ids[4] = {nodes.face0[0], nodes.face0[1], nodes.face1[0], nodes.face1[1]};
      for (int q = 0; q < 4; ++q)
        if (ids[q] == n) r_n += fi.segment<2>(2 * q);
    }
    r_n += Vec2(model.f_ext[2 * n], model.f_ext[2 * n + 1]);
    across += (m_s / m_n) * r_n;
  }
  // Outward normal of S on f: away from S's triangle.
  const InterfaceGeometry g = InterfaceGeometry::from_nodes(mesh.nodes[a], mesh.nodes[b]);
  const Triangle& ts = mesh.triangles[facet.triangle[side]];
  const Vec2 centroid = (mesh.nodes[ts[0]] + mesh.nodes[ts[1]] + mesh.nodes[ts[2]]) / 3.0;
  const Vec2 outward = (0.5 * (mesh.nodes[a] + mesh.nodes[b]) - centroid).dot(g.normal) > 0 ? g.normal : Vec2(-g.normal);
  return std::pair{across, outward};
}

}  // namespace

std::vector<Eigen::Vector2d> tip_force_tractions(const SolidModel& model, const std::vector<int>* only) {
  const int n_facets = static_cast<int>(model.topology().facets().size());
  std::vector<Eigen::Vector2d> out(n_facets, Eigen::Vector2d::Zero());
  const InterfacesAtNodes interfaces_at(model);
  const int count = only ? static_cast<int>(only->size()) : n_facets;
  for (int k = 0; k < count; ++k) {
    const int f = only ? (*only)[k] : k;
    out[f] = model.facet_traction(f);
    const auto force = force_across(model, f, 0, interfaces_at);
    if (!force) continue;
    const InterfaceGeometry g = facet_geometry(model, f);
    const Vec2 traction = force->first / (0.5 * g.length_m);
    out[f] = {traction.dot(force->second), traction.dot(g.tangent)};
  }
  return out;
}

std::optional<Vec2> tip_force_on_wedge(const SolidModel& model, int facet, int side) {
  const auto force = force_across(model, facet, side, InterfacesAtNodes(model));
  if (!force) return std::nullopt;
  return force->first;
}

}  // namespace hydrofrac::solid
