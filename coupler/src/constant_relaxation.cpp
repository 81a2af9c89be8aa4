#include "hydrofrac/coupler/constant_relaxation.hpp"

namespace hydrofrac::coupler {

Eigen::VectorXd ConstantRelaxation::next(const Eigen::VectorXd& x, const Eigen::VectorXd& hx) {
  last_relaxation_ = omega_;
  return x + omega_ * (hx - x);
}

}  // namespace hydrofrac::coupler
