#include "hydrofrac/fluid/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <omp.h>

namespace hydrofrac::fluid {

using namespace d2q9;

namespace {
// Neighbour codes: >= 0 a fluid cell; -1 outside a non-periodic edge; <= -2 the wall cell
// -2 - index (its wall velocity enters the bounce-back).
constexpr int kOutside = -1;
int wall_code(int cell) { return -2 - cell; }
}  // namespace

Lattice::Lattice(const LatticeSettings& s)
    : nx_(s.nx), ny_(s.ny), tau_(s.tau), periodic_x_(s.periodic_x), periodic_y_(s.periodic_y),
      collision_(s.collision), omega_minus_(1.0 / (0.5 + s.magic / (s.tau - 0.5))), row_kernel_(s.row_kernel), wall_mass_radius_(s.wall_mass_radius_cells) {
  if (nx_ < 1 || ny_ < 1)
    throw std::invalid_argument("lattice needs at least one cell, got " + std::to_string(nx_) + " x " + std::to_string(ny_));
  if (!(tau_ > 0.5)) {
    std::ostringstream os;
    os << "fluid: tau* = " << tau_ << " must be > 1/2 (BGK is unstable at and below it); raise the viscosity or "
       << "dt, or refine dx less: tau* - 1/2 = 3 nu dt / dx^2";
    throw std::invalid_argument(os.str());
  }
  slot_.assign(cells(), -1);
  stride_ = padded(0);
  for (int i = 0; i < 2; ++i) f_[i].assign(stride_ * Q + i * kSkew, 0.0);
  solid_fraction.assign(cells(), 0.0);
  wall_ux_lb.assign(cells(), 0.0);
  wall_uy_lb.assign(cells(), 0.0);
  is_source_.assign(cells(), 0);
  pending_.assign(cells(), 0);
  counted_fraction_.assign(cells(), 1.0);
  wall_.assign(cells(), 1);  // no fluid yet: the first refresh finds every cell fresh, and fills none
  kind_.assign(cells(), Kind::Wall);
  refresh_geometry();
}

int Lattice::neighbour(int x, int y, int q) const {
  int sx = x - cx[q], sy = y - cy[q];
  if (sx < 0 || sx >= nx_) {
    if (!periodic_x_) return kOutside;
    sx = (sx + nx_) % nx_;
  }
  if (sy < 0 || sy >= ny_) {
    if (!periodic_y_) return kOutside;
    sy = (sy + ny_) % ny_;
  }
  const int s = index(sx, sy);
  return solid_fraction[s] >= 1.0 ? wall_code(s) : s;
}

std::vector<int> Lattice::all_cells() const {
  std::vector<int> all(cells());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

void Lattice::refresh_geometry() { update_geometry(all_cells(), true); }

void Lattice::refresh_geometry(const std::vector<int>& changed) {
  for (std::size_t k = 0; k < changed.size(); ++k)
    if (changed[k] < 0 || changed[k] >= cells() || (k > 0 && changed[k] <= changed[k - 1]))
      throw std::invalid_argument("lattice: the changed cells must be ascending, unique cell indices; got " +
                                  std::to_string(changed[k]) + " at position " + std::to_string(k));
  update_geometry(changed, true);
}

void Lattice::update_geometry(const std::vector<int>& changed, bool hand_over) {
  // Everything here costs O(changed + active cells), never O(window): it runs every window.
  const bool first = steps_ == 0 && active_.empty();
  // The fluid's mass, in volume (cells) as the mass balance counts it (DESIGN §6): the volume
  // the walls enclose, sum (1 - eps) over the fluid cells (the rasteriser's fluid area), plus
  // what compression stores, sum p / p0 — He-Luo stores it in every fluid cell whole, partially
  // saturated or not, and streaming and collision keep sum p. A wall that moves by a fraction
  // of a cell changes the first continuously; the hand-over below puts the difference into the
  // second, so the pressure follows the walls as K dV / N does and not in steps of whole cells
  // (which a coupling iteration cannot converge through, docs/coupling.md).
  double moved = 0;  // pressure (times cells) handed to the fluid cells
  std::vector<int> fresh, gone;
  std::vector<std::pair<int, double>> near_wall;  // (cell, pressure) spread within the radius
  for (int c : changed) {
    const bool was = !wall_[c], now = solid_fraction[c] < 1.0;
    if (now && !was) fresh.push_back(c);
    else if (was && !now) gone.push_back(c), moved += (1.0 - counted_fraction_[c]) * p0 + pressure(c);
    else if (was && now) {
      const double d = (solid_fraction[c] - counted_fraction_[c]) * p0;
      if (wall_mass_radius_ > 0 && d != 0) near_wall.emplace_back(c, d);
      else moved += d;
    }
    wall_[c] = !now;
    counted_fraction_[c] = solid_fraction[c];
  }
  if (!fresh.empty() || !gone.empty()) {
    std::vector<int> kept;
    kept.reserve(active_.size());
    std::set_difference(active_.begin(), active_.end(), gone.begin(), gone.end(), std::back_inserter(kept));
    std::vector<int> next;
    next.reserve(kept.size() + fresh.size());
    std::merge(kept.begin(), kept.end(), fresh.begin(), fresh.end(), std::back_inserter(next));
    relayout(std::move(next), gone);
  }
  std::vector<int> walls_changed;
  walls_changed.reserve(fresh.size() + gone.size());
  std::merge(fresh.begin(), fresh.end(), gone.begin(), gone.end(), std::back_inserter(walls_changed));
  classify(changed, walls_changed, first);
  if (first || !hand_over) return;
  // Cells whose fluid fraction changes keep that mass. A cell that turns from wall to fluid
  // starts at equilibrium with the mean pressure of its fluid neighbours and its wall
  // velocity, and what it holds — its fluid fraction of volume (1 - eps) p0 and its stored p —
  // is taken from the fluid that was there; a cell that turns to wall, or whose fluid fraction
  // shrinks, gives it back. Both are spread evenly over the fluid cells (the pressure evens out
  // at the speed of sound anyway): new fracture volume dV lowers the pressure by K dV / N.
  // With no old fluid at all (the first fill) nothing is taken: that fluid is the start state.
  // pending_: 1 for a fresh cell not filled yet, 2 once filled (a source for the next wave, not
  // old fluid), 0 for the old fluid; all 0 again at the end.
  constexpr char kUnfilled = 1, kFilled = 2;
  for (int c : fresh) pending_[c] = kUnfilled;
  const std::vector<int> all_fresh = fresh;
  // The old fluid: every active cell but the fresh ones; its pressures' sum only where a fresh
  // cell is left that no wave reaches (below: a pass over every cell; the waves change only
  // fresh cells, so it is the sum before them).
  const int old_fluid = static_cast<int>(active_.size() - fresh.size());
  auto old_sum = [&] {
    double sum = 0;
    for (int c : active_)
      if (!pending_[c]) sum += pressure(c);
    return sum;
  };
  auto fill = [&](int c, double p) {
    for (int q = 0; q < Q; ++q)
      for (int i = 0; i < 2; ++i) base(i)[q * stride_ + slot_[c]] = equilibrium(q, p, wall_ux_lb[c], wall_uy_lb[c]);
    moved -= (1.0 - solid_fraction[c]) * p0 + p;
  };
  // New cells are filled in waves outwards from the old fluid, each with the mean pressure of
  // its already-filled neighbours: a whole new interface element floods at the pressure next to
  // it, not at zero (a zero-pressure pocket at a new crack tip sucks the fluid in at Mach ~0.5).
  while (!fresh.empty()) {
    std::vector<std::pair<int, double>> wave;
    std::vector<int> later;
    for (int c : fresh) {
      double sum = 0;
      int n = 0;
      for (int q = 1; q < Q; ++q) {
        const int s = neighbour(c % nx_, c / nx_, q);
        if (s >= 0 && pending_[s] != kUnfilled) sum += pressure(s), ++n;
      }
      if (n) wave.emplace_back(c, sum / n);
      else later.push_back(c);
    }
    if (wave.empty()) break;
    for (const auto& [c, p] : wave) fill(c, p), pending_[c] = kFilled;
    fresh = std::move(later);
  }
  // Cells no wave reaches (a region with no old fluid next to it): the old fluid's mean, or,
  // when there is no old fluid at all, the pressure the cell was initialised with.
  if (!fresh.empty()) {
    const double mean = old_fluid ? old_sum() / old_fluid : 0.0;
    for (int c : fresh) fill(c, old_fluid ? mean : pressure(c));
  }
  for (int c : all_fresh) pending_[c] = 0;
  // The mass moved is spread over all fluid cells, the new ones too, so that the pressure stays
  // even: spread over the old cells only, a large flood would leave them far below the new
  // cells and the fluid would rush back at Mach ~0.3 (seen when a closed notch first opens).
  if (moved != 0 && old_fluid > 0 && !active_.empty()) {
    const double per_cell = moved / static_cast<double>(active_.size());
    double* f = base(cur_);
    for (int q = 0; q < Q; ++q) {  // direction by direction: contiguous
      double* fq = f + static_cast<std::size_t>(q) * stride_;
      const double add = w[q] * per_cell;
      for (std::size_t k = 0; k < active_.size(); ++k) fq[k] += add;
    }
  }
  // A wall that moves by part of a cell hands its mass to the fluid around it (settings:
  // wall_mass_radius_cells), which the flow then carries: the cells within R, itself included.
  const int R = wall_mass_radius_;
  std::vector<int> around;
  for (const auto& [c, d] : near_wall) {
    around.clear();
    const int xc = c % nx_, yc = c / nx_;
    for (int y = std::max(0, yc - R); y <= std::min(ny_ - 1, yc + R); ++y)
      for (int x = std::max(0, xc - R); x <= std::min(nx_ - 1, xc + R); ++x)
        if (!wall_[y * nx_ + x] && (x - xc) * (x - xc) + (y - yc) * (y - yc) <= R * R) around.push_back(y * nx_ + x);
    const double share = d / static_cast<double>(around.size());  // c itself is a fluid cell: never empty
    for (int n : around)
      for (int q = 0; q < Q; ++q) base(cur_)[q * stride_ + slot_[n]] += w[q] * share;
  }
}

std::size_t Lattice::padded(std::size_t n) {
  // A multiple of 8 doubles plus 8, so that the nine directions' arrays do not start at the
  // same place modulo the cache's way size (DESIGN §10).
  return (n + 7) / 8 * 8 + 8;
}

void Lattice::relayout(std::vector<int> next, const std::vector<int>& gone) {
  // The populations are stored for the active cells only, in their order (slot k holds the
  // cell active_[k]): a crack's cells lie together in memory whatever rows it crosses. When the
  // active cells change, the current lattice moves to the new slots (the other is overwritten
  // by the next step); a fresh cell starts at the state initialise() gave the window, until the
  // hand-over fills it.
  const std::size_t stride = padded(next.size());
  std::vector<double> moved(stride * Q + cur_ * kSkew);
  double* to = moved.data() + cur_ * kSkew;
  const double* from = base(cur_);
  for (std::size_t k = 0; k < next.size(); ++k) {
    const int c = next[k], old = slot_[c];
    for (int q = 0; q < Q; ++q)
      to[q * stride + k] = old >= 0 ? from[q * stride_ + old] : equilibrium(q, initial_p_, initial_ux_, initial_uy_);
  }
  for (int c : gone) slot_[c] = -1;
  for (std::size_t k = 0; k < next.size(); ++k) slot_[next[k]] = static_cast<int>(k);
  f_[cur_] = std::move(moved);
  f_[1 - cur_].assign(stride * Q + (1 - cur_) * kSkew, 0.0);
  stride_ = stride;
  active_ = std::move(next);
}

void Lattice::set_source(std::vector<int> cells_in, double volume_per_step_lb) {
  if (cells_in == source_cells_) {  // called every window: reclassify only when the cells change
    source_per_cell_ = source_cells_.empty() ? 0.0 : volume_per_step_lb / static_cast<double>(source_cells_.size());
    return;
  }
  for (int c : cells_in)
    if (c < 0 || c >= cells()) throw std::out_of_range("lattice: source cell " + std::to_string(c) + " outside the window");
  std::vector<int> touched = source_cells_;
  for (int c : source_cells_) is_source_[c] = 0;
  source_cells_ = std::move(cells_in);
  for (int c : source_cells_) is_source_[c] = 1;
  source_per_cell_ = source_cells_.empty() ? 0.0 : volume_per_step_lb / static_cast<double>(source_cells_.size());
  touched.insert(touched.end(), source_cells_.begin(), source_cells_.end());
  classify(touched, {}, true);
}

Lattice::Kind Lattice::kind_of(int c) const {
  if (wall_[c]) return Kind::Wall;
  const int x = c % nx_, y = c / nx_;
  if (!row_kernel_ || x == 0 || y == 0 || x == nx_ - 1 || y == ny_ - 1) return Kind::Single;
  if (solid_fraction[c] > 0 || is_source_[c]) return Kind::Mixed;
  for (int q = 1; q < Q; ++q)
    if (wall_[c - (cx[q] + cy[q] * nx_)]) return Kind::Bounce;
  return Kind::Plain;
}

void Lattice::classify(const std::vector<int>& changed, const std::vector<int>& walls_changed, bool force) {
  // A cell's kind depends on itself and on its neighbours' walls. Every window changes the
  // solid fractions of the walls' partially saturated cells, which rarely changes a kind: then
  // the runs and lists stand (their gather offsets change only with the walls, which move slots).
  bool same = walls_changed.empty() && !force;
  for (int c : changed) {
    const Kind k = kind_of(c);
    same = same && k == kind_[c];
    kind_[c] = k;
  }
  if (same) return;
  for (int c : walls_changed) {
    const int x = c % nx_, y = c / nx_;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (x + dx >= 0 && x + dx < nx_ && y + dy >= 0 && y + dy < ny_) kind_[c + dx + dy * nx_] = kind_of(c + dx + dy * nx_);
  }
  segments_.clear();
  listed_plain_.cells.clear();
  listed_mixed_.cells.clear();
  const int n = static_cast<int>(active_.size());
  for (int k = 0; k < n;) {
    Segment seg{k, 1, kind_[active_[k]]};
    if (seg.kind != Kind::Single)
      while (k + seg.length < n && kind_[active_[k + seg.length]] == seg.kind &&
             active_[k + seg.length] == active_[k] + seg.length &&
             (active_[k] % nx_) + seg.length < nx_)  // runs stay within a row
        ++seg.length;
    // A long run of bounce or mixed cells whose every direction is bounced for all its cells
    // or pulled for all (along a straight crack) streams as a run. The rest is listed, for the
    // kernels that gather: plain cells in runs too short for a run's setup (a crack across the
    // rows) and bounce cells, with the plain arithmetic (only their bounce-back differs), and
    // mixed cells, with the partially saturated one.
    if ((seg.kind == Kind::Mixed || seg.kind == Kind::Bounce) && seg.length >= kShortRun) {
      // Cut into stretches of one pattern of bounced directions; the long ones stream, the
      // rest (a crack's ends, where the wall turns) is listed.
      auto bounced = [&](int c) {
        unsigned short m = 0;
        for (int q = 1; q < Q; ++q)
          if (wall_[c - (cx[q] + cy[q] * nx_)]) m |= static_cast<unsigned short>(1u << q);
        return m;
      };
      for (int i = 0; i < seg.length;) {
        const unsigned short m = bounced(active_[k + i]);
        int len = 1;
        while (i + len < seg.length && bounced(active_[k + i + len]) == m) ++len;
        auto& list = seg.kind == Kind::Mixed ? listed_mixed_ : listed_plain_;
        if (len >= kShortRun) segments_.push_back({k + i, len, seg.kind, m});
        else
          for (int j = 0; j < len; ++j) list.cells.push_back(active_[k + i + j]);
        i += len;
      }
      k += seg.length;
      continue;
    }
    if (seg.kind == Kind::Mixed || seg.kind == Kind::Bounce || (seg.kind == Kind::Plain && seg.length < kShortRun)) {
      auto& list = seg.kind == Kind::Mixed ? listed_mixed_ : listed_plain_;
      for (int i = 0; i < seg.length; ++i) list.cells.push_back(active_[k + i]);
    } else {
      segments_.push_back(seg);
    }
    k += seg.length;
  }
  build_gather(listed_plain_);
  build_gather(listed_mixed_);
  schedule_work();
}

void Lattice::schedule_work() {
  // The step's work in pieces — row runs (long ones cut to kPiece cells), single cells, listed
  // blocks — ordered by rows or, for a flat band, along x, so that each thread takes a
  // contiguous stretch of the region (split by cells at step time). A flat band cut by rows (as
  // a loop over the runs did) gave every cell neighbours of the other thread's, and the cache
  // lines went back and forth each step.
  constexpr int kPiece = 128;
  work_.clear();
  single_neighbours_.clear();
  int x_lo = nx_, x_hi = -1, y_lo = ny_, y_hi = -1;
  for (int c : active_) {
    const int x = c % nx_, y = c / nx_;
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x), y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  // Row order, unless the region is a flat band (a horizontal crack): its few rows would give
  // each thread its own rows, whose neighbours are the other's; along x it splits lengthwise.
  const bool along_x = 16 * (y_hi - y_lo + 1) < x_hi - x_lo + 1;
  auto position = [&](int c) { return along_x ? c % nx_ : c / nx_; };
  for (const Segment& seg : segments_) {
    if (seg.kind == Kind::Single) {
      // The per-cell routine's neighbour codes (periodic wrap or outside): built here, with the
      // runs, for these cells only.
      const int c = active_[seg.k], entry = static_cast<int>(single_neighbours_.size());
      for (int q = 0; q < Q; ++q) single_neighbours_.push_back(neighbour(c % nx_, c / nx_, q));
      work_.push_back({Work::Single, seg.k, 1, position(c), Kind::Single, 0, entry});
      continue;
    }
    const auto what = seg.kind == Kind::Plain ? Work::Run : Work::UniformRun;
    for (int i = 0; i < seg.length; i += kPiece)
      work_.push_back({what, seg.k + i, std::min(kPiece, seg.length - i), position(active_[seg.k + i]), seg.kind,
                       seg.bounced});
  }
  for (const auto& [list, what] : {std::pair{&listed_plain_, Work::ListedPlain}, std::pair{&listed_mixed_, Work::ListedMixed}}) {
    const int listed = static_cast<int>(list->cells.size());
    for (int b = 0; b < listed; b += kListBlock)
      work_.push_back({what, b, std::min(kListBlock, listed - b), position(list->cells[b])});
  }
  std::stable_sort(work_.begin(), work_.end(), [](const Work& a, const Work& b) { return a.position < b.position; });
  work_cells_.assign(1, 0);
  for (const Work& item : work_) work_cells_.push_back(work_cells_.back() + item.cells);
}

void Lattice::build_gather(ListedCells& list) const {
  // Per block of kListBlock and direction: where in src each population comes from — the
  // source cell's, or the cell's own opposite one where the source is a wall (half-way
  // bounce-back) — and a link to that wall, whose velocity the kernel adds (it can change
  // every window without a refresh).
  const int listed = static_cast<int>(list.cells.size());
  const auto stride = static_cast<std::ptrdiff_t>(stride_);
  list.from.resize(static_cast<std::size_t>(listed) * Q);
  list.links.clear();
  list.link_begin.assign(1, 0);
  list.runs.clear();
  list.run_begin.assign(1, 0);
  for (int b = 0; b < listed; b += kListBlock) {
    const int n = std::min(kListBlock, listed - b);
    for (int q = 0; q < Q; ++q) {
      const int off = cx[q] + cy[q] * nx_;
      std::ptrdiff_t* from = list.from.data() + static_cast<std::size_t>(b) * Q + static_cast<std::size_t>(q) * n;
      for (int i = 0; i < n; ++i) {
        const int c = list.cells[b + i], s = c - off;
        from[i] = wall_[s] ? opposite[q] * stride + slot_[c] : q * stride + slot_[s];
        if (wall_[s]) list.links.push_back({i, q, s});
      }
    }
    list.link_begin.push_back(static_cast<int>(list.links.size()));
    for (int i = 0; i < n;) {  // runs of consecutive slots, for the stores back
      int len = 1;
      while (i + len < n && slot_[list.cells[b + i + len]] == slot_[list.cells[b + i]] + len) ++len;
      list.runs.push_back({i, slot_[list.cells[b + i]], len});
      i += len;
    }
    list.run_begin.push_back(static_cast<int>(list.runs.size()));
  }
}

// The row kernels write the directions out in d2q9.hpp's numbering: it must not change under them.
static_assert(cx == std::array<int, Q>{0, 1, 0, -1, 0, 1, -1, -1, 1} && cy == std::array<int, Q>{0, 0, 1, 0, -1, 1, 1, -1, -1},
              "update_plain_run and update_mixed_run assume the D2Q9 numbering of d2q9.hpp");

void Lattice::update_plain_run(int first, int last, const double* src, double* dst) const {
  if (collision_ == Collision::TRT) update_plain_run<true>(first, last, src, dst);
  else update_plain_run<false>(first, last, src, dst);
}

template <bool kTrt>
void Lattice::update_plain_run(int first, int last, const double* src, double* dst) const {
  // The pulled populations of the run, direction by direction, and where the results go.
  const double* in[Q];
  double* out[Q];
  for (int q = 0; q < Q; ++q) {
    // A plain cell's neighbours are all fluid: each direction's sources are consecutive active
    // cells, so consecutive slots.
    in[q] = src + q * stride_ + slot_[first - (cx[q] + cy[q] * nx_)];
    out[q] = dst + q * stride_ + slot_[first];
  }
  collide_plain<kTrt>(last - first, in, out);
}

template <bool kTrt>
void Lattice::collide_plain(int n, const double* const* in, double* const* out) const {
  // update_cell for a fluid cell with fluid neighbours, in one pass over n cells with the nine
  // directions written out (d2q9.hpp's numbering): in[q][i] is cell i's pulled population q,
  // out[q][i] its result. p = sum f, j = sum c f, u = j / p0 + a / 2, then BGK,
  // post = f - omega (f - feq) + (1 - omega/2) w c.a, or TRT. The same operations in the same
  // order, except the products with a zero velocity component and the zero source, which add
  // exactly nothing (the populations are equal to update_cell's to the last bit; tested), and
  // 1.5 |u|^2 formed once per cell.
  const double omega = 1.0 / tau_, omega_minus = omega_minus_;
  const double* __restrict f0 = in[0];
  const double* __restrict f1 = in[1];
  const double* __restrict f2 = in[2];
  const double* __restrict f3 = in[3];
  const double* __restrict f4 = in[4];
  const double* __restrict f5 = in[5];
  const double* __restrict f6 = in[6];
  const double* __restrict f7 = in[7];
  const double* __restrict f8 = in[8];
  double* __restrict g0 = out[0];
  double* __restrict g1 = out[1];
  double* __restrict g2 = out[2];
  double* __restrict g3 = out[3];
  double* __restrict g4 = out[4];
  double* __restrict g5 = out[5];
  double* __restrict g6 = out[6];
  double* __restrict g7 = out[7];
  double* __restrict g8 = out[8];
  double force[Q];  // the body force, relaxed as the antisymmetric part is (omega for BGK)
  for (int q = 0; q < Q; ++q)
    force[q] = (1 - 0.5 * (kTrt ? omega_minus : omega)) * w[q] * (cx[q] * ax_ + cy[q] * ay_);
  const double ax = ax_, ay = ay_, w0 = w[0], w1 = w[1], w5 = w[5];
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double a0 = f0[i], a1 = f1[i], a2 = f2[i], a3 = f3[i], a4 = f4[i], a5 = f5[i], a6 = f6[i], a7 = f7[i],
                 a8 = f8[i];
    const double p = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8;
    const double ux = (a1 - a3 + a5 - a6 - a7 + a8) / p0 + 0.5 * ax;
    const double uy = (a2 - a4 + a5 + a6 - a7 - a8) / p0 + 0.5 * ay;
    const double usq = 1.5 * (ux * ux + uy * uy);
    auto feq = [&](double eu, double wq) { return wq * (p + p0 * (3.0 * eu + 4.5 * eu * eu - usq)); };
    const double e0 = feq(0.0, w0), e1 = feq(ux, w1), e2 = feq(uy, w1), e3 = feq(-ux, w1), e4 = feq(-uy, w1),
                 e5 = feq(ux + uy, w5), e6 = feq(-ux + uy, w5), e7 = feq(-ux - uy, w5), e8 = feq(ux - uy, w5);
    if constexpr (kTrt) {
      // A direction q and its opposite o share the symmetric part and have opposite
      // antisymmetric parts, exactly (IEEE addition commutes, subtraction is antisymmetric):
      // each pair's parts are formed once. The rest direction's antisymmetric part is 0.
      auto pair = [&](double f, double e, double fo, double eo, double fq, double fqo, double& gq, double& go) {
        const double sym = omega * (0.5 * (f + fo) - 0.5 * (e + eo));
        const double anti = omega_minus * (0.5 * (f - fo) - 0.5 * (e - eo));
        gq = f - sym - anti + fq;
        go = fo - sym + anti + fqo;
      };
      g0[i] = a0 - omega * (0.5 * (a0 + a0) - 0.5 * (e0 + e0)) + force[0];
      pair(a1, e1, a3, e3, force[1], force[3], g1[i], g3[i]);
      pair(a2, e2, a4, e4, force[2], force[4], g2[i], g4[i]);
      pair(a5, e5, a7, e7, force[5], force[7], g5[i], g7[i]);
      pair(a6, e6, a8, e8, force[6], force[8], g6[i], g8[i]);
    } else {
      auto post = [&](double f, double e, double fq) { return f - omega * (f - e) + fq; };
      g0[i] = post(a0, e0, force[0]);
      g1[i] = post(a1, e1, force[1]);
      g2[i] = post(a2, e2, force[2]);
      g3[i] = post(a3, e3, force[3]);
      g4[i] = post(a4, e4, force[4]);
      g5[i] = post(a5, e5, force[5]);
      g6[i] = post(a6, e6, force[6]);
      g7[i] = post(a7, e7, force[7]);
      g8[i] = post(a8, e8, force[8]);
    }
  }
}

void Lattice::update_listed_mixed(int first, int last, const double* src, double* dst) const {
  if (collision_ == Collision::TRT) update_listed_mixed<true>(first, last, src, dst);
  else update_listed_mixed<false>(first, last, src, dst);
}

void Lattice::update_listed_plain(int first, int last, const double* src, double* dst) const {
  if (collision_ == Collision::TRT) update_listed_plain<true>(first, last, src, dst);
  else update_listed_plain<false>(first, last, src, dst);
}

template <bool kTrt>
void Lattice::update_listed_plain(int first, int last, const double* src, double* dst) const {
  // Listed fluid cells without a source (first is a block's start): gathered, the moving walls'
  // terms added to the bounced populations, the plain kernel's arithmetic on the block's
  // arrays (update_cell's for eps = 0 to the last bit, tested), back run by run.
  double f[Q][kListBlock], g[Q][kListBlock];
  const double* in[Q];
  double* out[Q];
  const int n = last - first;
  gather(listed_plain_, first, n, src, f);
  for (int q = 0; q < Q; ++q) in[q] = f[q], out[q] = g[q];
  collide_plain<kTrt>(n, in, out);
  scatter(listed_plain_, first / kListBlock, g, dst);
}

void Lattice::gather(const ListedCells& list, int first, int n, const double* src, double (*f)[kListBlock]) const {
  // Through the offsets build_gather made: the pulled population, or the cell's own opposite
  // one where the source is a wall, to which half-way bounce-back from a moving wall adds
  // 6 w_q p0 (c_q . u_wall) (He-Luo form), as in update_cell; the velocities are read now (they
  // change every window without a refresh).
  for (int q = 0; q < Q; ++q) {
    const std::ptrdiff_t* from = list.from.data() + static_cast<std::size_t>(first) * Q + static_cast<std::size_t>(q) * n;
#pragma omp simd
    for (int i = 0; i < n; ++i) f[q][i] = src[from[i]];
  }
  const int block = first / kListBlock;
  for (int l = list.link_begin[block]; l < list.link_begin[block + 1]; ++l) {
    const WallLink& link = list.links[l];
    const int q = link.direction;
    f[q][link.position] += 6.0 * w[q] * p0 * (cx[q] * wall_ux_lb[link.wall] + cy[q] * wall_uy_lb[link.wall]);
  }
}

void Lattice::scatter(const ListedCells& list, int block, const double (*g)[kListBlock], double* dst) const {
  // Back run by run of consecutive slots (a crossing band's listed cells are often consecutive
  // across rows): contiguous stores. One store per cell and direction cost twice the whole
  // update of a crossing band.
  for (int r = list.run_begin[block]; r < list.run_begin[block + 1]; ++r) {
    const Run& run = list.runs[r];
    for (int q = 0; q < Q; ++q) {
      double* to = dst + q * stride_ + run.slot;
      const double* from = g[q] + run.position;
      for (int j = 0; j < run.length; ++j) to[j] = from[j];
    }
  }
}

template <bool kTrt>
void Lattice::update_listed_mixed(int first, int last, const double* src, double* dst) const {
  // Listed mixed cells (first is a block's start): gathered (offsets made by build_gather: the
  // pulled population, or the cell's own opposite one where the source is a wall, to which the
  // wall links add the moving-wall term), the partially saturated collision, back run by run.
  double f[Q][kListBlock], post[Q][kListBlock];
  double eps[kListBlock], wx[kListBlock], wy[kListBlock], source[kListBlock];
  const ListedCells& list = listed_mixed_;
  const int n = last - first;
  const int* cell = list.cells.data() + first;
  gather(list, first, n, src, f);
  cell_terms(n, [&](int i) { return cell[i]; }, eps, wx, wy, source);
  double* out[Q];
  for (int q = 0; q < Q; ++q) out[q] = post[q];
  collide_mixed<kTrt>(n, f, eps, wx, wy, source, out);
  scatter(list, first / kListBlock, post, dst);
}

template <class CellOf>
void Lattice::cell_terms(int n, CellOf cell_of, double* eps, double* wx, double* wy, double* source) const {
  // What the partially saturated collision needs of each cell besides its populations.
  const double per_source = source_per_cell_ * cs2;
  for (int i = 0; i < n; ++i) {
    const int c = cell_of(i);
    eps[i] = solid_fraction[c];
    wx[i] = wall_ux_lb[c];
    wy[i] = wall_uy_lb[c];
    source[i] = is_source_[c] ? per_source : 0.0;
  }
}

void Lattice::update_uniform_run(const Work& run, const double* src, double* dst) const {
  if (collision_ == Collision::TRT) update_uniform_run<true>(run, src, dst);
  else update_uniform_run<false>(run, src, dst);
}

template <bool kTrt>
void Lattice::update_uniform_run(const Work& run, const double* src, double* dst) const {
  // A long run of bounce or mixed cells whose every direction comes from walls for all of its
  // cells or from fluid for all (a partially saturated row along a straight crack): the
  // gather is contiguous — the pulled populations from consecutive slots, or the cells' own
  // opposite ones plus the moving-wall term of the wall cells beside them — and the results go
  // straight to the run's slots.
  const int c0 = active_[run.first], slot0 = run.first;
  double f[Q][kListBlock];
  double eps[kListBlock], wx[kListBlock], wy[kListBlock], source[kListBlock];
  for (int b = 0; b < run.cells; b += kListBlock) {
    const int n = std::min(kListBlock, run.cells - b);
    for (int q = 0; q < Q; ++q) {
      const int off = cx[q] + cy[q] * nx_;
      if (run.bounced >> q & 1) {
        const double* back = src + opposite[q] * stride_ + slot0 + b;
        const double* sux = wall_ux_lb.data() + c0 + b - off;
        const double* suy = wall_uy_lb.data() + c0 + b - off;
        const double ex = cx[q], ey = cy[q], k = 6.0 * w[q] * p0;
#pragma omp simd
        for (int i = 0; i < n; ++i) f[q][i] = back[i] + k * (ex * sux[i] + ey * suy[i]);
      } else {
        const double* in = src + q * stride_ + slot_[c0 + b - off];
#pragma omp simd
        for (int i = 0; i < n; ++i) f[q][i] = in[i];
      }
    }
    double* out[Q];
    for (int q = 0; q < Q; ++q) out[q] = dst + q * stride_ + slot0 + b;
    if (run.kind == Kind::Bounce) {
      const double* in[Q];
      for (int q = 0; q < Q; ++q) in[q] = f[q];
      collide_plain<kTrt>(n, in, out);
      continue;
    }
    cell_terms(n, [&](int i) { return c0 + b + i; }, eps, wx, wy, source);
    collide_mixed<kTrt>(n, f, eps, wx, wy, source, out);
  }
}

template <bool kTrt>
void Lattice::collide_mixed(int n, const double (*f)[kListBlock], const double* eps, const double* wx, const double* wy,
                            const double* source, double* const* out) const {
  // update_cell's collision for n gathered cells, written out per direction so that the
  // compiler vectorises it: the partially saturated one with B = 0 for fluid cells (exactly the
  // plain BGK update: omega (1 - 0) = omega, 0 Omega_s = 0; under TRT the fluid cells take the
  // TRT update instead), each equilibrium once.
  constexpr int kBlock = kListBlock;
  double feq[Q][kBlock], feq_wall[Q][kBlock];
  double p[kBlock], ux[kBlock], uy[kBlock], usq[kBlock], B[kBlock], wsq[kBlock];
  const double omega = 1.0 / tau_, t = tau_ - 0.5, relax_force = 1 - 0.5 * omega;
  const double omega_minus = omega_minus_, relax_force_minus = 1 - 0.5 * omega_minus_;
#pragma omp simd
  for (int i = 0; i < n; ++i) {  // the moments as in update_plain_run
    p[i] = f[0][i] + f[1][i] + f[2][i] + f[3][i] + f[4][i] + f[5][i] + f[6][i] + f[7][i] + f[8][i];
    ux[i] = f[1][i] - f[3][i] + f[5][i] - f[6][i] - f[7][i] + f[8][i];
    uy[i] = f[2][i] - f[4][i] + f[5][i] + f[6][i] - f[7][i] - f[8][i];
  }
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    ux[i] = ux[i] / p0 + 0.5 * ax_;
    uy[i] = uy[i] / p0 + 0.5 * ay_;
    usq[i] = 1.5 * (ux[i] * ux[i] + uy[i] * uy[i]);
    const double weight = eps[i] * t / ((1.0 - eps[i]) + t);
    B[i] = eps[i] > 0 ? weight : 0.0;
    wsq[i] = 1.5 * (wx[i] * wx[i] + wy[i] * wy[i]);
  }
  for (int q = 0; q < Q; ++q) {
    const double ex = cx[q], ey = cy[q], wq = w[q];
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      const double eu = ex * ux[i] + ey * uy[i];
      feq[q][i] = wq * (p[i] + p0 * (3.0 * eu + 4.5 * eu * eu - usq[i]));
      const double ew = ex * wx[i] + ey * wy[i];
      feq_wall[q][i] = wq * (p[i] + p0 * (3.0 * ew + 4.5 * ew * ew - wsq[i]));
    }
  }
  // Under TRT a block of partially saturated cells only (a crack a few cells across is nearly
  // all of them) needs no fluid update, and one without any no partially saturated one: each
  // branch computes exactly what the select would keep.
  bool all_partial = true, any_partial = false;
  for (int i = 0; i < n; ++i) all_partial = all_partial && eps[i] > 0, any_partial = any_partial || eps[i] > 0;
  for (int q = 0; q < Q; ++q) {
    const int o = opposite[q];
    const double wq = w[q], dot_a = cx[q] * ax_ + cy[q] * ay_;
    double* to = out[q];
    auto psm = [&](int i) {
      const double omega_s = f[o][i] - f[q][i] + feq_wall[q][i] - feq[o][i];
      return f[q][i] - omega * (1.0 - B[i]) * (f[q][i] - feq[q][i]) + B[i] * omega_s +
             (1.0 - B[i]) * relax_force * wq * dot_a + wq * source[i];
    };
    auto fluid = [&](int i) {  // TRT for fluid cells; partially saturated ones relax as under BGK (update_cell)
      const double sym = 0.5 * (f[q][i] + f[o][i]) - 0.5 * (feq[q][i] + feq[o][i]);
      const double anti = 0.5 * (f[q][i] - f[o][i]) - 0.5 * (feq[q][i] - feq[o][i]);
      return f[q][i] - omega * sym - omega_minus * anti + relax_force_minus * wq * dot_a + wq * source[i];
    };
    if (!kTrt || all_partial) {
#pragma omp simd
      for (int i = 0; i < n; ++i) to[i] = psm(i);
    } else if (!any_partial) {
#pragma omp simd
      for (int i = 0; i < n; ++i) to[i] = fluid(i);
    } else {
#pragma omp simd
      for (int i = 0; i < n; ++i) to[i] = eps[i] > 0 ? psm(i) : fluid(i);
    }
  }
}

