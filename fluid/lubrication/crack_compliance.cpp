#include "fluid/lubrication/crack_compliance.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hydrofrac::lubrication {

Eigen::MatrixXd displacement_discontinuity_matrix(const std::vector<double>& s, const std::vector<double>& L,
                                                  double plane_modulus_pa) {
  const Eigen::Index n = static_cast<Eigen::Index>(s.size());
  Eigen::MatrixXd A(n, n);
  const double c = plane_modulus_pa / (4.0 * std::numbers::pi);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double a = s[j] - 0.5 * L[j], b = s[j] + 0.5 * L[j];
      A(i, j) = c * (1.0 / (s[i] - a) - 1.0 / (s[i] - b));
    }
  return A;
}

CrackCompliance straight_crack_compliance(const CrackNetwork& net, double plane_modulus_pa) {
  if (!(plane_modulus_pa > 0))
    throw std::invalid_argument("crack compliance: the plane modulus E' = " + std::to_string(plane_modulus_pa) +
                                " Pa must be positive");
  CrackCompliance out;
  std::vector<const CrackCell*> cells;
  for (const CrackCell& c : net.cells)
    if (c.wetted) cells.push_back(&c), out.elements.push_back(c.element);
  if (cells.empty()) throw std::invalid_argument("crack compliance: the network has no wetted cell");

  // The line through the cells: their length-weighted centroid and principal direction.
  double total = 0, cx = 0, cy = 0;
  for (const CrackCell* c : cells) total += c->length_m, cx += c->length_m * c->x, cy += c->length_m * c->y;
  cx /= total, cy /= total;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const CrackCell* c : cells) {
    const Eigen::Vector2d d(c->x - cx, c->y - cy);
    cov += c->length_m * d * d.transpose();
  }
  Eigen::Vector2d dir(1.0, 0.0);
  if (cells.size() > 1) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    dir = eig.eigenvectors().col(1);  // the larger eigenvalue's
  }
  std::vector<double> s, L;
  for (const CrackCell* c : cells) {
    s.push_back((c->x - cx) * dir.x() + (c->y - cy) * dir.y());
    L.push_back(c->length_m);
  }
  const Eigen::MatrixXd A = displacement_discontinuity_matrix(s, L, plane_modulus_pa);
  // A centre on another cell's end makes an entry infinite; two cells on one point, A singular.
  if (A.allFinite()) out.compliance_m_per_pa = Eigen::PartialPivLU<Eigen::MatrixXd>(A).inverse();
  if (!A.allFinite() || !out.compliance_m_per_pa.allFinite())
    throw std::runtime_error("crack compliance: the displacement-discontinuity matrix of " + std::to_string(cells.size()) +
                             " wetted cells is singular (cells projected onto the same point: not one straight crack)");
  return out;
}

}  // namespace hydrofrac::lubrication
