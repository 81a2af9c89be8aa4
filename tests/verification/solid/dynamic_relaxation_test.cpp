// Dynamic relaxation: its equilibrium equals a direct sparse solve of the same linear system,
// both damping modes converge, and a step above the stable one is refused with both numbers;
// mass scaling holds a larger step with mass on the crack's nodes alone and the same equilibrium.
#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/linear_static_solve.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <cstring>
#include <omp.h>
#include <sstream>

#include "support/sneddon_crack.hpp"
#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

using testing::make_model;

// A 2 m x 1 m plate clamped on the left, pulled and sheared on the right edge.
std::unique_ptr<SolidModel> loaded_plate(int nx, int ny) {
  Mesh mesh = structured_rectangle(0, 0, 2, 1, nx, ny);
  testing::perturb_interior(mesh, 0, 0, 2, 1, 1.0 / ny, 0.2);
  auto model = make_model(std::move(mesh));
  const Mesh& m = model->mesh();
  for (int i = 0; i < m.node_count(); ++i) {
    if (m.nodes[i].x() < 1e-12) {
      model->fix(i, 0);
      model->fix(i, 1);
    }
    if (m.nodes[i].x() > 2 - 1e-12) {
      model->f_ext[2 * i] = 1e5 / (ny + 1);
      model->f_ext[2 * i + 1] = -3e4 / (ny + 1);
    }
  }
  return model;
}

class DrAgainstDirect : public ::testing::TestWithParam<Damping> {};

TEST_P(DrAgainstDirect, EquilibriumMatchesTheSparseSolveWithinTheTolerance) {
  auto model = loaded_plate(16, 8);
  const Eigen::VectorXd exact = solve_linear_static(*model);
  RelaxationSettings s;
  s.damping = GetParam();
  s.tolerance = 1e-7;
  DynamicRelaxation dr(*model, s);
  const RelaxationResult r = dr.run_until_converged(200000);
  ASSERT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
  // The displacement error is K^-1 r; with the residual left mostly in the lowest mode it is
  // about residual x ||u|| (the lowest mode's share of the load is O(1) for this plate). Allow
  // 10x the DR tolerance.
  const double error = (model->u - exact).norm() / exact.norm();
  EXPECT_LT(error, 10 * s.tolerance) << "iterations " << r.iterations;
  RecordProperty("iterations", static_cast<int>(r.iterations));
}

INSTANTIATE_TEST_SUITE_P(BothDampings, DrAgainstDirect, ::testing::Values(Damping::Fixed, Damping::Adaptive));

TEST(DynamicRelaxation, StepAboveTheStableOneIsRefusedWithBothNumbers) {
  auto model = loaded_plate(8, 4);
  const double stable = model->stable_time_step();
  RelaxationSettings s;
  s.dt_s = 1.5 * stable;
  try {
    DynamicRelaxation dr(*model, s);
    FAIL() << "a step of 1.5x the stable one was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    std::ostringstream a, b;
    a << s.dt_s;
    b << stable;
    EXPECT_NE(msg.find(a.str()), std::string::npos) << msg;
    EXPECT_NE(msg.find(b.str()), std::string::npos) << msg;
  }
}

TEST(DynamicRelaxation, StableStepIsSafeButNotWasteful) {
  // Independent check: the exact critical step of central differences is 2 / omega_max, with
  // omega_max^2 the largest eigenvalue of M^-1/2 K M^-1/2 (dense solve on a small mesh).
  auto model = loaded_plate(8, 4);
  const Eigen::MatrixXd K(model->stiffness_matrix());
  const Eigen::VectorXd m_inv_sqrt = model->mass().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = m_inv_sqrt.asDiagonal() * K * m_inv_sqrt.asDiagonal();
  const double omega_max = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff());
  const double critical = 2.0 / omega_max;
  EXPECT_LT(model->stable_time_step(), critical);
  // Measured 0.686 (0.9 x the assembled Gerschgorin bound, itself 0.76 of the exact step); the
  // element-by-element sum of |K_e| it replaced gave 0.606, below this bound.
  EXPECT_GT(model->stable_time_step(), 0.65 * critical);
}

// Mass scaling: Sneddon's open crack (10 elements per half-length), whose interface elements'
// penalty rows make its crack nodes the stiffest, run at 1.3x its stable step.
TEST(MassScaling, HoldsTheStepWithMassOnTheInterfacesNodesAlone) {
  testing::SneddonCrack crack = testing::pressurised_crack(10);
  SolidModel& m = *crack.model;
  const Eigen::VectorXd physical = m.mass();
  const double stable = m.stable_time_step(), dt = 1.3 * stable;
  RelaxationSettings s;
  s.dt_s = dt;
  EXPECT_THROW(DynamicRelaxation(m, s), std::invalid_argument) << "unscaled, the step is refused";
  m.scale_masses_to_step(dt);
  EXPECT_GE(m.stable_time_step(), dt);
  EXPECT_LT(m.stable_time_step(), dt * (1 + 1e-6)) << "the least mass that holds it, not more";
  std::vector<char> at_interface(m.mesh().node_count(), 0);
  for (int i = 0; i < static_cast<int>(m.interfaces().size()); ++i) {
    const InterfaceNodes n = m.interface_nodes(i);
    for (int node : {n.face0[0], n.face0[1], n.face1[0], n.face1[1]}) at_interface[node] = 1;
  }
  int scaled = 0;
  double added = 0;
  for (int node = 0; node < m.mesh().node_count(); ++node) {
    if (m.mass()[2 * node] == physical[2 * node]) continue;
    ++scaled;
    added += m.mass()[2 * node] - physical[2 * node];
    EXPECT_TRUE(at_interface[node]) << "node " << node << " is no interface's";
    EXPECT_EQ(m.mass()[2 * node], m.mass()[2 * node + 1]) << "isotropic";
  }
  EXPECT_GT(scaled, 0);
  EXPECT_NEAR(m.added_mass_fraction(), added / (0.5 * physical.sum()), 1e-12);
  EXPECT_NO_THROW(DynamicRelaxation(m, s));
}

