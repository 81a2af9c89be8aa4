// Sneddon's pressurised crack (PHYSICS §4): a pre-inserted, cohesionless crack of half-length a
// under uniform pressure p opens as w(x) = 4 p sqrt(a^2 - x^2) / E'. Checked by the direct
// solve on graded meshes, with the error falling under refinement, and once through dynamic
// relaxation on the coarsest mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/linear_static_solve.hpp"
#include "support/sneddon_crack.hpp"

namespace hydrofrac::solid {
namespace {

using testing::kSneddonHalfLength;
using testing::pressurised_crack;
using testing::SneddonCrack;
using testing::sneddon_opening_error;

TEST(Sneddon, OpeningProfileConvergesUnderRefinement) {
  // Linear triangles are too stiff next to the crack-tip singularity, so the opening converges
  // about linearly in h (the compliance error goes with the squared energy-norm error, which is
  // O(h^1/2) for a sqrt singularity under uniform refinement). Measured, relative to w(0):
  //   h = a/5: centre 9.0 %,   |x| <= a/2: 10.3 %
  //   h = a/10:       3.9 %,                4.8 %
  //   h = a/20:       2.2 %,                2.4 %
  // The clamped boundary at 20 a adds O((1/20)^2) = 0.25 %. Asserted: the error falls at an
  // observed order of at least 0.7 per halving, and is below 3 % at h = a/20.
  std::vector<double> centre, inner;
  for (int cells : {5, 10, 20}) {
    SneddonCrack c = pressurised_crack(cells);
    c.model->u = solve_linear_static(*c.model);
    centre.push_back(sneddon_opening_error(c, 0.0));
    inner.push_back(sneddon_opening_error(c, 0.5 * kSneddonHalfLength));
  }
  for (std::size_t k = 1; k < centre.size(); ++k) {
    EXPECT_GT(std::log2(centre[k - 1] / centre[k]), 0.7) << "centre, refinement " << k;
    EXPECT_GT(std::log2(inner[k - 1] / inner[k]), 0.7) << "|x| <= a/2, refinement " << k;
  }
  EXPECT_LT(centre.back(), 0.03) << centre[0] << " " << centre[1] << " " << centre[2];
  EXPECT_LT(inner.back(), 0.03) << inner[0] << " " << inner[1] << " " << inner[2];
}

TEST(Sneddon, DynamicRelaxationReachesTheSameOpening) {
  SneddonCrack c = pressurised_crack(5);
  const Eigen::VectorXd direct = solve_linear_static(*c.model);
  RelaxationSettings s;
  s.tolerance = 1e-6;
  DynamicRelaxation dr(*c.model, s);
  const RelaxationResult r = dr.run_until_converged(500000);
  ASSERT_TRUE(r.converged) << r.residual << " after " << r.iterations;
  EXPECT_LT((c.model->u - direct).norm() / direct.norm(), 1e-4) << r.iterations << " iterations";
}

}  // namespace
}  // namespace hydrofrac::solid