void Lattice::initialise(double p, double ux, double uy) {
  // The window's start state: the fluid cells now, and the cells that turn fluid later with no
  // fluid next to them (refresh_geometry's hand-over).
  initial_p_ = p, initial_ux_ = ux, initial_uy_ = uy;
  for (std::size_t k = 0; k < active_.size(); ++k)
    for (int q = 0; q < Q; ++q)
      for (int i = 0; i < 2; ++i) base(i)[q * stride_ + k] = equilibrium(q, p, ux, uy);
}

void Lattice::update_cell(int cell, const int* nb, const double* src, double* dst) const {
  double f[Q];
  const int k = slot_[cell];
  for (int q = 0; q < Q; ++q) {
    const int s = nb[q];
    if (s >= 0) {
      f[q] = src[q * stride_ + slot_[s]];
    } else {
      // Half-way bounce-back; a moving wall adds 6 w_q p0 (c_q . u_wall) (He-Luo form).
      f[q] = src[opposite[q] * stride_ + k];
      if (s <= -2) {
        const int wc = -2 - s;
        f[q] += 6.0 * w[q] * p0 * (cx[q] * wall_ux_lb[wc] + cy[q] * wall_uy_lb[wc]);
      }
    }
  }
  double p = 0, jx = 0, jy = 0;
  for (int q = 0; q < Q; ++q) {
    p += f[q];
    jx += cx[q] * f[q];
    jy += cy[q] * f[q];
  }
  // p0 u = sum e_a p_a (eq. 22), taken at mid-step with half the body force (Guo et al. 2002,
  // linear in u): second order for forced flows, exact for Poiseuille with TRT at Lambda 3/16.
  const double ux = jx / p0 + 0.5 * ax_, uy = jy / p0 + 0.5 * ay_;
  const double eps = solid_fraction[cell];
  const double omega = 1.0 / tau_;
  const double source = is_source_[cell] ? source_per_cell_ * cs2 : 0.0;  // K_lb dV = dV / 3
  if (eps <= 0) {
    if (collision_ == Collision::TRT) {
      double feq[Q];
      for (int q = 0; q < Q; ++q) feq[q] = equilibrium(q, p, ux, uy);
      for (int q = 0; q < Q; ++q) {
        const int o = opposite[q];
        const double sym = 0.5 * (f[q] + f[o]) - 0.5 * (feq[q] + feq[o]);
        const double anti = 0.5 * (f[q] - f[o]) - 0.5 * (feq[q] - feq[o]);
        dst[q * stride_ + k] = f[q] - omega * sym - omega_minus_ * anti +
                                  (1 - 0.5 * omega_minus_) * w[q] * (cx[q] * ax_ + cy[q] * ay_) + w[q] * source;
      }
      return;
    }
    for (int q = 0; q < Q; ++q) {
      const double feq = equilibrium(q, p, ux, uy);
      dst[q * stride_ + k] =
          f[q] - omega * (f[q] - feq) + (1 - 0.5 * omega) * w[q] * (cx[q] * ax_ + cy[q] * ay_) + w[q] * source;
    }
    return;
  }
  // Partially saturated cell, eqs. 23-25.
  const double t = tau_ - 0.5;
  const double B = eps * t / ((1.0 - eps) + t);
  const double wx = wall_ux_lb[cell], wy = wall_uy_lb[cell];
  // Each equilibrium once (they were formed three times per direction; same values).
  double feq[Q], feq_wall[Q];
  for (int q = 0; q < Q; ++q) {
    feq[q] = equilibrium(q, p, ux, uy);
    feq_wall[q] = equilibrium(q, p, wx, wy);
  }
  for (int q = 0; q < Q; ++q) {
    const int o = opposite[q];
    const double omega_s = f[o] - f[q] + feq_wall[q] - feq[o];
    dst[q * stride_ + k] = f[q] - omega * (1.0 - B) * (f[q] - feq[q]) + B * omega_s +
                              (1.0 - B) * (1 - 0.5 * omega) * w[q] * (cx[q] * ax_ + cy[q] * ay_) + w[q] * source;
  }
}

