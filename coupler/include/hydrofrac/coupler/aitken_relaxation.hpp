#pragma once
// Aitken's dynamic relaxation (Irons & Tuck 1969; Küttler & Wall, Comput. Mech. 43, 2008,
// eq. 44): with the residual r_k = H(x_k) - x_k,
//
//   omega_k = -omega_{k-1} (r_{k-1} . (r_k - r_{k-1})) / |r_k - r_{k-1}|^2,
//   x_{k+1} = x_k + omega_k r_k,
//
// the secant step along the last residual change. The first iteration of each window uses
// coupling.initial_relaxation (as preCICE does).
#include <optional>

#include "hydrofrac/coupler/acceleration.hpp"

namespace hydrofrac::coupler {

class AitkenRelaxation final : public Acceleration {
 public:
  explicit AitkenRelaxation(double initial_omega) : initial_omega_(initial_omega) {}
  std::string_view name() const override { return "aitken"; }
  void start_window(bool) override { previous_residual_.reset(); }
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& hx) override;
  void end_window() override { previous_residual_.reset(); }

 private:
  double initial_omega_;
  double omega_ = 0;
  std::optional<Eigen::VectorXd> previous_residual_;
};

}  // namespace hydrofrac::coupler
