#pragma once
// Small solid models for the solid tests.
#include <memory>
#include <random>

#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid::testing {

inline ElasticMaterial rock() { return {5e9, 0.2, 2500}; }

inline FractureProperties strong() { return {1e6, 1e6, 20, 20, 2, 2}; }

// One material, one fracture property set for every facet.
inline std::unique_ptr<SolidModel> make_model(Mesh mesh, SolidSettings settings = {},
                                              FractureProperties fracture = strong()) {
  Topology probe(mesh);
  const int facets = probe.facet_count();
  return std::make_unique<SolidModel>(std::move(mesh), std::vector<ElasticMaterial>{rock()},
                                      std::vector<FractureProperties>{fracture}, std::vector<int>(facets, 0), settings);
}

// Moves interior nodes of a structured mesh by up to `fraction` of a cell, so that no test
// relies on a regular grid.
inline void perturb_interior(Mesh& m, double x0, double y0, double w, double h, double cell, double fraction,
                             unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-fraction * cell, fraction * cell);
  for (Vec2& p : m.nodes) {
    const bool boundary = std::abs(p.x() - x0) < 1e-12 || std::abs(p.x() - x0 - w) < 1e-12 ||
                          std::abs(p.y() - y0) < 1e-12 || std::abs(p.y() - y0 - h) < 1e-12;
    if (!boundary) p += Vec2(d(rng), d(rng));
  }
}

}  // namespace hydrofrac::solid::testing
