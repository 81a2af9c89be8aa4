#include "hydrofrac/solid/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hydrofrac::solid {

double Mesh::signed_area(int t) const {
  const Vec2 &a = nodes[triangles[t][0]], &b = nodes[triangles[t][1]], &c = nodes[triangles[t][2]];
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
}

double Mesh::min_altitude(int t) const {
  double longest = 0;
  for (int k = 0; k < 3; ++k)
    longest = std::max(longest, (nodes[triangles[t][(k + 1) % 3]] - nodes[triangles[t][k]]).norm());
  return 2.0 * std::abs(signed_area(t)) / longest;
}

void Mesh::validate() const {
  if (material.size() != triangles.size())
    throw std::invalid_argument("mesh has " + std::to_string(triangles.size()) + " triangles but " +
                                std::to_string(material.size()) + " material entries");
  for (int t = 0; t < triangle_count(); ++t) {
    for (int n : triangles[t])
      if (n < 0 || n >= node_count())
        throw std::invalid_argument("mesh triangle " + std::to_string(t) + " references node " + std::to_string(n) +
                                    ", but the mesh has " + std::to_string(node_count()) + " nodes");
    double longest2 = 0;
    for (int k = 0; k < 3; ++k)
      longest2 = std::max(longest2, (nodes[triangles[t][(k + 1) % 3]] - nodes[triangles[t][k]]).squaredNorm());
    const double area = signed_area(t);
    std::ostringstream os;
    os << "mesh triangle " << t << " (nodes " << triangles[t][0] << ", " << triangles[t][1] << ", " << triangles[t][2]
       << ")";
    if (std::abs(area) <= 1e-12 * longest2) {
      os << " is degenerate (area " << area << " m^2): remove it or fix the mesh";
      throw std::invalid_argument(os.str());
    }
    if (area < 0) {
      os << " is inverted (clockwise, signed area " << area << " m^2): reorder its nodes counter-clockwise";
      throw std::invalid_argument(os.str());
    }
  }
}

Mesh structured_rectangle(double x0, double y0, double width, double height, int nx, int ny) {
  if (nx < 1 || ny < 1 || !(width > 0) || !(height > 0))
    throw std::invalid_argument("structured mesh needs nx, ny >= 1 and a positive size, got nx = " +
                                std::to_string(nx) + ", ny = " + std::to_string(ny));
  std::vector<double> xs(nx + 1), ys(ny + 1);
  for (int i = 0; i <= nx; ++i) xs[i] = x0 + width * i / nx;
  for (int j = 0; j <= ny; ++j) ys[j] = y0 + height * j / ny;
  return structured_grid(xs, ys);
}

void check_grid_coordinates(const std::vector<double>& xs, const std::vector<double>& ys, const std::string& grid) {
  if (xs.size() < 2 || ys.size() < 2) throw std::invalid_argument(grid + " needs at least two coordinates per direction");
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    if (!(xs[i + 1] > xs[i])) throw std::invalid_argument(grid + " x coordinates must increase");
  for (std::size_t j = 0; j + 1 < ys.size(); ++j)
    if (!(ys[j + 1] > ys[j])) throw std::invalid_argument(grid + " y coordinates must increase");
}

Mesh structured_grid(const std::vector<double>& xs, const std::vector<double>& ys) {
  check_grid_coordinates(xs, ys, "structured grid");
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1;
  Mesh m;
  m.nodes.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.emplace_back(xs[i], ys[j]);
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {  // diagonal a-c
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {  // diagonal b-d
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  }
  m.material.assign(m.triangles.size(), 0);
  return m;
}

std::vector<double> graded_coordinates(double lo, double hi, double fine_lo, double fine_hi, double h, double growth) {
  if (!(lo <= fine_lo && fine_lo < fine_hi && fine_hi <= hi && h > 0 && growth >= 1))
    throw std::invalid_argument("graded grid needs lo <= fine_lo < fine_hi <= hi, h > 0 and growth >= 1");
  const int n = static_cast<int>(std::round((fine_hi - fine_lo) / h));
  std::vector<double> fine;
  for (int i = 0; i <= n; ++i) fine.push_back(fine_lo + (fine_hi - fine_lo) * i / n);
  std::vector<double> left, right;
  for (double x = fine_lo, d = h * growth; x > lo;) {
    x = (x - d - lo < 0.5 * d) ? lo : x - d;  // do not leave a sliver at the edge
    left.push_back(x);
    d *= growth;
  }
  for (double x = fine_hi, d = h * growth; x < hi;) {
    x = (hi - x - d < 0.5 * d) ? hi : x + d;
    right.push_back(x);
    d *= growth;
  }
  std::vector<double> out(left.rbegin(), left.rend());
  out.insert(out.end(), fine.begin(), fine.end());
  out.insert(out.end(), right.begin(), right.end());
  return out;
}

}  // namespace hydrofrac::solid
