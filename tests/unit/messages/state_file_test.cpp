// Restart files (state_file.hpp): exact round trips, atomic replacement, and a clear refusal
// of a file that is truncated, altered, foreign, or lacks an entry.
#include "hydrofrac/messages/state_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include "support/subprocess.hpp"

namespace hydrofrac::protocol {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string written(const std::string& name) {
  const std::string path = testing::scratch_dir("state_file_" + name) + "/a.state";
  StateWriter w;
  w.put("numbers", std::vector<double>{1.0 / 3.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e308});
  w.put_integers("ids", std::vector<int>{3, -1, 7});
  w.put_text("scene", "dx_m = 1e-3\n");
  InterfaceData d;
  WallMesh walls;
  walls.topology_version = 4;
  walls.nodes = {{0, 0.1, 0.2, 0.3, 0.4}, {1, 1.0 / 7.0, 0, 0, 0}};
  walls.segments = {{0, 1, 12, 1}};
  d.wall_mesh = walls;
  w.put_interface("walls", d);
  w.write(path);
  return path;
}

TEST(StateFile, EveryEntryReadsBackBitForBit) {
  const StateReader r(written("round_trip"));
  const std::vector<double> v = r.doubles("numbers");
  const std::vector<double> expected{1.0 / 3.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e308};
  ASSERT_EQ(v.size(), expected.size());
  EXPECT_EQ(std::memcmp(v.data(), expected.data(), sizeof(double) * v.size()), 0);  // -0.0 keeps its sign
  EXPECT_EQ(r.integers("ids"), (std::vector<std::int64_t>{3, -1, 7}));
  EXPECT_EQ(r.text("scene"), "dx_m = 1e-3\n");
  const InterfaceData d = r.interface_data("walls");
  ASSERT_TRUE(d.wall_mesh);
  EXPECT_EQ(d.wall_mesh->topology_version, 4u);
  ASSERT_EQ(d.wall_mesh->nodes.size(), 2u);
  EXPECT_EQ(d.wall_mesh->nodes[1].x, 1.0 / 7.0);
  EXPECT_EQ(d.wall_mesh->segments[0].element, 12u);
}

TEST(StateFile, AnEmptyEntryReadsBackEmpty) {
  // Found by hydrofrac-fuzz-state: reading an empty record passed memcpy a null pointer.
  const std::string path = testing::scratch_dir("state_file_empty") + "/a.state";
  StateWriter w;
  w.put("published", std::vector<double>{});
  w.put_integers("inserted", std::vector<int>{});
  w.put_text("names", "");
  w.write(path);
  const StateReader r(path);
  EXPECT_TRUE(r.doubles("published").empty());
  EXPECT_TRUE(r.integers("inserted").empty());
  EXPECT_EQ(r.text("names"), "");
}

// Every input the fuzzer ever crashed on, with the checksum the harness appends
// (tests/fuzz/state_fuzz.cpp): read or refused with an exception, nothing else (the null
// memcpy shows under the sanitizer preset, `cmake --preset debug-sanitize`).
TEST(StateFile, FuzzerFindingsReadSafely) {
  std::vector<fs::path> inputs;
  for (const auto& e : fs::directory_iterator(std::string(HYDROFRAC_SOURCE_DIR) + "/tests/fuzz/regressions/state"))
    inputs.push_back(e.path());
  ASSERT_FALSE(inputs.empty());
  for (const auto& path : inputs) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::uint64_t sum = state_file_checksum(bytes);
    const std::size_t n = bytes.size();
    bytes.resize(n + 8);
    std::memcpy(bytes.data() + n, &sum, 8);
    try {
      const StateReader r(bytes, path.string());
      for (const char* key : {"ids", "run/columns", "scheme/walls"})
        if (r.has(key)) {
          try {
            (void)r.integers(key);
          } catch (const std::exception&) {
          }
        }
    } catch (const std::exception&) {
    }
  }
}

TEST(StateFile, AMissingOrMistypedEntryIsNamed) {
  const StateReader r(written("missing"));
  EXPECT_NE(error_of([&] { r.doubles("populations"); }).find("no entry 'populations'"), std::string::npos);
  EXPECT_NE(error_of([&] { r.doubles("ids"); }).find("entry 'ids' holds integers, not numbers"), std::string::npos);
  EXPECT_NE(error_of([&] { r.scalar("numbers"); }).find("holds 4 numbers, not one"), std::string::npos);
}

TEST(StateFile, ATruncatedOrAlteredFileIsRefusedWithItsPath) {
  const std::string path = written("damaged");
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  const std::string truncated = error_of([&] { StateReader r(path); });
  EXPECT_NE(truncated.find(path), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("checksum"), std::string::npos) << truncated;

  std::string altered = bytes;
  altered[altered.size() / 2] ^= 0x10;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(altered.data(), static_cast<std::streamsize>(altered.size()));
  EXPECT_NE(error_of([&] { StateReader r(path); }).find("checksum"), std::string::npos);

  std::ofstream(path, std::ios::trunc) << "[run]\nend_time_s = 1\n";
  EXPECT_NE(error_of([&] { StateReader r(path); }).find("does not start with \"HFRS\""), std::string::npos);
  EXPECT_NE(error_of([&] { StateReader r(path + ".absent"); }).find("cannot open"), std::string::npos);
}

TEST(StateFile, WritingReplacesTheFileWholeAndLeavesNoTemporary) {
  const std::string path = written("replace");
  StateWriter w;
  w.put("numbers", 2.0);
  w.write(path);
  EXPECT_EQ(StateReader(path).scalar("numbers"), 2.0);
  EXPECT_FALSE(StateReader(path).has("scene"));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  // A folder that does not exist yet (a participant on another machine) is created.
  const std::string nested = fs::path(path).parent_path().string() + "/run.restart/solid.40.state";
  w.write(nested);
  EXPECT_EQ(StateReader(nested).scalar("numbers"), 2.0);
  EXPECT_EQ(fs::status(nested).permissions() & (fs::perms::group_all | fs::perms::others_all), fs::perms::none)
      << "a restart file is readable by its owner only";
}

}  // namespace
}  // namespace hydrofrac::protocol
