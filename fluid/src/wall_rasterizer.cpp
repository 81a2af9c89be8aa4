#include "hydrofrac/fluid/wall_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <omp.h>

#include "hydrofrac/messages/errors.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::fluid {

using protocol::Point;

namespace {

// Keeps the part of in[0, n) on the side where keep(p) >= 0 of a line, written to out (room for
// n + 1 points); `cut` gives the crossing. Returns the number of points kept.
template <class Keep, class Cut>
int clip(const Point* in, int n, Point* out, Keep keep, Cut cut) {
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const Point& p = in[k];
    const Point& q = in[(k + 1) % n];
    const double kp = keep(p), kq = keep(q);
    if (kp >= 0) out[m++] = p;
    if ((kp >= 0) != (kq >= 0)) out[m++] = cut(p, q, kp / (kp - kq));
  }
  return m;
}

double shoelace(const Point* poly, int n) {
  double a = 0;
  for (int k = 0; k < n; ++k) {
    const Point& p = poly[k];
    const Point& q = poly[(k + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

double shoelace(const std::vector<Point>& poly) { return shoelace(poly.data(), static_cast<int>(poly.size())); }

// Where segments p0 -> p1 and q0 -> q1 cross strictly inside both, the crossing point.
bool crossing(const Point& p0, const Point& p1, const Point& q0, const Point& q1, Point& at) {
  const double rx = p1.x - p0.x, ry = p1.y - p0.y, sx = q1.x - q0.x, sy = q1.y - q0.y;
  const double d = rx * sy - ry * sx;
  if (d == 0) return false;
  const double t = ((q0.x - p0.x) * sy - (q0.y - p0.y) * sx) / d;
  const double u = ((q0.x - p0.x) * ry - (q0.y - p0.y) * rx) / d;
  if (!(t > 0 && t < 1 && u > 0 && u < 1)) return false;
  at = {p0.x + t * rx, p0.y + t * ry};
  return true;
}

// A convex polygon's boundary seen from below and from above: two polylines in x, each a
// function y(x) over [x_min, x_max] — the lower chain runs counter-clockwise from the leftmost
// to the rightmost vertex, the upper one back (reversed here to run left to right). The
// polygon's area between x = a and x = b is the integral of upper - lower, walked cell by cell
// from the left with one pointer per chain: a row's partial cells cost O(1) each, where
// clipping each against its two sides cost two passes over the polygon.
class ConvexColumns {
 public:
  // `poly` counter-clockwise, m >= 3 points; heights are taken from y_ref (the row's bottom:
  // in the strip's own scale, the window's coordinates cancel nowhere).
  ConvexColumns(const Point* poly, int m, double y_ref) {
    int l_low = 0, l_high = 0, r_low = 0, r_high = 0;
    for (int k = 1; k < m; ++k) {
      const Point& p = poly[k];
      if (p.x < poly[l_low].x || (p.x == poly[l_low].x && p.y < poly[l_low].y)) l_low = k;
      if (p.x < poly[l_high].x || (p.x == poly[l_high].x && p.y > poly[l_high].y)) l_high = k;
      if (p.x > poly[r_low].x || (p.x == poly[r_low].x && p.y < poly[r_low].y)) r_low = k;
      if (p.x > poly[r_high].x || (p.x == poly[r_high].x && p.y > poly[r_high].y)) r_high = k;
    }
    for (int k = l_low;; k = (k + 1) % m) {
      lower_.add(poly[k], y_ref);
      if (k == r_low) break;
    }
    for (int k = r_high;; k = (k + 1) % m) {
      upper_.add(poly[k], y_ref);
      if (k == l_high) break;
    }
    upper_.reverse();
  }

  // Area between x = a and x = b (a >= the previous call's a: the chains' pointers only advance).
  double area(double a, double b) { return upper_.integral(a, b) - lower_.integral(a, b); }

 private:
  class Chain {
   public:
    void add(const Point& p, double y_ref) {
      x_[n_] = p.x, y_[n_] = p.y - y_ref;
      ++n_;
    }
    void reverse() {
      std::reverse(x_, x_ + n_), std::reverse(y_, y_ + n_);
    }
    double integral(double a, double b) {
      while (at_ + 1 < n_ && x_[at_ + 1] <= a) ++at_;
      double sum = 0;
      for (int k = at_; k + 1 < n_ && x_[k] < b; ++k) {
        const double xa = x_[k], xb = x_[k + 1];
        const double s = std::max(a, xa), e = std::min(b, xb);
        if (!(e > s)) continue;
        const double slope = (y_[k + 1] - y_[k]) / (xb - xa);
        sum += (e - s) * (y_[k] + 0.5 * (s + e - 2 * xa) * slope);
      }
      return sum;
    }

   private:
    double x_[16], y_[16];  // a row's strip of a quadrilateral or lobe has at most 4 + 2 points
    int n_ = 0, at_ = 0;
  };
  Chain lower_, upper_;
};

}  // namespace

std::vector<Point> open_region(const std::vector<Point>& quad) {
  // Where two opposite edges cross, the quadrilateral is a bow-tie of two triangles of opposite
  // orientation: the open lobe (counter-clockwise) and the overlapped one (the faces have passed
  // each other there: the solid's contact penalty allows a little). Its shoelace would count the
  // overlap as negative fluid and clipping it per cell as positive — the lattice then held fluid
  // the balance's volume did not count (discontinuity_weak: 5.8e-7 m^2, 0.06 %). Only the open
  // lobe holds fluid.
  Point x;
  std::vector<Point> a, b;
  if (crossing(quad[0], quad[1], quad[2], quad[3], x)) {
    a = {x, quad[1], quad[2]};
    b = {x, quad[3], quad[0]};
  } else if (crossing(quad[1], quad[2], quad[3], quad[0], x)) {
    a = {x, quad[2], quad[3]};
    b = {x, quad[0], quad[1]};
  } else {
    return shoelace(quad) > 0 ? quad : std::vector<Point>{};
  }
  if (shoelace(a) > 0) return a;
  if (shoelace(b) > 0) return b;
  return {};
}

double clipped_area(const std::vector<Point>& polygon, double x0, double y0, double x1, double y1) {
  auto lerp = [](const Point& p, const Point& q, double t) { return Point{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)}; };
  // Each clip adds at most one point. Quadrilaterals (every call of the rasteriser) stay on the
  // stack: this runs for every covered cell of every window.
  const int n = static_cast<int>(polygon.size()), room = n + 4;
  Point small[2][16];
  std::vector<Point> large;
  Point* a = small[0];
  Point* b = small[1];
  if (room > 16) {
    large.resize(2 * static_cast<std::size_t>(room));
    a = large.data();
    b = a + room;
  }
  int m = clip(polygon.data(), n, a, [&](const Point& p) { return p.x - x0; }, lerp);
  m = clip(a, m, b, [&](const Point& p) { return x1 - p.x; }, lerp);
  m = clip(b, m, a, [&](const Point& p) { return p.y - y0; }, lerp);
  m = clip(a, m, b, [&](const Point& p) { return y1 - p.y; }, lerp);
  return m < 3 ? 0.0 : std::abs(shoelace(b, m));
}

namespace {

// An element's overlaps with the cells (into e.overlaps), and for each the nearest point of its
// faces to the cell's centre, handed on as it is made: nearest(distance2, t, side).
template <class Nearest>
void cover(const Window& window, double dx, ElementRegion& e, const protocol::WallNode* const* n, Nearest nearest) {
  e.overlaps.clear();
  e.length_m = std::hypot(n[1]->x - n[0]->x, n[1]->y - n[0]->y);
  // Fluid on the left of both segments: s0.n1 -> s0.n2 -> s1.n1 -> s1.n2 runs round it.
  const std::vector<Point> region =
      open_region({{n[0]->x, n[0]->y}, {n[1]->x, n[1]->y}, {n[2]->x, n[2]->y}, {n[3]->x, n[3]->y}});
  const int corners = static_cast<int>(region.size());
  e.area_m2 = corners ? shoelace(region) : 0.0;
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const Point& p : region) lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y),
                                hi_y = std::max(hi_y, p.y);
  if (!corners) lo_x = lo_y = 1, hi_x = hi_y = 0;  // no cells
  const int i0 = std::max(0, static_cast<int>(std::floor((lo_x - window.x0_m) / dx)));
  const int i1 = std::min(window.nx - 1, static_cast<int>(std::floor((hi_x - window.x0_m) / dx)));
  const int j0 = std::max(0, static_cast<int>(std::floor((lo_y - window.y0_m) / dx)));
  const int j1 = std::min(window.ny - 1, static_cast<int>(std::floor((hi_y - window.y0_m) / dx)));
  // A strictly convex region (counter-clockwise): rasterised row by row, whole cells without
  // clipping (most covered cells of an open crack).
  bool convex = e.area_m2 > 0;
  for (int k = 0; k < corners && convex; ++k) {
    const Point &a = region[k], &b = region[(k + 1) % corners], &c = region[(k + 2) % corners];
    convex = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) > 0;
  }
  // The faces' directions, for the nearest wall point of each cell's centre.
  double ex[2], ey[2], len2[2];
  for (int side = 0; side < 2; ++side) {
    ex[side] = n[2 * side + 1]->x - n[2 * side]->x, ey[side] = n[2 * side + 1]->y - n[2 * side]->y;
    len2[side] = ex[side] * ex[side] + ey[side] * ey[side];
  }
  auto add = [&](int i, int j, double a) {
    const int c = j * window.nx + i;
    e.overlaps.push_back({c, a});
    const double cx = window.x0_m + i * dx + 0.5 * dx, cy = window.y0_m + j * dx + 0.5 * dx;
    double closest = INFINITY, at = 0;
    int by = 0;
    for (int side = 0; side < 2; ++side) {
      const protocol::WallNode& a_n = *n[2 * side];
      const double t = len2[side] > 0
                           ? std::clamp(((cx - a_n.x) * ex[side] + (cy - a_n.y) * ey[side]) / len2[side], 0.0, 1.0)
                           : 0.0;
      const double px = a_n.x + t * ex[side] - cx, py = a_n.y + t * ey[side] - cy, d2 = px * px + py * py;
      if (d2 < closest) closest = d2, at = t, by = side;
    }
    nearest(closest, at, by);
  };
  if (!convex) {
    // A reflex corner: every cell of the bounding box clipped against the whole region.
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double x0 = window.x0_m + i * dx, y0 = window.y0_m + j * dx;
        const double a = e.area_m2 > 0 ? clipped_area(region, x0, y0, x0 + dx, y0 + dx) : 0.0;
        if (a > 0) add(i, j, a);
      }
  } else {
    // Row by row: the region clipped once to the row's strip bounds the cells it touches
    // (an inclined element's bounding box is mostly cells it misses), and the strip's lower and
    // upper chains give each partial cell's area (ConvexColumns). A cell is whole where both the
    // strip's bottom and top chords of the convex region span it: the left boundary of a convex
    // region is furthest right, and the right one furthest left, at the strip's edges.
    Point strip_lo[12], strip[12];
    auto chord = [&](double y, double& lo, double& hi) {
      lo = INFINITY, hi = -INFINITY;
      for (int k = 0; k < corners; ++k) {
        const Point &a = region[k], &b = region[(k + 1) % corners];
        if ((a.y - y) * (b.y - y) > 0 || a.y == b.y) continue;
        const double x = a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x);
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
    };
    auto lerp = [](const Point& p, const Point& q, double t) { return Point{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)}; };
    for (int j = j0; j <= j1; ++j) {
      const double y0 = window.y0_m + j * dx, y1 = y0 + dx;
      int m = clip(region.data(), corners, strip_lo, [&](const Point& p) { return p.y - y0; }, lerp);
      m = clip(strip_lo, m, strip, [&](const Point& p) { return y1 - p.y; }, lerp);
      if (m < 3) continue;
      double sx0 = INFINITY, sx1 = -INFINITY;
      for (int k = 0; k < m; ++k) sx0 = std::min(sx0, strip[k].x), sx1 = std::max(sx1, strip[k].x);
      const int ia = std::max(i0, static_cast<int>(std::floor((sx0 - window.x0_m) / dx)));
      const int ib = std::min(i1, static_cast<int>(std::floor((sx1 - window.x0_m) / dx)));
      double lo0, hi0, lo1, hi1;
      chord(y0, lo0, hi0);
      chord(y1, lo1, hi1);
      const double whole_from = std::max(lo0, lo1), whole_to = std::min(hi0, hi1);
      ConvexColumns columns(strip, m, y0);
      for (int i = ia; i <= ib; ++i) {
        const double x0 = window.x0_m + i * dx, x1 = x0 + dx;
        const double a = x0 >= whole_from && x1 <= whole_to ? (x1 - x0) * (y1 - y0) : columns.area(x0, x1);
        if (a > 0) add(i, j, a);
      }
    }
  }
}

}  // namespace

