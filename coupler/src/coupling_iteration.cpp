#include "hydrofrac/coupler/coupling_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include "hydrofrac/coupler/convergence_monitor.hpp"

namespace hydrofrac::coupler {

double WallChange::relative(const protocol::WallMesh& now, const protocol::WallMesh& before) {
  std::unordered_map<std::uint32_t, const protocol::WallNode*> prev;
  prev.reserve(before.nodes.size());
  for (const protocol::WallNode& n : before.nodes) prev.emplace(n.id, &n);
  double change = 0, displacement = 0;
  for (const protocol::WallNode& n : now.nodes) {
    const auto [first, fresh] = first_.try_emplace(n.id, n.x, n.y);
    (void)fresh;
    const double dx = n.x - first->second.first, dy = n.y - first->second.second;
    displacement += dx * dx + dy * dy;
    if (auto it = prev.find(n.id); it != prev.end()) {
      const double cx = n.x - it->second->x, cy = n.y - it->second->y;
      change += cx * cx + cy * cy;
    }
  }
  if (change == 0) return 0.0;
  return displacement > 0 ? std::sqrt(change / displacement) : std::numeric_limits<double>::infinity();
}

// In node-id order, so that the file does not depend on the hash table's.
void WallChange::save(protocol::StateWriter& w, const std::string& key) const {
  std::vector<std::pair<std::uint32_t, std::pair<double, double>>> sorted(first_.begin(), first_.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::int64_t> ids;
  std::vector<double> xy;
  for (const auto& [id, p] : sorted) ids.push_back(id), xy.insert(xy.end(), {p.first, p.second});
  w.put_integers(key + "/ids", ids);
  w.put(key + "/xy", xy);
}

void WallChange::load(const protocol::StateReader& r, const std::string& key) {
  const std::vector<std::int64_t> ids = r.integers(key + "/ids");
  const std::vector<double> xy = r.doubles(key + "/xy");
  if (xy.size() != 2 * ids.size())
    throw std::runtime_error("the state file '" + r.path() + "': " + key + " has " + std::to_string(ids.size()) +
                             " nodes and " + std::to_string(xy.size()) + " coordinates");
  first_.clear();
  for (std::size_t i = 0; i < ids.size(); ++i) first_.emplace(static_cast<std::uint32_t>(ids[i]), std::make_pair(xy[2 * i], xy[2 * i + 1]));
}

double relative_pressure_change(const Eigen::VectorXd& y, const Eigen::VectorXd& x) {
  double change = 0, norm = 0;
  for (Eigen::Index i = 0; i < y.size(); i += 2) {
    change += (y[i] - x[i]) * (y[i] - x[i]);
    norm += y[i] * y[i];
  }
  if (change == 0) return 0.0;
  return norm > 0 ? std::sqrt(change / norm) : std::numeric_limits<double>::infinity();
}

void CouplingIteration::trace(const IterationMeasures& m, std::uint32_t k) const {
  if (!settings_.trace) return;
  std::fprintf(stderr, "[coupler] trace: window at step %llu, iteration %u: walls change %.3e (limit %.1e), loads residual %.3e (limit %.1e)\n",
               static_cast<unsigned long long>(window_.first_step), k, m.walls, settings_.walls_limit, m.loads,
               settings_.loads_limit);
}

std::string CouplingIteration::where() const {
  std::ostringstream os;
  os << "coupling.scheme = \"" << scheme_ << "\" with acceleration \"" << settings_.acceleration.kind
     << "\", window at step " << window_.first_step << " (t = " << window_.t_start_s << " s)";
  return os.str();
}

std::string CouplingIteration::advice() const {
  const std::string& kind = settings_.acceleration.kind;
  if (kind == "iqn-ils")
    return "IQN-ILS fails where a participant's answer is not a continuous function of its input inside the window "
           "(a discrete event repeated differently in each iteration) or where its first step is too long: lower "
           "coupling.initial_relaxation, raise coupling.filter_limit, or check the participant";
  return std::string("With ") + (kind == "aitken" ? "Aitken's first step" : "constant relaxation") +
         " omega must be below 2 / (1 + r), r = K C / V the fluid's stiffness against the crack's compliance: lower "
         "coupling.initial_relaxation or use coupling.acceleration = \"iqn-ils\"";
}

void CouplingIteration::check_divergence(const IterationMeasures& m, std::uint32_t iteration) {
  if (!std::isfinite(m.residual_norm) || std::isnan(m.walls) || std::isnan(m.loads)) {
    std::ostringstream os;
    os << where() << ": the coupling residual is not finite at iteration " << iteration << " (walls change "
       << m.walls << ", loads residual " << m.loads << "); a participant has blown up";
    throw ConvergenceError(os.str());
  }
  if (first_residual_ < 0) first_residual_ = m.residual_norm;
  last_residual_ = m.residual_norm;
  last_ = m;
  if (first_residual_ > 0 && m.residual_norm > settings_.divergence_factor * first_residual_) {
    std::ostringstream os;
    os << where() << ": the coupling iteration diverges — at iteration " << iteration << " the residual is "
       << m.residual_norm / first_residual_ << " times the first (coupling.divergence_factor = "
       << settings_.divergence_factor << "; walls change " << m.walls << ", loads residual " << m.loads
       << "). " << advice();
    throw ConvergenceError(os.str());
  }
}

void CouplingIteration::participant_failed(std::uint32_t iteration) {
  const std::exception_ptr failure = std::current_exception();
  if (iteration < 3 || !(last_residual_ > first_residual_)) std::rethrow_exception(failure);
  std::string what = "(unknown error)";
  try {
    std::rethrow_exception(failure);
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
  }
  std::ostringstream os;
  os << where() << ": the coupling iteration diverges — its residual grew from " << first_residual_ << " to "
     << last_residual_ << " by iteration " << iteration - 1 << ", and at iteration " << iteration
     << " a participant failed: " << what << " (walls change " << last_.walls << ", loads residual " << last_.loads
     << " at iteration " << iteration - 1 << ")"
     << ". " << advice();
  throw ConvergenceError(os.str());
}

void CouplingIteration::unconverged(const IterationMeasures& m, std::uint64_t& count) {
  ++count;
  std::ostringstream os;
  os << where() << ": not converged after coupling.max_iterations = " << settings_.max_iterations
     << " iterations (walls change " << m.walls << " against coupling.walls_limit " << settings_.walls_limit
     << ", loads residual " << m.loads << " against coupling.loads_limit " << settings_.loads_limit << ")";
  if (settings_.on_unconverged == OnUnconverged::Error)
    throw ConvergenceError(os.str() + "; raise coupling.max_iterations or relax the limits. " + advice());
  if (count <= 3)
    std::fprintf(stderr, "[coupler] warning: %s; the window is accepted (coupling.on_unconverged = \"warn\")%s\n",
                 os.str().c_str(), count == 3 ? " (further warnings suppressed; coupler/converged in the history)" : "");
}

void CouplingIteration::add(ParticipantReport report) {
  for (std::size_t i = 0; i < reports_.size(); ++i)
    if (reports_[i].participant == report.participant) {
      const double compute = reports_[i].result.diagnostics.wall_seconds + report.result.diagnostics.wall_seconds;
      const std::uint32_t substeps = reports_[i].result.diagnostics.substeps + report.result.diagnostics.substeps;
      const double round_trip = reports_[i].round_trip_s + report.round_trip_s;
      reports_[i] = std::move(report);
      reports_[i].result.diagnostics.wall_seconds = compute;
      reports_[i].result.diagnostics.substeps = substeps;
      reports_[i].round_trip_s = round_trip;
      return;
    }
  reports_.push_back(std::move(report));
}

WindowResult CouplingIteration::result(std::uint32_t iterations, const IterationMeasures& m, double last_relaxation,
                                       std::size_t columns) const {
  WindowResult out;
  out.reports = reports_;
  for (ParticipantReport& r : out.reports) r.result.output = {};
  out.iterations = iterations;
  out.scalars = {{"walls_change", m.walls},
                 {"loads_residual", m.loads},
                 {"converged", converged(m) ? 1.0 : 0.0},
                 {"relaxation", last_relaxation},
                 {"qn_columns", static_cast<double>(columns)}};
  return out;
}

}  // namespace hydrofrac::coupler