void Lattice::step_active() {
  const double* src = base(cur_);
  double* dst = base(1 - cur_);
  // Each thread a contiguous stretch of the work (schedule_work), of as many cells as the
  // others; every cell is updated once whoever takes it, so the results do not depend on the
  // thread count (tested).
  const std::size_t total = static_cast<std::size_t>(work_cells_.back());
#pragma omp parallel
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads()), t = static_cast<std::size_t>(omp_get_thread_num());
    const auto begin = std::lower_bound(work_cells_.begin(), work_cells_.end() - 1, static_cast<int>(total * t / threads));
    const auto end = std::lower_bound(work_cells_.begin(), work_cells_.end() - 1, static_cast<int>(total * (t + 1) / threads));
    for (auto i = begin - work_cells_.begin(); i < end - work_cells_.begin(); ++i) {
      const Work& item = work_[static_cast<std::size_t>(i)];
      switch (item.what) {
        case Work::Run: {
          const int c = active_[item.first];
          update_plain_run(c, c + item.cells, src, dst);
          break;
        }
        case Work::UniformRun: update_uniform_run(item, src, dst); break;
        case Work::Single:
          update_cell(active_[item.first], &single_neighbours_[static_cast<std::size_t>(item.neighbours)], src, dst);
          break;
        case Work::ListedPlain: update_listed_plain(item.first, item.first + item.cells, src, dst); break;
        case Work::ListedMixed: update_listed_mixed(item.first, item.first + item.cells, src, dst); break;
      }
    }
  }
  cur_ = 1 - cur_;
  ++steps_;
}

