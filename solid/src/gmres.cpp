#include "hydrofrac/solid/gmres.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hydrofrac::solid {

GmresResult gmres(const LinearOperator& apply_a, const LinearOperator& apply_m_inverse, const Eigen::VectorXd& b,
                  Eigen::VectorXd& x, const GmresSettings& settings) {
  if (x.size() != b.size()) throw std::invalid_argument("gmres: the initial guess and b differ in size");
  GmresResult result;
  const double b_norm = b.norm();
  if (!(b_norm > 0)) {  // A x = 0
    x.setZero();
    result.converged = true;
    return result;
  }
  const int n = static_cast<int>(b.size());
  const int m = std::max(1, settings.restart);
  const double target = settings.tolerance * b_norm;
  Eigen::VectorXd r(n), w(n);
  apply_a(x, w);
  r = b - w;
  double beta = r.norm();
  // V: the Arnoldi basis; Z = M^-1 V, kept so that the update x += Z y needs no further M^-1.
  // Grown as the cycle needs them (most solves need a few of the `restart` allowed).
  std::vector<Eigen::VectorXd> V(1, Eigen::VectorXd(n)), Z;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cs(m), sn(m), g(m + 1);
  while (beta > target && result.iterations < settings.max_iterations) {
    V[0] = r / beta;
    g.setZero();
    g[0] = beta;
    int k = 0;  // columns built in this cycle
    for (; k < m && result.iterations < settings.max_iterations; ++k) {
      if (static_cast<int>(Z.size()) <= k) Z.emplace_back(n), V.emplace_back(n);
      apply_m_inverse(V[k], Z[k]);
      apply_a(Z[k], w);
      ++result.iterations;
      for (int i = 0; i <= k; ++i) {
        H(i, k) = w.dot(V[i]);
        w -= H(i, k) * V[i];
      }
      H(k + 1, k) = w.norm();
      const bool breakdown = !(H(k + 1, k) > 1e-300);  // the exact solution lies in the space
      if (!breakdown) V[k + 1] = w / H(k + 1, k);
      for (int i = 0; i < k; ++i) {  // earlier rotations on the new column
        const double t = cs[i] * H(i, k) + sn[i] * H(i + 1, k);
        H(i + 1, k) = -sn[i] * H(i, k) + cs[i] * H(i + 1, k);
        H(i, k) = t;
      }
      const double d = std::hypot(H(k, k), H(k + 1, k));
      cs[k] = d > 0 ? H(k, k) / d : 1.0;
      sn[k] = d > 0 ? H(k + 1, k) / d : 0.0;
      H(k, k) = d;
      H(k + 1, k) = 0;
      g[k + 1] = -sn[k] * g[k];
      g[k] = cs[k] * g[k];
      if (std::abs(g[k + 1]) <= target || breakdown) {
        ++k;
        break;
      }
    }
    // y = H(0:k, 0:k)^-1 g(0:k), x += Z y.
    Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    for (int i = 0; i < k; ++i) x += y[i] * Z[i];
    apply_a(x, w);
    r = b - w;
    const double next = r.norm();
    if (!std::isfinite(next)) break;
    if (!(next < beta)) {  // stagnation: a restart would repeat the cycle
      beta = next;
      break;
    }
    beta = next;
  }
  result.relative_residual = beta / b_norm;
  result.converged = beta <= target;
  return result;
}

}  // namespace hydrofrac::solid
