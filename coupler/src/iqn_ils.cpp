#include "hydrofrac/coupler/iqn_ils.hpp"

#include <Eigen/QR>
#include <cmath>
#include <set>

namespace hydrofrac::coupler {

IqnIls::IqnIls(const AccelerationSettings& settings) : settings_(settings) {
  if (settings_.filter != "qr1" && settings_.filter != "qr2" && settings_.filter != "none")
    throw std::invalid_argument("unknown IQN-ILS filter '" + settings_.filter + "' (known: \"qr1\", \"qr2\", \"none\")");
}

void IqnIls::start_window(bool layout_changed) {
  if (layout_changed) reused_.clear();
  current_.clear();
  previous_residual_.reset();
  previous_hx_.reset();
}

void IqnIls::end_window() {
  if (settings_.windows_reused > 0 && !current_.empty()) {
    reused_.push_front(std::move(current_));
    while (reused_.size() > settings_.windows_reused) reused_.pop_back();
  }
  current_.clear();
  previous_residual_.reset();
  previous_hx_.reset();
}

// Between windows only the reused blocks are kept (this window's columns and the last
// residual are cleared by end_window).
void IqnIls::save(protocol::StateWriter& w, const std::string& prefix) const {
  std::vector<std::int64_t> sizes;
  std::vector<double> dr, dhx;
  for (const Block& b : reused_) {
    sizes.push_back(static_cast<std::int64_t>(b.size()));
    for (const Column& c : b) {
      sizes.push_back(c.dr.size());
      dr.insert(dr.end(), c.dr.data(), c.dr.data() + c.dr.size());
      dhx.insert(dhx.end(), c.dhx.data(), c.dhx.data() + c.dhx.size());
    }
  }
  w.put_integers(prefix + "reused_sizes", sizes);
  w.put(prefix + "reused_dr", dr);
  w.put(prefix + "reused_dhx", dhx);
}

void IqnIls::load(const protocol::StateReader& r, const std::string& prefix) {
  const std::vector<std::int64_t> sizes = r.integers(prefix + "reused_sizes");
  const std::vector<double> dr = r.doubles(prefix + "reused_dr"), dhx = r.doubles(prefix + "reused_dhx");
  reused_.clear();
  current_.clear();
  previous_residual_.reset();
  previous_hx_.reset();
  std::size_t at = 0, offset = 0;
  auto bad = [&] { return std::runtime_error("the state file '" + r.path() + "': IQN-ILS columns do not add up"); };
  while (at < sizes.size()) {
    const std::int64_t columns = sizes[at++];
    Block b;
    for (std::int64_t j = 0; j < columns; ++j) {
      if (at >= sizes.size()) throw bad();
      const auto n = static_cast<std::size_t>(sizes[at++]);
      if (offset + n > dr.size() || offset + n > dhx.size()) throw bad();
      b.push_back({Eigen::Map<const Eigen::VectorXd>(dr.data() + offset, static_cast<Eigen::Index>(n)),
                   Eigen::Map<const Eigen::VectorXd>(dhx.data() + offset, static_cast<Eigen::Index>(n))});
      offset += n;
    }
    reused_.push_back(std::move(b));
  }
  if (offset != dr.size()) throw bad();
}

std::size_t IqnIls::stored_columns() const {
  std::size_t n = current_.size();
  for (const Block& b : reused_) n += b.size();
  return n;
}

std::vector<const IqnIls::Column*> IqnIls::filtered_columns() {
  // Newest first, at most max_used_iterations (the oldest beyond are forgotten).
  std::vector<std::pair<Block*, std::size_t>> where;
  std::size_t kept = 0;
  auto gather = [&](Block& b) {
    while (b.size() > 0 && kept + b.size() > settings_.max_used_iterations) b.pop_back();
    for (std::size_t i = 0; i < b.size(); ++i) where.emplace_back(&b, i);
    kept += b.size();
  };
  gather(current_);
  for (Block& b : reused_) gather(b);

  const bool qr2 = settings_.filter == "qr2", qr1 = settings_.filter == "qr1";
  const double eps = settings_.filter_limit;
  std::set<std::pair<Block*, std::size_t>> dropped;
  // Modified Gram-Schmidt over the weighted residual differences, newest first.
  using Where = std::pair<Block*, std::size_t>;
  auto orthogonalise = [&](bool filter_qr2, std::vector<std::pair<Where, double>>* diag) {
    std::vector<Eigen::VectorXd> q;
    for (const auto& at : where) {
      if (dropped.count(at)) continue;
      Eigen::VectorXd v = weighted((*at.first)[at.second].dr);
      const double norm0 = v.norm();
      if (!(norm0 > 0) || !std::isfinite(norm0)) {
        dropped.insert(at);
        continue;
      }
      for (const Eigen::VectorXd& qi : q) v -= qi.dot(v) * qi;
      const double n = v.norm();
      if (diag) diag->emplace_back(at, n);
      if ((filter_qr2 && n < eps * norm0) || !(n > 1e-14 * norm0)) {
        dropped.insert(at);
        continue;
      }
      q.push_back(v / n);
    }
  };
  if (qr2) orthogonalise(true, nullptr);
  else if (qr1) {
    // |R_ii| < eps |R|_F, with |R|_F = |V|_F.
    double frobenius = 0;
    for (const auto& at : where) frobenius += weighted((*at.first)[at.second].dr).squaredNorm();
    frobenius = std::sqrt(frobenius);
    std::vector<std::pair<Where, double>> diag;
    orthogonalise(false, &diag);
    for (const auto& [at, r_ii] : diag)
      if (r_ii < eps * frobenius) dropped.insert(at);
    orthogonalise(false, nullptr);  // what remains must still be independent
  } else {
    orthogonalise(false, nullptr);  // only exactly dependent columns go
  }
  columns_filtered_ = dropped.size();
  // Forget the dropped columns for good (preCICE does the same): they would be dropped again.
  for (auto it = dropped.rbegin(); it != dropped.rend(); ++it) it->first->erase(it->first->begin() + static_cast<long>(it->second));
  std::vector<const Column*> out;
  for (Block* b : {&current_}) for (const Column& c : *b) out.push_back(&c);
  for (const Block& b : reused_) for (const Column& c : b) out.push_back(&c);
  return out;
}

Eigen::VectorXd IqnIls::next(const Eigen::VectorXd& x, const Eigen::VectorXd& hx) {
  const Eigen::VectorXd r = hx - x;
  if (previous_residual_ && previous_residual_->size() == r.size())
    current_.push_front({r - *previous_residual_, hx - *previous_hx_});
  previous_residual_ = r;
  previous_hx_ = hx;
  // Reused columns of another length (cannot happen while the scheme reports layout changes,
  // but a wrong one must not crash) are dropped.
  for (Block& b : reused_)
    std::erase_if(b, [&](const Column& c) { return c.dr.size() != r.size(); });

  const std::vector<const Column*> cols = filtered_columns();
  columns_used_ = cols.size();
  if (cols.empty()) {
    last_relaxation_ = settings_.initial_relaxation;
    return x + settings_.initial_relaxation * r;
  }
  Eigen::MatrixXd V(r.size(), static_cast<Eigen::Index>(cols.size()));
  Eigen::MatrixXd W(r.size(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t j = 0; j < cols.size(); ++j) {
    V.col(static_cast<Eigen::Index>(j)) = weighted(cols[j]->dr);
    W.col(static_cast<Eigen::Index>(j)) = cols[j]->dhx;
  }
  const Eigen::VectorXd c = V.householderQr().solve(-weighted(r));
  if (!c.allFinite()) {
    // The filter keeps the system full rank; should round-off still break it, start afresh.
    current_.clear();
    reused_.clear();
    columns_used_ = 0;
    last_relaxation_ = settings_.initial_relaxation;
    return x + settings_.initial_relaxation * r;
  }
  last_relaxation_ = 0;
  return hx + W * c;
}

}  // namespace hydrofrac::coupler
