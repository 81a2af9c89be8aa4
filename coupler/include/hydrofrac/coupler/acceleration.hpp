#pragma once
// How an implicit scheme picks its next iterate from the last one (DESIGN §11). The scheme
// iterates x -> H(x) over one window (H: the participants' advance from the window's
// checkpoint); an acceleration turns each pair (x_k, H(x_k)) into x_{k+1}:
//
//   start_window(layout_changed)   before the first iteration of a window
//   next(x_k, H(x_k))              after each iteration that did not converge
//   end_window()                   once the window is accepted
//
// Weights (one per entry, positive) scale the entries in every inner product and least-squares
// problem, so that blocks of different units (wall positions and pressures, in the parallel
// schemes) count alike; the iterates themselves stay in the participants' units.
#include <memory>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "hydrofrac/messages/state_file.hpp"

namespace hydrofrac::coupler {

struct AccelerationSettings {
  std::string kind = "iqn-ils";         // "constant" | "aitken" | "iqn-ils"
  double initial_relaxation = 0.1;      // omega: constant's factor; Aitken's and IQN-ILS's first step
  std::uint32_t max_used_iterations = 100;  // IQN-ILS: most columns in the least-squares system
  std::uint32_t windows_reused = 10;    // IQN-ILS: earlier windows whose columns are reused
  std::string filter = "qr2";           // IQN-ILS: "qr1" | "qr2" | "none" (Haelterman et al. 2016)
  double filter_limit = 1e-2;
};

class Acceleration {
 public:
  virtual ~Acceleration() = default;
  virtual std::string_view name() const = 0;
  // A new window. With layout_changed the vector's entries mean something else than in the
  // earlier windows (an insertion changed the interface): what was learnt from them is dropped.
  virtual void start_window(bool layout_changed) = 0;
  virtual Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& hx) = 0;
  virtual void end_window() = 0;
  // What it keeps between windows, for restart files (docs/reliability.md): nothing by
  // default; IQN-ILS keeps the columns it reuses.
  virtual void save(protocol::StateWriter&, const std::string& /*prefix*/) const {}
  virtual void load(const protocol::StateReader&, const std::string& /*prefix*/) {}
  void set_weights(Eigen::VectorXd weights) { weights_ = std::move(weights); }
  // Diagnostics of the last next(): the relaxation factor used (constant, Aitken) or the
  // least-squares columns used and filtered out (IQN-ILS).
  double last_relaxation() const { return last_relaxation_; }
  std::size_t columns_used() const { return columns_used_; }
  std::size_t columns_filtered() const { return columns_filtered_; }

 protected:
  // Weighted entries (weights_ empty: unweighted).
  Eigen::VectorXd weighted(const Eigen::VectorXd& v) const {
    return weights_.size() == v.size() ? Eigen::VectorXd(v.cwiseProduct(weights_)) : v;
  }
  Eigen::VectorXd weights_;
  double last_relaxation_ = 0;
  std::size_t columns_used_ = 0;
  std::size_t columns_filtered_ = 0;
};

// Throws std::invalid_argument for an unknown kind.
std::unique_ptr<Acceleration> make_acceleration(const AccelerationSettings& settings);

}  // namespace hydrofrac::coupler
