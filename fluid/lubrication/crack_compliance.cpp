#include "fluid/lubrication/crack_compliance.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hydrofrac::lubrication {

namespace {
constexpr double kOnTheLine = 0.5;  // |cos| of the angle to the line: within 60 degrees
}  // namespace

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
  // Cells on the line enter the DD system with their projected lengths. A cell off it — a branch
  // at more than 60 degrees to the line, or a cell whose projection overlaps another's by more
  // than half (a parallel branch) — would put two DD elements on one stretch of the line (A
  // singular, or so nearly that C blows up: a vertical branch centred on a node of the
  // horizontal crack gave entries of 1e20). It is anticipated alone instead: its own DD
  // element, C_ii = pi L / E', uncoupled. The fixed point is the same either way.
  const std::size_t n = cells.size();
  std::vector<double> projected(n), cosine(n);
  for (std::size_t i = 0; i < n; ++i) {
    const CrackCell* c = cells[i];
    projected[i] = (c->x - cx) * dir.x() + (c->y - cy) * dir.y();
    cosine[i] = std::abs(c->tx * dir.x() + c->ty * dir.y());
  }
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < n; ++i)
    if (cosine[i] >= kOnTheLine) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return projected[a] < projected[b]; });
  std::vector<std::size_t> on_line;
  for (std::size_t i : order) {
    if (!on_line.empty()) {
      const std::size_t prev = on_line.back();
      const double overlap = 0.5 * (cells[prev]->length_m * cosine[prev] + cells[i]->length_m * cosine[i]) -
                             (projected[i] - projected[prev]);
      if (overlap > 0.5 * std::min(cells[prev]->length_m * cosine[prev], cells[i]->length_m * cosine[i])) continue;
    }
    on_line.push_back(i);
  }
  std::vector<double> s, L;
  for (std::size_t i : on_line) s.push_back(projected[i]), L.push_back(cells[i]->length_m * cosine[i]);
  const Eigen::MatrixXd A = displacement_discontinuity_matrix(s, L, plane_modulus_pa);
  // A centre on another cell's end makes an entry infinite; two cells on one point, A singular.
  Eigen::MatrixXd on_line_compliance;
  if (A.allFinite()) on_line_compliance = Eigen::PartialPivLU<Eigen::MatrixXd>(A).inverse();
  if (!A.allFinite() || !on_line_compliance.allFinite())
    throw std::runtime_error("crack compliance: the displacement-discontinuity matrix of " + std::to_string(s.size()) +
                             " wetted cells on the crack's line is singular (cells projected onto the same point)");
  out.compliance_m_per_pa = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < on_line.size(); ++a)
    for (std::size_t b = 0; b < on_line.size(); ++b)
      out.compliance_m_per_pa(static_cast<Eigen::Index>(on_line[a]), static_cast<Eigen::Index>(on_line[b])) =
          on_line_compliance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
  std::vector<char> placed(n, 0);
  for (std::size_t i : on_line) placed[i] = 1;
  for (std::size_t i = 0; i < n; ++i)
    if (!placed[i])
      out.compliance_m_per_pa(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) =
          std::numbers::pi * cells[i]->length_m / plane_modulus_pa;
  out.off_line_cells = static_cast<int>(n - on_line.size());
  return out;
}

}  // namespace hydrofrac::lubrication
