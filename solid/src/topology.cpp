#include "hydrofrac/solid/topology.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace hydrofrac::solid {

Topology::Topology(Mesh& mesh) : mesh_(mesh) {
  const int n = mesh.node_count();
  fans_.assign(n, {});
  origin_facets_.assign(n, {});
  origin_.resize(n);
  for (int i = 0; i < n; ++i) origin_[i] = i;
  std::map<std::pair<int, int>, int> by_edge;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      fans_[a].push_back(t);
      const auto key = std::minmax(a, b);
      auto [it, fresh] = by_edge.try_emplace({key.first, key.second}, facet_count());
      if (fresh) {
        Facet f;
        f.origin_nodes = {a, b};
        f.triangle = {t, -1};
        f.local_edge = {k, 0};
        facets_.push_back(f);
        origin_facets_[a].push_back(it->second);
        origin_facets_[b].push_back(it->second);
      } else {
        Facet& f = facets_[it->second];
        if (f.triangle[1] >= 0)
          throw std::invalid_argument("mesh edge between nodes " + std::to_string(a) + " and " + std::to_string(b) +
                                      " belongs to more than two triangles (" + std::to_string(f.triangle[0]) + ", " +
                                      std::to_string(f.triangle[1]) + ", " + std::to_string(t) + ")");
        f.triangle[1] = t;
        f.local_edge[1] = k;
      }
    }
  }
}

std::array<int, 2> Topology::face_nodes(int facet, int side) const {
  const Facet& f = facets_[facet];
  const Triangle& t = mesh_.triangles[f.triangle[side]];
  const int k = f.local_edge[side];
  if (side == 0) return {t[k], t[(k + 1) % 3]};
  return {t[(k + 1) % 3], t[k]};  // triangle[1] runs along the edge the other way
}

int Topology::find_facet(int a, int b) const {
  for (int f : origin_facets_.at(a)) {
    const auto& o = facets_[f].origin_nodes;
    if ((o[0] == a && o[1] == b) || (o[0] == b && o[1] == a)) return f;
  }
  return -1;
}

Insertion Topology::insert(int facet) {
  Facet& f = facets_.at(facet);
  if (f.boundary())
    throw std::invalid_argument("facet " + std::to_string(facet) + " is on the boundary: no interface element fits there");
  if (f.cracked()) throw std::invalid_argument("facet " + std::to_string(facet) + " already has an interface element");
  Insertion out;
  f.interface = static_cast<int>(interface_facets_.size());
  interface_facets_.push_back(facet);
  out.interface = f.interface;
  // Both end nodes, as currently numbered on side 0 (side 1 shares them until a split).
  const std::array<int, 2> ends = face_nodes(facet, 0);
  for (int node : ends) split_node(node, out.new_nodes);
  ++version_;
  return out;
}

void Topology::split_node(int node, std::vector<std::pair<int, int>>& new_nodes) {
  const std::vector<int> fan = fans_[node];
  const int origin = origin_[node];
  // Union-find over the fan: triangles are joined across uncracked facets at this node.
  std::vector<int> parent(fan.size());
  for (std::size_t i = 0; i < fan.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto position = [&](int t) {
    return static_cast<int>(std::find(fan.begin(), fan.end(), t) - fan.begin());
  };
  for (int fi : origin_facets_[origin]) {
    const Facet& g = facets_[fi];
    if (g.cracked() || g.boundary()) continue;
    const int a = position(g.triangle[0]), b = position(g.triangle[1]);
    if (a < static_cast<int>(fan.size()) && b < static_cast<int>(fan.size())) parent[find(a)] = find(b);
  }
  std::map<int, std::vector<int>> groups;  // root -> triangles
  for (std::size_t i = 0; i < fan.size(); ++i) groups[find(static_cast<int>(i))].push_back(fan[i]);
  if (groups.size() < 2) return;
  // The first group keeps the node; every other group gets a copy at the same position.
  bool first = true;
  for (auto& [root, triangles] : groups) {
    if (first) {
      fans_[node] = triangles;
      first = false;
      continue;
    }
    const int copy = mesh_.node_count();
    mesh_.nodes.push_back(mesh_.nodes[node]);
    origin_.push_back(origin);
    fans_.push_back(triangles);
    for (int t : triangles)
      for (int& v : mesh_.triangles[t])
        if (v == node) v = copy;
    new_nodes.emplace_back(copy, node);
  }
}

}  // namespace hydrofrac::solid