double Lattice::impose_pressure(int cell, double p_lb) {
  const double before = pressure(cell);
  double ux, uy;
  velocity(cell, ux, uy);
  if (slot_[cell] < 0) throw std::invalid_argument("lattice: impose_pressure on cell " + std::to_string(cell) + ", a wall");
  for (int q = 0; q < Q; ++q) base(cur_)[q * stride_ + slot_[cell]] = equilibrium(q, p_lb, ux, uy);
  return p_lb - before;
}

double Lattice::pressure(int cell) const {
  double p = 0;
  for (int q = 0; q < Q; ++q) p += population(q, cell);
  return p;
}

void Lattice::velocity(int cell, double& ux, double& uy) const {
  double jx = 0, jy = 0;
  for (int q = 0; q < Q; ++q) {
    jx += cx[q] * population(q, cell);
    jy += cy[q] * population(q, cell);
  }
  // The stored populations are post-collision: their momentum includes the whole step's body
  // force; the physical (mid-step) velocity has half of it.
  ux = jx / p0 - 0.5 * ax_;
  uy = jy / p0 - 0.5 * ay_;
}

void Lattice::moments(Moments& m) const {
  const std::size_t n = active_.size();
  m.p.assign(n, 0.0), m.ux.assign(n, 0.0), m.uy.assign(n, 0.0);
  const double* f = base(cur_);
  double *p = m.p.data(), *jx = m.ux.data(), *jy = m.uy.data();
  // Direction by direction over the slots: the same sums, in the same order, as pressure() and
  // velocity() form per cell; each thread a stretch of the slots.
#pragma omp parallel if (n >= 4096)
  {
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t from = n * t / threads, to = n * (t + 1) / threads;
    for (int q = 0; q < Q; ++q) {
      const double* fq = f + static_cast<std::size_t>(q) * stride_;
      const double ex = cx[q], ey = cy[q];
      for (std::size_t k = from; k < to; ++k) {
        p[k] += fq[k];
        jx[k] += ex * fq[k];
        jy[k] += ey * fq[k];
      }
    }
    for (std::size_t k = from; k < to; ++k) jx[k] = jx[k] / p0 - 0.5 * ax_, jy[k] = jy[k] / p0 - 0.5 * ay_;
  }
}