WallRasterizer::WallRasterizer(const Window& window, const LatticeUnits& units)
    : window_(window), units_(units), slot_of_cell_(static_cast<std::size_t>(window.nx) * window.ny, -1) {}

void WallRasterizer::gather(int cell, double area_m2, double distance2, double t, const protocol::WallNode* a,
                            const protocol::WallNode* b) {
  int& slot = slot_of_cell_[cell];
  if (slot < 0) {
    slot = static_cast<int>(gathered_.size());
    gathered_.push_back({cell, cell / window_.nx, area_m2, distance2, t, a, b});
    return;
  }
  // Per cell, in element order: the areas add up, and the nearest wall point of all elements
  // gives the velocity (the first of equally near ones).
  Gathered& g = gathered_[slot];
  g.area_m2 += area_m2;
  if (distance2 < g.distance2) g.distance2 = distance2, g.t = t, g.a = a, g.b = b;
}

void WallRasterizer::finish() {
  // Ascending cell order by a counting sort on the rows (the crack spans few of the window's),
  // then each row's cells by column where the elements did not leave them so.
  out_.cells.clear();
  if (gathered_.empty()) return;
  int row_lo = window_.ny, row_hi = -1;
  for (const Gathered& g : gathered_) row_lo = std::min(row_lo, g.row), row_hi = std::max(row_hi, g.row);
  rows_.assign(static_cast<std::size_t>(row_hi - row_lo) + 2, 0);
  for (const Gathered& g : gathered_) ++rows_[g.row - row_lo + 1];
  for (std::size_t r = 1; r < rows_.size(); ++r) rows_[r] += rows_[r - 1];
  order_.resize(gathered_.size());
  for (const Gathered& g : gathered_) order_[rows_[g.row - row_lo]++] = g.cell;
  for (std::size_t r = 0, from = 0; r + 1 < rows_.size(); from = rows_[r++]) {
    const auto first = order_.begin() + static_cast<std::ptrdiff_t>(from), last = order_.begin() + rows_[r];
    if (!std::is_sorted(first, last)) std::sort(first, last);
  }
  const double cell_area = units_.dx_m * units_.dx_m, velocity_scale = units_.velocity_scale();
  // Slivers of round-off (a wall on a cell boundary up to the last bit) are no partial cells.
  constexpr double kSliver = 1e-9;
  for (int c : order_) {
    int& slot = slot_of_cell_[c];
    const Gathered& g = gathered_[slot];
    slot = -1;
    const double share = g.area_m2 / cell_area;
    // A full wall cell keeps no wall velocity: its bounce-back would then pump mass in or out
    // for a wall moving normal to itself, on top of the hand-over when cells change state.
    // Moving walls act through their partially saturated cells.
    if (share < kSliver) continue;
    // Wall velocity of the nearest point on either face, linear along the segment.
    // (LatticeUnits::velocity_to_lb, its scale formed once.)
    CellGeometry cell{c, share > 1 - kSliver ? 0.0 : 1.0 - share, ((1 - g.t) * g.a->vx + g.t * g.b->vx) / velocity_scale,
                      ((1 - g.t) * g.a->vy + g.t * g.b->vy) / velocity_scale};
    out_.lattice_area_m2 += (1.0 - cell.solid_fraction) * cell_area;
    out_.cells.push_back(cell);
  }
  gathered_.clear();
}

