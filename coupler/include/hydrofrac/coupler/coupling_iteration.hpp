#pragma once
// What the implicit schemes share for one window: the convergence measures, the stop on a
// diverging iteration, the policy for a window still unconverged after max_iterations, and
// the sums of the participants' reports over the iterations.
//
// Measures (each against its own limit, both must hold):
//   walls: |X_k - X_{k-1}| / |X_k - X_first|   wall node positions of two successive
//          iterations, over their displacement since each node was first seen (a relative
//          change of absolute coordinates would be tiny at any error);
//   loads: |y_k - x_k| / |y_k|                 wall pressures: the fixed-point residual of
//          the loads the solid was given (x) and those the fluid answered (y).
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "hydrofrac/coupler/coupling_scheme.hpp"

namespace hydrofrac::coupler {

// Relative change of wall positions between two wall meshes (nodes matched by id).
class WallChange {
 public:
  double relative(const protocol::WallMesh& now, const protocol::WallMesh& before);
  void save(protocol::StateWriter& w, const std::string& key) const;
  void load(const protocol::StateReader& r, const std::string& key);

 private:
  std::unordered_map<std::uint32_t, std::pair<double, double>> first_;  // node id -> first position
};

// |y - x| / |y| over the pressure entries of load vectors ([p, shear] per segment).
double relative_pressure_change(const Eigen::VectorXd& y, const Eigen::VectorXd& x);

struct IterationMeasures {
  double walls = std::numeric_limits<double>::infinity();
  double loads = std::numeric_limits<double>::infinity();
  double residual_norm = 0;  // of the accelerated vector (weighted), for the divergence stop
};

class CouplingIteration {
 public:
  CouplingIteration(const CouplingSettings& settings, const Window& window, std::string scheme)
      : settings_(settings), window_(window), scheme_(std::move(scheme)) {}

  bool converged(const IterationMeasures& m) const {
    return m.walls <= settings_.walls_limit && m.loads <= settings_.loads_limit;
  }
  // Throws ConvergenceError when a measure is not finite or the residual has grown past
  // coupling.divergence_factor times the window's first.
  void check_divergence(const IterationMeasures& m, std::uint32_t iteration);
  // With coupling.trace, one line per iteration on stderr: the measures against their limits.
  void trace(const IterationMeasures& m, std::uint32_t iteration) const;
  // A participant failed (threw) at iteration k. If the coupling residual was growing, the
  // failure is the divergence's symptom (walls crossing, a blown-up pressure): throws a
  // ConvergenceError naming the divergence and quoting the participant; otherwise rethrows.
  [[noreturn]] void participant_failed(std::uint32_t iteration);
  // After max_iterations without convergence: throws under on_unconverged = "error", else
  // warns (the first few times; `count` is the scheme's tally of such windows).
  void unconverged(const IterationMeasures& m, std::uint64_t& count);

  // Adds one iteration's report of a participant (compute and communication times and
  // sub-steps are summed; the diagnostics are the last iteration's).
  void add(ParticipantReport report);
  WindowResult result(std::uint32_t iterations, const IterationMeasures& m, double last_relaxation,
                      std::size_t columns) const;

 private:
  std::string where() const;
  std::string advice() const;  // what to change, for the acceleration in use
  const CouplingSettings& settings_;
  Window window_;
  std::string scheme_;
  double first_residual_ = -1, last_residual_ = -1;
  IterationMeasures last_;
  std::vector<ParticipantReport> reports_;
  std::vector<double> compute_s_;
};

}  // namespace hydrofrac::coupler
