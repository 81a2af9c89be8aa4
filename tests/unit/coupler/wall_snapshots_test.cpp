// Crack snapshots in the result file, read back with the HDF5 library, and the XDMF beside it
// naming every snapshot's datasets.
#include "hydrofrac/coupler/wall_snapshots.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hydrofrac/coupler/run_file.hpp"
#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::coupler {
namespace {

// Two faces of one open interface element: nodes 7 -> 9 on one side, 9 -> 8 on the other.
protocol::WallMesh two_faces(double opening) {
  protocol::WallMesh m;
  m.nodes = {{7, 0.0, 0.5 * opening, 0, 1}, {8, 0.0, -0.5 * opening, 0, -1}, {9, 1.0, 0.0, 0, 0}};
  m.segments = {{7, 9, 3, 0}, {9, 8, 3, 1}};
  return m;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(WallSnapshots, PositionsSegmentsAndLoadsReadBack) {
  const std::string path = testing::scratch_dir("wall_snapshots") + "/run.h5";
  protocol::WallLoads loads;
  loads.segments = {{250.0, 0.0, true}, {125.0, 0.0, false}};
  std::string xdmf_path;
  {
    RunFile file(path, "");
    WallSnapshots snapshots(file.handle(), file.path());
    snapshots.write(0.0, 0, two_faces(0.0), nullptr);
    snapshots.write(0.5, 10, two_faces(0.2), &loads);
    xdmf_path = snapshots.xdmf_path();
    EXPECT_EQ(snapshots.count(), 2u);
  }
  testing::H5Reader h5(path);
  EXPECT_EQ(h5.column("fields/walls/000000/pressure_pa"), (std::vector<double>{0, 0})) << "no loads yet";
  EXPECT_EQ(h5.column("fields/walls/000001/xy"), (std::vector<double>{0, 0.1, 0, -0.1, 1, 0}));
  // Node ids become indices into xy, in the order the nodes came.
  EXPECT_EQ(h5.column("fields/walls/000001/segments"), (std::vector<double>{0, 2, 2, 1}));
  EXPECT_EQ(h5.column("fields/walls/000001/pressure_pa"), (std::vector<double>{250, 125}));
  EXPECT_EQ(h5.column("fields/walls/000001/wetted"), (std::vector<double>{1, 0}));
  EXPECT_EQ(h5.column("fields/walls/000001/element"), (std::vector<double>{3, 3}));

  std::ifstream in(xdmf_path);
  ASSERT_TRUE(in) << xdmf_path;
  std::stringstream text;
  text << in.rdbuf();
  const std::string x = text.str();
  EXPECT_EQ(count(x, "<Grid "), 3u) << "the collection and two snapshots";
  EXPECT_EQ(count(x, "</Grid>"), 3u);
  EXPECT_EQ(count(x, "<Time Value=\"0.5\"/>"), 1u);
  EXPECT_EQ(count(x, "run.h5:/fields/walls/000001/xy"), 1u) << "refers to the file beside it by name";
  EXPECT_EQ(count(x, "<DataItem"), count(x, "</DataItem>"));
}

TEST(WallSnapshots, LoadsOfAnotherTopologyAreNotMatchedToSegments) {
  const std::string path = testing::scratch_dir("wall_snapshots_mismatch") + "/run.h5";
  protocol::WallLoads stale;
  stale.segments = {{250.0, 0.0, true}};  // one segment: loads for an older wall mesh
  {
    RunFile file(path, "");
    WallSnapshots(file.handle(), file.path()).write(1.0, 4, two_faces(0.1), &stale);
  }
  testing::H5Reader h5(path);
  EXPECT_EQ(h5.column("fields/walls/000000/wetted"), (std::vector<double>{0, 0}));
}

}  // namespace
}  // namespace hydrofrac::coupler