// States (checkpoints, restart files) hold the fluid cells' populations in slot order (the
// active list, ascending, comes with them) and the window's geometry arrays.
void Lattice::save(State& s) const {
  s.active = active_;
  const std::size_t n = active_.size();
  s.populations.resize(n * Q);
  const double* f = base(cur_);
  for (int q = 0; q < Q; ++q) std::copy_n(f + q * stride_, n, s.populations.begin() + q * n);
  s.solid_fraction = solid_fraction;
  s.wall_ux = wall_ux_lb;
  s.wall_uy = wall_uy_lb;
  s.steps = steps_;
}

Lattice::State Lattice::save() const {
  State s;
  save(s);
  return s;
}

void Lattice::load(const State& s) {
  const auto window = static_cast<std::size_t>(cells());
  if (s.solid_fraction.size() != window || s.wall_ux.size() != window || s.wall_uy.size() != window ||
      s.populations.size() != s.active.size() * Q)
    throw std::invalid_argument("lattice state of another size: " + std::to_string(s.solid_fraction.size()) +
                                " cells for a window of " + std::to_string(window));
  for (std::size_t k = 0; k < s.active.size(); ++k)
    if (s.active[k] < 0 || static_cast<std::size_t>(s.active[k]) >= window || (k && s.active[k] <= s.active[k - 1]) ||
        !(s.solid_fraction[s.active[k]] < 1.0))
      throw std::invalid_argument("lattice state: its fluid cells are not ascending indices of non-wall cells");
  // ... and every non-wall cell of the state among them (checked before anything changes).
  const auto non_wall = std::count_if(s.solid_fraction.begin(), s.solid_fraction.end(), [](double e) { return e < 1.0; });
  if (static_cast<std::size_t>(non_wall) != s.active.size())
    throw std::invalid_argument("lattice state: " + std::to_string(non_wall) + " non-wall cells for " +
                                std::to_string(s.active.size()) + " fluid cells");
  // Only a cell fluid now or in the state can change kind: the rest are walls in both.
  std::vector<int> changed;
  changed.reserve(active_.size() + s.active.size());
  std::set_union(active_.begin(), active_.end(), s.active.begin(), s.active.end(), std::back_inserter(changed));
  solid_fraction = s.solid_fraction;
  wall_ux_lb = s.wall_ux;
  wall_uy_lb = s.wall_uy;
  update_geometry(changed, false);  // the populations come with the state: no fill or hand-over
  const std::size_t n = active_.size();
  for (int q = 0; q < Q; ++q)
    for (int i = 0; i < 2; ++i) std::copy_n(s.populations.begin() + q * n, n, base(i) + q * stride_);
  steps_ = s.steps;
}

double Lattice::total_pressure() const {
  double s = 0;
  for (int c : active_) s += pressure(c);
  return s;
}

}  // namespace hydrofrac::fluid
