#pragma once
// Sneddon's pressurised crack (PHYSICS §4) on a graded structured mesh, shared by the
// verification test and the error-against-run-time study: a pre-inserted, cohesionless crack
// of half-length a under uniform pressure p opens as w(x) = 4 p sqrt(a^2 - x^2) / E'.
#include <memory>
#include <vector>

#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid::testing {

constexpr double kSneddonHalfLength = 0.1;  // a [m]
constexpr double kSneddonPressure = 1e6;    // p [Pa]
constexpr double kSneddonDomain = 20;       // half-width of the square domain in crack half-lengths

struct SneddonCrack {
  std::unique_ptr<SolidModel> model;
  std::vector<int> interfaces;
};

enum class SneddonMesh { Structured, Thinned };

// Square of half-width 20 a, clamped outside, graded (x1.15 per cell) from h = a / cells at the
// crack (fine box |x| <= 2a, |y| <= a) to coarse cells; the structured grid, or the same grid
// with its columns thinned away from the fine rows (thinned_grid.hpp, its default ratio).
SneddonCrack pressurised_crack(int cells_per_half_length, SneddonMesh mesh = SneddonMesh::Structured);

// Largest |w - w_exact| over the crack nodes with |x| <= x_max, relative to the exact centre
// opening 4 p a / E'.
double sneddon_opening_error(const SneddonCrack& c, double x_max = kSneddonHalfLength);

}  // namespace hydrofrac::solid::testing
