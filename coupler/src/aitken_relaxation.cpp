#include "hydrofrac/coupler/aitken_relaxation.hpp"

#include <cmath>

namespace hydrofrac::coupler {

Eigen::VectorXd AitkenRelaxation::next(const Eigen::VectorXd& x, const Eigen::VectorXd& hx) {
  const Eigen::VectorXd r = hx - x;
  if (!previous_residual_ || previous_residual_->size() != r.size()) {
    omega_ = initial_omega_;
  } else {
    const Eigen::VectorXd d = weighted(r - *previous_residual_);
    const double dd = d.squaredNorm();
    // Two equal residuals carry no secant information: keep the last factor.
    if (dd > 0) {
      const double w = -omega_ * weighted(*previous_residual_).dot(d) / dd;
      if (std::isfinite(w)) omega_ = w;
    }
  }
  previous_residual_ = r;
  last_relaxation_ = omega_;
  return x + omega_ * r;
}

}  // namespace hydrofrac::coupler
