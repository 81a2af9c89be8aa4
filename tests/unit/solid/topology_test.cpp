// Topology under insertion: node duplication follows the TopS rule (one copy per connected
// group of the fan; crack tips are not split; boundary nodes are split by their first cracked
// facet), and random insertion sequences keep every invariant.
#include "hydrofrac/solid/topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace hydrofrac::solid {
namespace {

double total_area(const Mesh& m) {
  double a = 0;
  for (int t = 0; t < m.triangle_count(); ++t) a += m.signed_area(t);
  return a;
}

// Number of groups the fan of `node` makes when triangles connect only across uncracked facets.
int fan_groups(const Topology& topo, const Mesh& m, int node) {
  const std::vector<int>& fan = topo.fan(node);
  std::set<int> seen{fan.front()};
  std::vector<int> stack{fan.front()};
  while (!stack.empty()) {
    const int t = stack.back();
    stack.pop_back();
    for (const Facet& f : topo.facets()) {
      if (f.cracked() || f.boundary()) continue;
      const int other = f.triangle[0] == t ? f.triangle[1] : (f.triangle[1] == t ? f.triangle[0] : -1);
      if (other < 0 || !std::count(fan.begin(), fan.end(), other)) continue;
      // the facet must touch this node
      const auto& tri = m.triangles[t];
      const int k = f.triangle[0] == t ? f.local_edge[0] : f.local_edge[1];
      if (tri[k] != node && tri[(k + 1) % 3] != node) continue;
      if (seen.insert(other).second) stack.push_back(other);
    }
  }
  return static_cast<int>(fan.size() == seen.size() ? 1 : 2);
}

void expect_invariants(const Topology& topo, const Mesh& m, int triangles, double area) {
  EXPECT_EQ(m.triangle_count(), triangles) << "a triangle was lost or duplicated";
  EXPECT_NEAR(total_area(m), area, 1e-12 * area);
  std::vector<int> uses(m.node_count(), 0);
  for (const Triangle& t : m.triangles)
    for (int n : t) {
      ASSERT_GE(n, 0);
      ASSERT_LT(n, m.node_count());
      ++uses[n];
    }
  for (int n = 0; n < m.node_count(); ++n) {
    EXPECT_GT(uses[n], 0) << "node " << n << " belongs to no triangle";
    EXPECT_EQ(static_cast<int>(topo.fan(n).size()), uses[n]) << "fan of node " << n;
    EXPECT_EQ(fan_groups(topo, m, n), 1) << "node copy " << n << " has a disconnected fan";
    EXPECT_TRUE((m.nodes[n] - m.nodes[topo.origin(n)]).norm() == 0) << "a copy moved";
  }
  for (int i = 0; i < static_cast<int>(topo.interfaces().size()); ++i) {
    const int f = topo.interfaces()[i];
    for (int side : {0, 1}) {
      const auto nodes = topo.face_nodes(f, side);
      for (int k : {0, 1}) ASSERT_LT(nodes[k], m.node_count());
      // each face is a geometric copy of the facet
      const auto o = topo.facets()[f].origin_nodes;
      const std::set<int> ends{topo.origin(nodes[0]), topo.origin(nodes[1])};
      EXPECT_EQ(ends, (std::set<int>{o[0], o[1]})) << "interface " << i << " side " << side;
    }
  }
}

// Facet along y = y0 between grid columns i and i + 1 of a structured mesh.
int horizontal_facet(const Topology& topo, int nx, int i, int j) {
  return topo.find_facet(j * (nx + 1) + i, j * (nx + 1) + i + 1);
}

TEST(Topology, OneInteriorFacetDuplicatesNothing) {
  Mesh m = structured_rectangle(0, 0, 4, 4, 4, 4);
  Topology topo(m);
  const int nodes = m.node_count();
  const Insertion ins = topo.insert(horizontal_facet(topo, 4, 1, 2));
  EXPECT_TRUE(ins.new_nodes.empty());  // both ends are crack tips
  EXPECT_EQ(m.node_count(), nodes);
  EXPECT_EQ(topo.version(), 1u);
}

TEST(Topology, TwoCollinearFacetsSplitTheirSharedNodeOnly) {
  Mesh m = structured_rectangle(0, 0, 4, 4, 4, 4);
  Topology topo(m);
  topo.insert(horizontal_facet(topo, 4, 1, 2));
  const Insertion ins = topo.insert(horizontal_facet(topo, 4, 2, 2));
  ASSERT_EQ(ins.new_nodes.size(), 1u);
  EXPECT_EQ(topo.origin(ins.new_nodes[0].first), 2 * 5 + 2);  // the middle node (2, 2)
  // The two faces of the second facet now have different nodes at the shared end (input node
  // 12) and still share the crack tip (input node 13).
  const int f = horizontal_facet(topo, 4, 2, 2);
  const auto face0 = topo.face_nodes(f, 0), face1 = topo.face_nodes(f, 1);
  for (int k : {0, 1}) {
    if (topo.origin(face0[k]) == 12) EXPECT_NE(face0[k], face1[k]);
    else EXPECT_EQ(face0[k], face1[k]);
  }
}

TEST(Topology, BoundaryNodeIsSplitByItsFirstCrackedFacet) {
  Mesh m = structured_rectangle(0, 0, 4, 4, 4, 4);
  Topology topo(m);
  const Insertion ins = topo.insert(horizontal_facet(topo, 4, 0, 2));  // touches x = 0
  ASSERT_EQ(ins.new_nodes.size(), 1u);
  EXPECT_EQ(topo.origin(ins.new_nodes[0].first), 2 * 5 + 0);
}

TEST(Topology, BoundaryAndRepeatedInsertionsAreRefused) {
  Mesh m = structured_rectangle(0, 0, 2, 2, 2, 2);
  Topology topo(m);
  EXPECT_THROW(topo.insert(horizontal_facet(topo, 2, 0, 0)), std::invalid_argument);  // y = 0 edge
  const int f = horizontal_facet(topo, 2, 0, 1);
  topo.insert(f);
  EXPECT_THROW(topo.insert(f), std::invalid_argument);
}

TEST(Topology, RandomInsertionSequencesKeepEveryInvariant) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    Mesh m = structured_rectangle(0, 0, 1, 1, 7, 6);
    const int triangles = m.triangle_count();
    const double area = total_area(m);
    Topology topo(m);
    std::vector<int> interior;
    for (int f = 0; f < topo.facet_count(); ++f)
      if (!topo.facets()[f].boundary()) interior.push_back(f);
    std::mt19937 rng(seed);
    std::shuffle(interior.begin(), interior.end(), rng);
    const int count = static_cast<int>(interior.size()) * (seed % 2 ? 1 : 2) / 3;  // up to every interior facet
    for (int k = 0; k < count; ++k) topo.insert(interior[k]);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_invariants(topo, m, triangles, area);
    EXPECT_EQ(topo.version(), static_cast<std::uint64_t>(count));
    // TopS count, computed independently: each input node has as many copies as its original
    // fan has groups of triangles joined across uncracked facets at that node.
    std::vector<int> copies(m.node_count(), 0);
    for (int n = 0; n < m.node_count(); ++n) ++copies[topo.origin(n)];
    for (int o = 0; o < (7 + 1) * (6 + 1); ++o) {
      std::vector<int> fan;
      for (int t = 0; t < m.triangle_count(); ++t)
        for (int n : m.triangles[t])
          if (topo.origin(n) == o) fan.push_back(t);
      std::vector<int> group(fan.size());
      for (std::size_t i = 0; i < fan.size(); ++i) group[i] = static_cast<int>(i);
      bool changed = true;
      while (changed) {  // label propagation: small fans, clarity over speed
        changed = false;
        for (const Facet& f : topo.facets()) {
          if (f.cracked() || f.boundary() || (f.origin_nodes[0] != o && f.origin_nodes[1] != o)) continue;
          const auto a = std::find(fan.begin(), fan.end(), f.triangle[0]) - fan.begin();
          const auto b = std::find(fan.begin(), fan.end(), f.triangle[1]) - fan.begin();
          const int g = std::min(group[a], group[b]);
          if (group[a] != g || group[b] != g) group[a] = group[b] = g, changed = true;
        }
      }
      EXPECT_EQ(copies[o], static_cast<int>(std::set<int>(group.begin(), group.end()).size())) << "input node " << o;
    }
  }
}

TEST(Topology, CrackingEveryFacetSeparatesEveryTriangle) {
  Mesh m = structured_rectangle(0, 0, 1, 1, 3, 3);
  Topology topo(m);
  for (int f = 0; f < topo.facet_count(); ++f)
    if (!topo.facets()[f].boundary()) topo.insert(f);
  EXPECT_EQ(m.node_count(), 3 * m.triangle_count());
  for (int n = 0; n < m.node_count(); ++n) EXPECT_EQ(topo.fan(n).size(), 1u);
}

}  // namespace
}  // namespace hydrofrac::solid
