// Heterogeneous rock: facets between two materials get the contact properties, facets along a
// marked line get the discontinuity's, and an image maps to the right material counts.
#include <gtest/gtest.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "hydrofrac/solid/facet_properties.hpp"
#include "hydrofrac/solid/image_materials.hpp"
#include "hydrofrac/solid/topology.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::solid {
namespace {

// 8 x 8 cells on [0, 1]^2; material 1 in the cells with x > 0.5 (a straight contact at x = 0.5).
Mesh two_halves() {
  Mesh m = structured_rectangle(0, 0, 1, 1, 8, 8);
  for (int t = 0; t < m.triangle_count(); ++t) {
    Vec2 c = Vec2::Zero();
    for (int n : m.triangles[t]) c += m.nodes[n] / 3;
    m.material[t] = c.x() > 0.5 ? 1 : 0;
  }
  return m;
}

TEST(FacetProperties, ContactFacetsGetTheContactValue) {
  const Mesh m = two_halves();
  FacetPropertyRules rules;
  rules.matrix = 0;
  rules.inside = {0, 1};
  rules.contacts[{0, 1}] = 2;
  const std::vector<int> sets = assign_facet_properties(m, rules);
  Mesh copy = m;
  const Topology topo(copy);
  int contact = 0;
  for (int f = 0; f < topo.facet_count(); ++f) {
    const auto o = topo.facets()[f].origin_nodes;
    const bool on_contact = std::abs(m.nodes[o[0]].x() - 0.5) < 1e-12 && std::abs(m.nodes[o[1]].x() - 0.5) < 1e-12;
    if (on_contact) {
      EXPECT_EQ(sets[f], 2) << "facet " << f;
      ++contact;
    } else {
      const int mat = m.material[topo.facets()[f].triangle[0]];
      EXPECT_EQ(sets[f], mat) << "facet " << f << " inside material " << mat;
    }
  }
  EXPECT_EQ(contact, 8);
}

TEST(FacetProperties, FacetsAlongAMarkedLineGetItsValue) {
  Mesh m = structured_rectangle(0, 0, 1, 1, 8, 8);
  FacetPropertyRules rules;
  rules.lines.push_back({Vec2(0.25, 0.5), Vec2(0.75, 0.5), 3});  // horizontal, along grid line y = 0.5
  const std::vector<int> sets = assign_facet_properties(m, rules);
  Mesh copy = m;
  const Topology topo(copy);
  int on_line = 0;
  for (int f = 0; f < topo.facet_count(); ++f) {
    const auto o = topo.facets()[f].origin_nodes;
    const Vec2 &p = m.nodes[o[0]], &q = m.nodes[o[1]];
    const bool inside = std::abs(p.y() - 0.5) < 1e-12 && std::abs(q.y() - 0.5) < 1e-12 &&
                        std::min(p.x(), q.x()) >= 0.25 - 1e-12 && std::max(p.x(), q.x()) <= 0.75 + 1e-12;
    EXPECT_EQ(sets[f], inside ? 3 : 0) << "facet " << f;
    on_line += inside;
  }
  EXPECT_EQ(on_line, 4);
}

TEST(ImageMaterials, MajorityColourOfEachTriangle) {
  // 40 x 40 pixel image of a 1 m square: red left of x = 0.3 m, blue right of it. On an 10 x 10
  // mesh the cells of the column 0.2 < x < 0.3 are 100 % red, 0.3 < x < 0.4 100 % blue: the grid
  // line falls on a pixel boundary (0.3 m = 12 px), so counts are exact: 3 of 10 columns red.
  const int w = 40, h = 40;
  std::vector<std::uint8_t> pixels(3 * w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &pixels[3 * (y * w + x)];
      const bool red = x < 12;
      p[0] = red ? 255 : 0;
      p[1] = 0;
      p[2] = red ? 0 : 255;
    }
  const std::string path = testing::scratch_dir("image_materials") + "/two.png";
  ASSERT_TRUE(stbi_write_png(path.c_str(), w, h, 3, pixels.data(), 3 * w));
  const MaterialImage image = MaterialImage::load(path);
  ASSERT_EQ(image.width, 40);
  Mesh m = structured_rectangle(0, 0, 1, 1, 10, 10);
  map_image_materials(m, image, {Vec2(0, 0), 1.0 / 40}, {{{255, 0, 0}, 0}, {{0, 0, 255}, 1}});
  int red = 0;
  for (int t = 0; t < m.triangle_count(); ++t) red += m.material[t] == 0;
  EXPECT_EQ(red, 3 * 10 * 2);
}

// Area of the part of a triangle with x < cut (one Sutherland-Hodgman clip, then shoelace).
double area_left_of(const std::array<Vec2, 3>& tri, double cut) {
  std::vector<Vec2> out;
  for (int k = 0; k < 3; ++k) {
    const Vec2 &p = tri[k], &q = tri[(k + 1) % 3];
    const bool pin = p.x() < cut, qin = q.x() < cut;
    if (pin) out.push_back(p);
    if (pin != qin) out.push_back(p + (q - p) * ((cut - p.x()) / (q.x() - p.x())));
  }
  double a = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Vec2 &p = out[k], &q = out[(k + 1) % out.size()];
    a += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  return a;
}

TEST(ImageMaterials, MajorityOfTheAreaDecidesAStraddlingTriangle) {
  // The colour boundary at x = 0.26 m cuts the triangles of the column 0.2 < x < 0.3; the
  // material of each is compared with the majority computed by exact clipping. Triangles whose
  // red share is within 5 % of one half are left out: 16^2 samples resolve the share to ~1/16.
  const int w = 100, h = 100;
  std::vector<std::uint8_t> pixels(3 * w * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pixels[3 * (y * w + x) + (x < 26 ? 0 : 2)] = 255;
  const std::string path = testing::scratch_dir("image_straddle") + "/cut.png";
  ASSERT_TRUE(stbi_write_png(path.c_str(), w, h, 3, pixels.data(), 3 * w));
  Mesh m = structured_rectangle(0, 0, 1, 1, 10, 10);
  map_image_materials(m, MaterialImage::load(path), {Vec2(0, 0), 0.01}, {{{255, 0, 0}, 0}, {{0, 0, 255}, 1}}, 16);
  int checked_straddling = 0;
  for (int t = 0; t < m.triangle_count(); ++t) {
    const std::array<Vec2, 3> tri{m.nodes[m.triangles[t][0]], m.nodes[m.triangles[t][1]], m.nodes[m.triangles[t][2]]};
    const double share = area_left_of(tri, 0.26) / m.signed_area(t);
    if (std::abs(share - 0.5) < 0.05) continue;
    EXPECT_EQ(m.material[t], share > 0.5 ? 0 : 1) << "triangle " << t << " red share " << share;
    checked_straddling += share > 0 && share < 1;
  }
  EXPECT_GE(checked_straddling, 10);
}

TEST(ImageMaterials, UnknownColourIsNamed) {
  std::vector<std::uint8_t> pixels(3 * 4 * 4, 17);
  const std::string path = testing::scratch_dir("image_unknown") + "/grey.png";
  ASSERT_TRUE(stbi_write_png(path.c_str(), 4, 4, 3, pixels.data(), 12));
  Mesh m = structured_rectangle(0, 0, 1, 1, 1, 1);
  try {
    map_image_materials(m, MaterialImage::load(path), {Vec2(0, 0), 0.25}, {{{255, 0, 0}, 0}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("#111111"), std::string::npos) << e.what();
  }
}

TEST(ImageMaterials, MissingFileIsNamed) {
  try {
    MaterialImage::load("/no/such/granite.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/granite.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace hydrofrac::solid
