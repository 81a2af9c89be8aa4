// The result file, read back with the HDF5 library: scene text, history columns in groups,
// rows buffered past a flush, status attributes.
#include "hydrofrac/coupler/run_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::coupler {
namespace {

TEST(RunFile, HistoryAndSceneReadBack) {
  const std::string path = testing::scratch_dir("run_file_history") + "/run.h5";
  {
    RunFile file(path, "[run]\nname = \"x\"\n");
    file.define_columns({"time_s", "solid/residual"});
    for (int i = 0; i < 3000; ++i) {  // more than one buffer block
      const double row[] = {0.5 * i, 1.0 / (1 + i)};
      file.append_row(row);
    }
    file.set_attribute("status", "completed");
    file.set_attribute("wall_s", 1.5);
  }
  testing::H5Reader h5(path);
  EXPECT_EQ(h5.string_dataset("scene"), "[run]\nname = \"x\"\n");
  const auto t = h5.column("history/time_s");
  const auto r = h5.column("history/solid/residual");
  ASSERT_EQ(t.size(), 3000u);
  ASSERT_EQ(r.size(), 3000u);
  EXPECT_EQ(t[2999], 0.5 * 2999);
  EXPECT_EQ(r[10], 1.0 / 11);
  EXPECT_EQ(h5.string_attribute("status"), "completed");
  EXPECT_EQ(h5.number_attribute("wall_s"), 1.5);
}

TEST(RunFile, FlushedRowsAreReadableWhileTheFileIsOpen) {
  const std::string path = testing::scratch_dir("run_file_flush") + "/run.h5";
  RunFile file(path, "x");
  file.define_columns({"step"});
  for (int i = 0; i < 10; ++i) {
    const double row[] = {double(i)};
    file.append_row(row);
  }
  file.flush();
  // HDF5 lets a second handle read a flushed file in the same process only with the same
  // library state; use a copy of the bytes instead, as a crashed writer would leave them.
  const std::string copy = path + ".copy.h5";
  std::filesystem::copy_file(path, copy);
  testing::H5Reader h5(copy);
  EXPECT_EQ(h5.column("history/step").size(), 10u);
  EXPECT_EQ(h5.string_attribute("status"), "running");
}

TEST(RunFile, RowOfTheWrongWidthIsRefused) {
  RunFile file(testing::scratch_dir("run_file_width") + "/run.h5", "x");
  file.define_columns({"a", "b"});
  const double row[] = {1.0};
  EXPECT_THROW(file.append_row(row), std::logic_error);
}

TEST(RunFile, UnwritableFolderIsAClearError) {
  try {
    RunFile file("/proc/hydrofrac/nope.h5", "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/hydrofrac/nope.h5"), std::string::npos);
  }
}

}  // namespace
}  // namespace hydrofrac::coupler
