#include "hydrofrac/fluid/wall_rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "hydrofrac/messages/errors.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::fluid {

using protocol::Point;

namespace {

// Keeps the part of `in` on the side where keep(p) >= 0 of a line; `cut` gives the crossing.
template <class Keep, class Cut>
std::vector<Point> clip(const std::vector<Point>& in, Keep keep, Cut cut) {
  std::vector<Point> out;
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& p = in[k];
    const Point& q = in[(k + 1) % n];
    const double kp = keep(p), kq = keep(q);
    if (kp >= 0) out.push_back(p);
    if ((kp >= 0) != (kq >= 0)) out.push_back(cut(p, q, kp / (kp - kq)));
  }
  return out;
}

double shoelace(const std::vector<Point>& poly) {
  double a = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Point& p = poly[k];
    const Point& q = poly[(k + 1) % poly.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

}  // namespace

double clipped_area(const std::vector<Point>& polygon, double x0, double y0, double x1, double y1) {
  auto lerp = [](const Point& p, const Point& q, double t) { return Point{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)}; };
  std::vector<Point> poly = polygon;
  poly = clip(poly, [&](const Point& p) { return p.x - x0; }, lerp);
  poly = clip(poly, [&](const Point& p) { return x1 - p.x; }, lerp);
  poly = clip(poly, [&](const Point& p) { return p.y - y0; }, lerp);
  poly = clip(poly, [&](const Point& p) { return y1 - p.y; }, lerp);
  return poly.size() < 3 ? 0.0 : std::abs(shoelace(poly));
}

Rasterized rasterize(const protocol::WallMesh& walls, const Window& window, const LatticeUnits& units) {
  const auto index = protocol::index_nodes(walls);
  const double dx = units.dx_m, cell_area = dx * dx;
  const int cells = window.nx * window.ny;
  Rasterized r;
  r.solid_fraction.assign(cells, 1.0);
  r.wall_ux_lb.assign(cells, 0.0);
  r.wall_uy_lb.assign(cells, 0.0);
  std::vector<double> fluid(cells, 0.0), nearest(cells, INFINITY);

  std::map<std::uint32_t, ElementRegion> by_element;
  for (int s = 0; s < static_cast<int>(walls.segments.size()); ++s) {
    const protocol::WallSegment& seg = walls.segments[s];
    if (seg.element == protocol::kNoElement) continue;
    ElementRegion& e = by_element[seg.element];
    e.element = seg.element;
    if (seg.side > 1 || e.segment[seg.side] >= 0)
      throw protocol::ProtocolError("wall mesh: interface element " + std::to_string(seg.element) +
                                    " has more than one segment on side " + std::to_string(seg.side));
    e.segment[seg.side] = s;
  }
  for (auto& [id, e] : by_element) {
    if (e.segment[0] < 0 || e.segment[1] < 0)
      throw protocol::ProtocolError("wall mesh: interface element " + std::to_string(id) +
                                    " needs one segment on each side to bound the fluid");
    const protocol::WallSegment &s0 = walls.segments[e.segment[0]], &s1 = walls.segments[e.segment[1]];
    const protocol::WallNode* n[4] = {&walls.nodes[index.at(s0.n1)], &walls.nodes[index.at(s0.n2)],
                                      &walls.nodes[index.at(s1.n1)], &walls.nodes[index.at(s1.n2)]};
    // Fluid on the left of both segments: s0.n1 -> s0.n2 -> s1.n1 -> s1.n2 runs round it.
    const std::vector<Point> quad = {{n[0]->x, n[0]->y}, {n[1]->x, n[1]->y}, {n[2]->x, n[2]->y}, {n[3]->x, n[3]->y}};
    e.area_m2 = std::max(0.0, shoelace(quad));
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (const Point& p : quad) lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y),
                                hi_y = std::max(hi_y, p.y);
    const int i0 = std::max(0, static_cast<int>(std::floor((lo_x - window.x0_m) / dx)));
    const int i1 = std::min(window.nx - 1, static_cast<int>(std::floor((hi_x - window.x0_m) / dx)));
    const int j0 = std::max(0, static_cast<int>(std::floor((lo_y - window.y0_m) / dx)));
    const int j1 = std::min(window.ny - 1, static_cast<int>(std::floor((hi_y - window.y0_m) / dx)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const double x0 = window.x0_m + i * dx, y0 = window.y0_m + j * dx;
        const double a = e.area_m2 > 0 ? clipped_area(quad, x0, y0, x0 + dx, y0 + dx) : 0.0;
        if (a <= 0) continue;
        const int c = j * window.nx + i;
        fluid[c] += a;
        e.overlaps.push_back({c, a});
        // Wall velocity of the nearest point on either face, linear along the segment.
        const Point centre{x0 + 0.5 * dx, y0 + 0.5 * dx};
        for (int side = 0; side < 2; ++side) {
          const protocol::WallNode &a_n = *n[2 * side], &b_n = *n[2 * side + 1];
          const double ex = b_n.x - a_n.x, ey = b_n.y - a_n.y, len2 = ex * ex + ey * ey;
          const double t = len2 > 0 ? std::clamp(((centre.x - a_n.x) * ex + (centre.y - a_n.y) * ey) / len2, 0.0, 1.0) : 0.0;
          const double px = a_n.x + t * ex - centre.x, py = a_n.y + t * ey - centre.y, d2 = px * px + py * py;
          if (d2 < nearest[c]) {
            nearest[c] = d2;
            r.wall_ux_lb[c] = units.velocity_to_lb((1 - t) * a_n.vx + t * b_n.vx);
            r.wall_uy_lb[c] = units.velocity_to_lb((1 - t) * a_n.vy + t * b_n.vy);
          }
        }
      }
    }
    r.fluid_area_m2 += e.area_m2;
    r.elements.push_back(std::move(e));
  }
  // Slivers of round-off (a wall on a cell boundary up to the last bit) are no partial cells.
  constexpr double kSliver = 1e-9;
  for (int c = 0; c < cells; ++c) {
    const double share = fluid[c] / cell_area;
    r.solid_fraction[c] = share < kSliver ? 1.0 : (share > 1 - kSliver ? 0.0 : 1.0 - share);
    // A full wall cell keeps no wall velocity: its bounce-back would then pump mass in or out
    // for a wall moving normal to itself, on top of the hand-over when cells change state.
    // Moving walls act through their partially saturated cells.
    if (r.solid_fraction[c] >= 1.0) r.wall_ux_lb[c] = r.wall_uy_lb[c] = 0.0;
  }
  return r;
}

}  // namespace hydrofrac::fluid