TEST(MassScaling, LeavesTheEquilibriumAsItWas) {
  // The masses set the path, not the end: DR at the scaled step relaxes to the direct solve.
  testing::SneddonCrack crack = testing::pressurised_crack(10);
  SolidModel& m = *crack.model;
  const Eigen::VectorXd exact = solve_linear_static(m);
  RelaxationSettings s;
  s.dt_s = 1.3 * m.stable_time_step();
  s.tolerance = 1e-8;
  m.scale_masses_to_step(s.dt_s);
  DynamicRelaxation dr(m, s);
  const RelaxationResult r = dr.run_until_converged(400000);
  ASSERT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
  // As for the plate above: the displacement error about the residual times ||u||; 10x.
  EXPECT_LT((m.u - exact).norm(), 10 * s.tolerance * exact.norm()) << r.iterations << " iterations";
}

TEST(MassScaling, IsAFunctionOfTheTopology) {
  // A replayed state (restart, Restore) inserts its facets again and rescales: the masses
  // must not depend on whether the scaling came before or after an insertion.
  testing::SneddonCrack a = testing::pressurised_crack(10), b = testing::pressurised_crack(10);
  const double dt = 1.3 * a.model->stable_time_step();
  int facet = -1;  // an interior facet of the crack's row, not yet cracked
  const Topology& topo = a.model->topology();
  for (int f = 0; f < topo.facet_count() && facet < 0; ++f) {
    const auto& o = topo.facets()[f].origin_nodes;
    const Vec2 p = a.model->mesh().nodes[o[0]], q = a.model->mesh().nodes[o[1]];
    if (!topo.facets()[f].boundary() && std::abs(p.y()) < 1e-12 && std::abs(q.y()) < 1e-12 &&
        std::min(p.x(), q.x()) >= testing::kSneddonHalfLength - 1e-12)
      facet = f;
  }
  ASSERT_GE(facet, 0);
  a.model->scale_masses_to_step(dt);
  a.model->insert_interface(facet);
  b.model->insert_interface(facet);
  b.model->scale_masses_to_step(dt);
  ASSERT_EQ(a.model->mass().size(), b.model->mass().size());
  EXPECT_TRUE(a.model->mass() == b.model->mass());
  EXPECT_EQ(a.model->added_mass_fraction(), b.model->added_mass_fraction());
}

TEST(DynamicRelaxation, FixedStepsFollowTheDampedCentralDifferenceRecurrence) {
  // An independent march of the header's recurrence with the assembled stiffness (dense), the
  // lumped masses and a given damping c, from rest: after exactly 37 steps (the coupled
  // schedule's n_sc) the displacement must be the same. The DR computes r from the element
  // loop, the reference from K u, so agreement is to round-off (1e-10 of ||u||), not bit for bit.
  auto model = loaded_plate(8, 4);
  const Eigen::MatrixXd K(model->stiffness_matrix());
  const Eigen::VectorXd m = model->mass(), f = model->f_ext;
  RelaxationSettings s;
  s.damping = Damping::Fixed;
  s.damping_per_s = 0.3 / model->stable_time_step();
  DynamicRelaxation dr(*model, s);
  const double h = dr.time_step(), c = s.damping_per_s;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(f.size()), v = u;
  for (int n = 0; n < 37; ++n) {
    const Eigen::VectorXd r = f - K * u;
    for (int d = 0; d < u.size(); ++d) {
      v[d] = model->fixed[d] ? 0.0 : ((2 - c * h) * v[d] + 2 * h * r[d] / m[d]) / (2 + c * h);
      u[d] += h * v[d];
    }
  }
  const RelaxationResult result = dr.run(37);
  ASSERT_GT(u.norm(), 0);
  EXPECT_LT((model->u - u).norm(), 1e-10 * u.norm());
  // And 37 steps are not equilibrium yet: the residual the run reports is the reference's,
  // ||r|| / max(||f_ext||, ||K u||) over the free dofs.
  Eigen::VectorXd r = f - K * u, ku = K * u, ff = f;
  for (int d = 0; d < u.size(); ++d)
    if (model->fixed[d]) r[d] = ku[d] = ff[d] = 0;
  EXPECT_GT(result.residual, 1e-3);
  EXPECT_EQ(result.iterations, 37u);
  const double reference = r.norm() / std::max(ff.norm(), ku.norm());
  EXPECT_NEAR(result.residual, reference, 1e-8 * reference);
}

TEST(DynamicRelaxation, IsTheSameBitForBitOnOneAndTwoThreads) {
  // Large enough (8e4 triangles and dofs, above the 5e4 where threading starts) that every parallel
  // loop runs threaded: the colour-ordered bulk loop and the chunked norms add in an order
  // that does not depend on the thread count.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto model = loaded_plate(200, 200);
    RelaxationSettings s;
    DynamicRelaxation dr(*model, s);
    const RelaxationResult r = dr.run(200);
    omp_set_num_threads(1);
    return std::make_pair(model->u, r.residual);
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.first.size(), two.first.size());
  EXPECT_EQ(std::memcmp(one.first.data(), two.first.data(), sizeof(double) * one.first.size()), 0);
  EXPECT_EQ(std::memcmp(&one.second, &two.second, sizeof(double)), 0);
}

}  // namespace
}  // namespace hydrofrac::solid
