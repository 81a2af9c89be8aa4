// T3 elements and the bulk assembly: the patch test (a linear displacement field is reproduced
// to round-off by a distorted mesh) and the element's own consistency.
#include "hydrofrac/solid/t3_element.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include "hydrofrac/solid/solid_model.hpp"
#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

using testing::make_model;

TEST(T3, RigidBodyMotionsMakeNoForce) {
  const T3 e = T3::from_nodes({0, 0}, {2, 0.3}, {0.5, 1.7});
  const Eigen::Matrix3d D = testing::rock().elasticity(PlaneModel::Strain);
  Vector6 translation, rotation;
  translation << 1, 2, 1, 2, 1, 2;
  rotation << 0, 0, -0.3, 2, -1.7, 0.5;  // u = (-y, x)
  // Round-off of forces of order D: 1e-15 D.
  EXPECT_LT(e.internal_force(D, translation).norm(), 1e-15 * D.norm());
  EXPECT_LT(e.internal_force(D, rotation).norm(), 1e-15 * D.norm());
}

TEST(T3, StiffnessIsSymmetricWithThreeZeroModes) {
  const T3 e = T3::from_nodes({0, 0}, {1, 0}, {0.2, 0.9});
  const Eigen::Matrix<double, 6, 6> k = e.stiffness(testing::rock().elasticity(PlaneModel::Stress));
  EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(k);
  int zero = 0;
  for (int i = 0; i < 6; ++i) zero += std::abs(eig.eigenvalues()[i]) < 1e-9 * k.norm();
  EXPECT_EQ(zero, 3);
}

TEST(PatchTest, DistortedMeshReproducesALinearFieldToRoundOff) {
  // Prescribe u = A x + b on the boundary, solve for the interior: the interior must follow the
  // same linear field and every element must carry the same stress D A.
  Mesh mesh = structured_rectangle(0, 0, 1, 1, 6, 6);
  testing::perturb_interior(mesh, 0, 0, 1, 1, 1.0 / 6, 0.3);
  auto model = make_model(std::move(mesh));
  Eigen::Matrix2d A;
  A << 1e-3, 2e-4, -5e-4, 3e-3;
  const Vec2 b(1e-4, -2e-4);
  const Mesh& m = model->mesh();
  const int n = model->dofs();
  Eigen::VectorXd exact(n);
  std::vector<char> boundary(n, 0);
  for (int i = 0; i < m.node_count(); ++i) {
    exact.segment<2>(2 * i) = A * m.nodes[i] + b;
    const Vec2& p = m.nodes[i];
    const bool on = p.x() < 1e-12 || p.x() > 1 - 1e-12 || p.y() < 1e-12 || p.y() > 1 - 1e-12;
    boundary[2 * i] = boundary[2 * i + 1] = on;
  }
  // Interior block solve: K_ii u_i = -K_ib u_b.
  const Eigen::SparseMatrix<double> K = model->stiffness_matrix();
  std::vector<int> interior, map(n, -1);
  for (int d = 0; d < n; ++d)
    if (!boundary[d]) map[d] = static_cast<int>(interior.size()), interior.push_back(d);
  std::vector<Eigen::Triplet<double>> kii;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(interior.size());
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      if (map[it.row()] < 0) continue;
      if (map[col] >= 0) kii.emplace_back(map[it.row()], map[col], it.value());
      else rhs[map[it.row()]] -= it.value() * exact[col];
    }
  Eigen::SparseMatrix<double> Kii(interior.size(), interior.size());
  Kii.setFromTriplets(kii.begin(), kii.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(Kii);
  ASSERT_EQ(solver.info(), Eigen::Success);
  const Eigen::VectorXd ui = solver.solve(rhs);
  double worst = 0;
  for (std::size_t k = 0; k < interior.size(); ++k) worst = std::max(worst, std::abs(ui[k] - exact[interior[k]]));
  EXPECT_LT(worst, 1e-14) << "largest interior displacement error [m]";
  model->u = exact;
  const Eigen::Vector3d expected =
      testing::rock().elasticity(PlaneModel::Strain) * Eigen::Vector3d(A(0, 0), A(1, 1), A(0, 1) + A(1, 0));
  for (int t = 0; t < m.triangle_count(); ++t)
    EXPECT_LT((model->stress(t) - expected).norm(), 1e-9 * expected.norm()) << "triangle " << t;
}

TEST(BulkKernel, MatchesThePlainElementByElementAssembly) {
  // SolidModel::evaluate writes A B^T D B u out for the sparse B; compare it with the plain
  // dense T3::internal_force assembled element by element, on a distorted mesh with two
  // materials and a random displacement.
  Mesh mesh = structured_rectangle(0, 0, 1, 1, 7, 5);
  testing::perturb_interior(mesh, 0, 0, 1, 1, 0.2, 0.3);
  for (int t = 0; t < mesh.triangle_count(); t += 3) mesh.material[t] = 1;
  Mesh copy = mesh;
  const Topology probe(copy);
  SolidModel model(mesh, {testing::rock(), ElasticMaterial{50e9, 0.3, 3000}}, {testing::strong()},
                   std::vector<int>(probe.facet_count(), 0));
  Eigen::VectorXd u = Eigen::VectorXd::Random(model.dofs()) * 1e-4;
  Forces f;
  model.evaluate(u, f);
  Eigen::VectorXd plain = Eigen::VectorXd::Zero(model.dofs());
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    const T3 e = T3::from_nodes(mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]);
    Vector6 ue;
    for (int k = 0; k < 3; ++k) ue.segment<2>(2 * k) = u.segment<2>(2 * tri[k]);
    const Vector6 fe = e.internal_force(model.material_of(t).elasticity(PlaneModel::Strain), ue);
    for (int k = 0; k < 3; ++k) plain.segment<2>(2 * tri[k]) += fe.segment<2>(2 * k);
  }
  EXPECT_LT((f.internal - plain).norm(), 1e-13 * plain.norm());
}

TEST(Mesh, InvertedTriangleIsRejectedWithItsId) {
  Mesh m = structured_rectangle(0, 0, 1, 1, 2, 2);
  std::swap(m.triangles[5][1], m.triangles[5][2]);
  try {
    m.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what();
  }
}

TEST(Mesh, DegenerateTriangleIsRejectedWithItsId) {
  Mesh m = structured_rectangle(0, 0, 1, 1, 2, 2);
  m.nodes.push_back({0.25, 0.0});
  m.triangles.push_back({0, 1, m.node_count() - 1});  // three collinear points on y = 0
  m.material.push_back(0);
  try {
    m.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 8"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydrofrac::solid
