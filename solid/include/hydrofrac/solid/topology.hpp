#pragma once
// Mesh topology for adaptive insertion of interface elements (paper fig. 2; TopS rule of
// Celes, Paulino & Espinha, IJNME 64, 2005; PHYSICS §2):
//
//   * facets (edges) know their one or two triangles and each triangle's local edge;
//   * nodes know their element fan;
//   * insert(facet) marks the facet cracked, creates a 4-node interface element on it and
//     splits every node of the facet whose fan, with triangles connected only across uncracked
//     facets, falls apart: one copy per connected group. A crack-tip node keeps a connected fan
//     and is not duplicated; a boundary node is split by its first cracked facet.
//
// Node copies are appended to the mesh; triangles keep their ids and are renumbered in place.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "hydrofrac/solid/mesh.hpp"

namespace hydrofrac::solid {

struct Facet {
  std::array<int, 2> origin_nodes{};   // end nodes of the input mesh (never renumbered)
  std::array<int, 2> triangle{-1, -1}; // side 0 and side 1 (-1: boundary facet)
  std::array<int, 2> local_edge{};     // edge k of a triangle joins its nodes k and k + 1
  int interface = -1;                  // interface element on this facet, or -1

  bool boundary() const { return triangle[1] < 0; }
  bool cracked() const { return interface >= 0; }
};

struct Insertion {
  int interface = -1;
  std::vector<std::pair<int, int>> new_nodes;  // (copy, node it was copied from)
};

class Topology {
 public:
  // Builds facets and fans of `mesh`; the mesh must outlive the topology and is changed by
  // insert(). Throws std::invalid_argument for a non-manifold edge (three triangles).
  explicit Topology(Mesh& mesh);

  const std::vector<Facet>& facets() const { return facets_; }
  int facet_count() const { return static_cast<int>(facets_.size()); }
  const std::vector<int>& interfaces() const { return interface_facets_; }  // interface -> facet
  const std::vector<int>& fan(int node) const { return fans_[node]; }
  int origin(int node) const { return origin_[node]; }
  std::uint64_t version() const { return version_; }

  // Current node ids of face `side` of `facet`, in face 0's order (node 1 -> node 2 counter-
  // clockwise in triangle[0]); the normal points from face 0 to face 1, to the right of
  // node 1 -> node 2 (PHYSICS §2).
  std::array<int, 2> face_nodes(int facet, int side) const;

  // Throws std::invalid_argument for a boundary or already cracked facet.
  Insertion insert(int facet);

  // Facet between two input-mesh nodes, or -1.
  int find_facet(int origin_a, int origin_b) const;

 private:
  void split_node(int node, std::vector<std::pair<int, int>>& new_nodes);

  Mesh& mesh_;
  std::vector<Facet> facets_;
  std::vector<std::vector<int>> fans_;             // node -> triangles
  std::vector<std::vector<int>> origin_facets_;    // input node -> facets touching it
  std::vector<int> origin_;                        // node -> input node
  std::vector<int> interface_facets_;
  std::uint64_t version_ = 0;
};

}  // namespace hydrofrac::solid
