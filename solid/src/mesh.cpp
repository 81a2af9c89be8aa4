#include "hydrofrac/solid/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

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
  Mesh m;
  m.nodes.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.emplace_back(x0 + width * i / nx, y0 + height * j / ny);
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

}  // namespace hydrofrac::solid
