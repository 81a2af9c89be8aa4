#pragma once
// Interface quasi-Newton with an inverse Jacobian from a least-squares model (IQN-ILS;
// Degroote, Bathe & Vierendeels, Comput. Struct. 87, 2009). With r_k = H(x_k) - x_k and
// x~_k = H(x_k), the columns
//
//   V = [r_k - r_{k-1}, ...],   W = [x~_k - x~_{k-1}, ...]     (newest first)
//
// of this window and of the last coupling.windows_reused windows give c = argmin |V c + r_k|
// (QR of V), and x_{k+1} = x~_k + W c. Without columns (a window's first iteration with
// nothing to reuse) the step is x_k + omega r_k. Near-dependent columns are dropped before
// the solve — QR1: |R_ii| < eps |R|_F; QR2: a column whose part orthogonal to the newer ones
// is below eps times its norm (Haelterman et al., Comput. Struct. 171, 2016) — so that a
// rank-deficient system gives a shorter model, never a NaN.
#include <deque>
#include <optional>
#include <vector>

#include "hydrofrac/coupler/acceleration.hpp"

namespace hydrofrac::coupler {

class IqnIls final : public Acceleration {
 public:
  explicit IqnIls(const AccelerationSettings& settings);
  std::string_view name() const override { return "iqn-ils"; }
  void start_window(bool layout_changed) override;
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& hx) override;
  void end_window() override;
  void save(protocol::StateWriter& w, const std::string& prefix) const override;
  void load(const protocol::StateReader& r, const std::string& prefix) override;

  // Columns kept (this window's and the reused ones): for tests and diagnostics.
  std::size_t stored_columns() const;

 private:
  struct Column {
    Eigen::VectorXd dr, dhx;  // residual difference, output difference
  };
  using Block = std::deque<Column>;  // newest first

  // Keeps the columns the filter accepts (in all blocks) and returns them newest first.
  std::vector<const Column*> filtered_columns();

  AccelerationSettings settings_;
  Block current_;
  std::deque<Block> reused_;  // earlier windows, newest first
  std::optional<Eigen::VectorXd> previous_residual_, previous_hx_;
};

}  // namespace hydrofrac::coupler
