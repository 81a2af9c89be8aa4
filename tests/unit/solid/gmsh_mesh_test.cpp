// Gmsh meshes: a hand-written .msh v4 file reads back with its materials and orientation
// fixed or rejected; a generated scene geometry has the notch as a chain of mesh edges, the
// inclusion as its own material with the circle's area, and finer elements in the refinement box.
#include "hydrofrac/solid/gmsh_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "hydrofrac/solid/topology.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::solid {
namespace {

// Unit square as two triangles in surface 1 with physical tag 2; `elements` are 1-based
// node triples.
std::string square_msh(const std::string& elements) {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
         "$Entities\n0 0 1 0\n1 0 0 0 1 1 0 1 2 0\n$EndEntities\n"
         "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n"
         "$Elements\n1 2 1 2\n2 1 2 2\n" + elements + "$EndElements\n";
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::scratch_dir("gmsh_" + name) + "/" + name + ".msh";
  std::ofstream(path) << text;
  return path;
}

TEST(GmshMesh, ReadsAVersion4FileWithItsPhysicalMaterial) {
  const Mesh m = read_gmsh(write("ccw", square_msh("1 1 2 3\n2 1 3 4\n")));
  ASSERT_EQ(m.triangle_count(), 2);
  EXPECT_EQ(m.node_count(), 4);
  EXPECT_EQ(m.material[0], 1);  // physical tag 2 -> material 1
  EXPECT_NEAR(m.signed_area(0) + m.signed_area(1), 1.0, 1e-12);
}

TEST(GmshMesh, AClockwiseSurfaceIsTurned) {
  const Mesh m = read_gmsh(write("cw", square_msh("1 1 3 2\n2 1 4 3\n")));
  EXPECT_GT(m.signed_area(0), 0);
  EXPECT_GT(m.signed_area(1), 0);
}

TEST(GmshMesh, AnInvertedElementAmongGoodOnesIsNamed) {
  try {
    read_gmsh(write("mixed", square_msh("1 1 2 3\n2 1 4 3\n")));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Gmsh element 2"), std::string::npos) << e.what();
  }
}

TEST(GmshMesh, MissingFileIsNamed) {
  EXPECT_THROW(read_gmsh("/no/such/mesh.msh"), std::runtime_error);
}

TEST(GmshMesh, GeneratedGeometryHasTheNotchInclusionAndRefinement) {
  GeometrySpec g;
  g.lower_left = {-1, -1};
  g.width_m = g.height_m = 2;
  g.element_size_m = 0.2;
  g.lines.push_back({Vec2(-0.3, 0), Vec2(0.3, 0)});
  g.inclusions.push_back({Vec2(0.5, 0.5), 0.2, 1});
  g.refinements.push_back({Vec2(-0.5, -0.1), Vec2(0.5, 0.1), 0.02});
  Mesh m = generate_mesh(g);
  m.validate();

  // The notch is a chain of mesh edges covering its whole length.
  Mesh copy = m;
  const Topology topo(copy);
  double on_notch = 0;
  for (const Facet& f : topo.facets()) {
    const Vec2 &p = m.nodes[f.origin_nodes[0]], &q = m.nodes[f.origin_nodes[1]];
    if (std::abs(p.y()) < 1e-9 && std::abs(q.y()) < 1e-9 && std::abs(p.x()) <= 0.3 + 1e-9 && std::abs(q.x()) <= 0.3 + 1e-9)
      on_notch += (q - p).norm();
  }
  EXPECT_NEAR(on_notch, 0.6, 1e-9);

  // The inclusion: its triangles have material 1 and, together, the disk's area to within the
  // polygonal approximation of the circle: at least 32 edges (Mesh.MeshSizeFromCurvature), so
  // the inscribed polygon has (32/2) sin(2 pi/32) / pi = 99.4 % of the area; 1 % tolerance.
  double inclusion = 0, total = 0, fine = 0, coarse = 0;
  int n_fine = 0, n_coarse = 0;
  for (int t = 0; t < m.triangle_count(); ++t) {
    total += m.signed_area(t);
    if (m.material[t] == 1) inclusion += m.signed_area(t);
    Vec2 c = Vec2::Zero();
    for (int n : m.triangles[t]) c += m.nodes[n] / 3;
    const double h = std::sqrt(2 * m.signed_area(t));
    if (std::abs(c.x()) < 0.4 && std::abs(c.y()) < 0.05) fine += h, ++n_fine;
    if (c.x() < -0.7 && c.y() > 0.7) coarse += h, ++n_coarse;
  }
  EXPECT_NEAR(total, 4.0, 1e-9);
  EXPECT_NEAR(inclusion, M_PI * 0.04, 0.01 * M_PI * 0.04);
  ASSERT_GT(n_fine, 0);
  ASSERT_GT(n_coarse, 0);
  EXPECT_LT(fine / n_fine, 0.04) << "mean element size in the refinement box";
  EXPECT_GT(coarse / n_coarse, 0.1) << "mean element size far away";
}

}  // namespace
}  // namespace hydrofrac::solid
