#pragma once
// The constant-strain triangle (T3): strain-displacement matrix, stiffness, internal force and
// stress (paper sec. 3.1: "the nodal internal forces of the element can be calculated from its
// stresses tensor"). Unit thickness.
#include <Eigen/Core>

#include "hydrofrac/solid/mesh.hpp"

namespace hydrofrac::solid {

using Matrix36 = Eigen::Matrix<double, 3, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct T3 {
  double area_m2 = 0;
  Matrix36 B;  // strain = B u_e, u_e = (u0x, u0y, u1x, u1y, u2x, u2y)

  static T3 from_nodes(const Vec2& a, const Vec2& b, const Vec2& c);

  // f_int = A B^T D B u_e  (virtual work, constant stress)
  Vector6 internal_force(const Eigen::Matrix3d& D, const Vector6& u) const {
    return area_m2 * B.transpose() * (D * (B * u));
  }
  Eigen::Matrix<double, 6, 6> stiffness(const Eigen::Matrix3d& D) const { return area_m2 * B.transpose() * D * B; }
  Eigen::Vector3d stress(const Eigen::Matrix3d& D, const Vector6& u) const { return D * (B * u); }
};

}  // namespace hydrofrac::solid