const Rasterized& WallRasterizer::operator()(const protocol::WallMesh& walls) {
  const auto index = protocol::index_nodes(walls);
  out_.fluid_area_m2 = out_.lattice_area_m2 = 0;
  gathered_.clear();

  // The elements in id order, each with one segment per side.
  element_segments_.clear();
  for (int s = 0; s < static_cast<int>(walls.segments.size()); ++s)
    if (walls.segments[s].element != protocol::kNoElement) element_segments_.emplace_back(walls.segments[s].element, s);
  if (!std::is_sorted(element_segments_.begin(), element_segments_.end()))
    std::sort(element_segments_.begin(), element_segments_.end());
  std::size_t elements = 0;
  for (std::size_t k = 0; k < element_segments_.size(); ++k)
    elements += k == 0 || element_segments_[k].first != element_segments_[k - 1].first;
  out_.elements.resize(elements);  // the elements kept keep their overlaps' storage
  for (std::size_t k = 0, at = 0; k < element_segments_.size(); ++at) {
    ElementRegion& e = out_.elements[at];
    e.element = element_segments_[k].first;
    e.segment[0] = e.segment[1] = -1;
    for (; k < element_segments_.size() && element_segments_[k].first == e.element; ++k) {
      const int s = element_segments_[k].second;
      const protocol::WallSegment& seg = walls.segments[s];
      if (seg.side > 1 || e.segment[seg.side] >= 0)
        throw protocol::ProtocolError("wall mesh: interface element " + std::to_string(seg.element) +
                                      " has more than one segment on side " + std::to_string(seg.side));
      e.segment[seg.side] = s;
    }
    // Checked before any cell is gathered: after a refused mesh the cell map is clean and the
    // next call starts afresh (geometry() is not to be read until then).
    if (e.segment[0] < 0 || e.segment[1] < 0)
      throw protocol::ProtocolError("wall mesh: interface element " + std::to_string(e.element) +
                                    " needs one segment on each side to bound the fluid");
  }
  nodes_.resize(elements);
  nearest_.resize(elements);  // the threads' covers, kept with their storage
  for (std::size_t at = 0; at < elements; ++at) {
    const ElementRegion& e = out_.elements[at];
    const protocol::WallSegment &s0 = walls.segments[e.segment[0]], &s1 = walls.segments[e.segment[1]];
    nodes_[at] = {&walls.nodes[index.at(s0.n1)], &walls.nodes[index.at(s0.n2)], &walls.nodes[index.at(s1.n1)],
                  &walls.nodes[index.at(s1.n2)]};
  }
  // Each element on its own — all of them first on the threads where there are several and
  // enough elements, else each just before its gather (its covers still in cache) — then
  // gathered per cell in element order, whatever the threads.
  const double dx = units_.dx_m;
  const auto count = static_cast<std::ptrdiff_t>(elements);
  const bool threaded = count >= 32 && omp_get_max_threads() > 1;
  if (threaded) {
#pragma omp parallel for schedule(dynamic, 4)
    for (std::ptrdiff_t at = 0; at < count; ++at) {
      std::vector<Nearest>& of = nearest_[at];
      of.clear();
      cover(window_, dx, out_.elements[at], nodes_[at].data(),
            [&](double distance2, double t, int side) { of.push_back({distance2, t, side}); });
    }
  }
  for (std::size_t at = 0; at < elements; ++at) {
    ElementRegion& e = out_.elements[at];
    const protocol::WallNode* const* n = nodes_[at].data();
    auto gather_last = [&](double distance2, double t, int side) {
      const CellOverlap& o = e.overlaps.back();
      gather(o.cell, o.area_m2, distance2, t, n[2 * side], n[2 * side + 1]);
    };
    if (!threaded) {
      cover(window_, dx, e, n, gather_last);
    } else {
      for (std::size_t k = 0; k < e.overlaps.size(); ++k) {
        const Nearest& w = nearest_[at][k];
        gather(e.overlaps[k].cell, e.overlaps[k].area_m2, w.distance2, w.t, n[2 * w.side], n[2 * w.side + 1]);
      }
    }
    out_.fluid_area_m2 += e.area_m2;
  }
  finish();
  return out_;
}

Rasterized rasterize(const protocol::WallMesh& walls, const Window& window, const LatticeUnits& units) {
  WallRasterizer rasterizer(window, units);
  return rasterizer(walls);
}

}  // namespace hydrofrac::fluid
