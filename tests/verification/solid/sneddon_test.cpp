// Sneddon's pressurised crack (PHYSICS §4): a pre-inserted, cohesionless crack of half-length a
// under uniform pressure p opens as w(x) = 4 p sqrt(a^2 - x^2) / E'. Checked by the direct
// solve on graded meshes, with the error falling under refinement, and once through dynamic
// relaxation on the coarsest mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

TEST(Sneddon, AThinnedGridOpensAsTheStructuredGridWithFarFewerNodes) {
  // The thinned grid keeps the fine rows where the tip singularity is and merges the columns
  // above and below them into cells 1/4 to 1/2 as wide as tall. A coarser conforming mesh is
  // never more compliant, so its error can only grow; the claim is that it grows by little.
  // Measured (largest opening error over |x| <= a/2, / w(0)):
  //   h = a/10: structured 4.78 % (5 848 nodes), thinned 4.79 % (4 864 nodes, 83 %)
  //   h = a/20: structured 2.43 % (13 328 nodes), thinned 2.44 % (10 604 nodes, 80 %)
  // (this fixture's fine rows span |y| <= a, so less is thinned than on a KGD's thin box: 51 %
  // of kgd_verification's nodes). Asserted: within 0.1 point of the structured grid's error
  // at both sizes (measured 0.01 point; a twentieth of the error the mesh has anyway at a/20),
  // with at most 90 % of its nodes.
  for (int cells : {10, 20}) {
    SneddonCrack s = pressurised_crack(cells), t = pressurised_crack(cells, testing::SneddonMesh::Thinned);
    s.model->u = solve_linear_static(*s.model);
    t.model->u = solve_linear_static(*t.model);
    const double es = sneddon_opening_error(s, 0.5 * kSneddonHalfLength), et = sneddon_opening_error(t, 0.5 * kSneddonHalfLength);
    const int ns = s.model->mesh().node_count(), nt = t.model->mesh().node_count();
    std::printf("[ measured ] a/%d: structured %.4f (%d nodes), thinned %.4f (%d nodes)\n", cells, es, ns, et, nt);
    EXPECT_LT(std::abs(et - es), 0.001) << "h = a/" << cells;
    EXPECT_LT(nt, 0.9 * ns);
  }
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
