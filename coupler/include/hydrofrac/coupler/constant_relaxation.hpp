#pragma once
// Constant under-relaxation: x_{k+1} = x_k + omega (H(x_k) - x_k). For the linearised
// crack-and-fluid loop (amplification -r, r = K C / V) it converges for omega < 2 / (1 + r),
// at a rate |1 - omega (1 + r)| per iteration (docs/coupling.md).
#include "hydrofrac/coupler/acceleration.hpp"

namespace hydrofrac::coupler {

class ConstantRelaxation final : public Acceleration {
 public:
  explicit ConstantRelaxation(double omega) : omega_(omega) {}
  std::string_view name() const override { return "constant"; }
  void start_window(bool) override {}
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& hx) override;
  void end_window() override {}

 private:
  double omega_;
};

}  // namespace hydrofrac::coupler
