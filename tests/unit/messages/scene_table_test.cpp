// Scene-file errors name the file, the full key and the bad value; a missing key, a wrong
// type and an out-of-range value give three distinct messages.
#include "hydrofrac/messages/scene_table.hpp"

#include <gtest/gtest.h>

namespace hydrofrac::protocol {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

const char* kScene = R"(
[run]
dt_s = "fast"
steps = 0
ratio = 0.5
[solid]
length_m = 2.0
)";

TEST(SceneTable, MissingKeyNamesTheKeyAndTheExpectedType) {
  const auto scene = SceneTable::parse(kScene, "test.toml");
  const std::string msg = error_of([&] { scene.section("run").number("end_time_s", Bounds::positive()); });
  EXPECT_NE(msg.find("'run.end_time_s'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("test.toml"), std::string::npos) << msg;
}

TEST(SceneTable, WrongTypeNamesTheKeyAndTheValue) {
  const auto scene = SceneTable::parse(kScene, "test.toml");
  const std::string msg = error_of([&] { scene.section("run").number("dt_s", Bounds::positive()); });
  EXPECT_NE(msg.find("'run.dt_s'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must be a number"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"fast\""), std::string::npos) << msg;
}

TEST(SceneTable, OutOfRangeNamesTheKeyTheValueAndTheRange) {
  const auto scene = SceneTable::parse(kScene, "test.toml");
  const std::string msg = error_of([&] { scene.section("run").integer("steps", Bounds::at_least(1)); });
  EXPECT_NE(msg.find("'run.steps' = 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  EXPECT_NE(msg.find(">= 1"), std::string::npos) << msg;
}

TEST(SceneTable, TheThreeErrorsAreDistinct) {
  const auto run = SceneTable::parse(kScene, "t").section("run");
  const std::string missing = error_of([&] { run.number("nope"); });
  const std::string type = error_of([&] { run.number("dt_s"); });
  const std::string range = error_of([&] { run.number("ratio", Bounds::between(0.6, 1.0)); });
  EXPECT_NE(missing, type);
  EXPECT_NE(type, range);
  EXPECT_NE(missing, range);
}

TEST(SceneTable, IntegerKeyRejectsAFloat) {
  const auto run = SceneTable::parse(kScene, "t").section("run");
  EXPECT_NE(error_of([&] { run.integer("ratio"); }).find("must be an integer"), std::string::npos);
}

TEST(SceneTable, NanAndInfinityAreOutOfRange) {
  const auto t = SceneTable::parse("a = nan\nb = inf\n", "t");
  EXPECT_NE(error_of([&] { t.number("a"); }).find("out of range"), std::string::npos);
  EXPECT_NE(error_of([&] { t.number("b", Bounds::positive()); }).find("out of range"), std::string::npos);
}

TEST(SceneTable, SyntaxErrorGivesTheLine) {
  const std::string msg = error_of([] { SceneTable::parse("[run]\nx = = 3\n", "bad.toml"); });
  EXPECT_NE(msg.find("bad.toml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
}

TEST(SceneTable, SectionRoundTripsThroughTomlText) {
  const auto solid = SceneTable::parse(kScene, "t").section("solid");
  const auto again = SceneTable::parse(solid.to_toml(), "Configure");
  EXPECT_EQ(again.number("length_m"), 2.0);
}

TEST(SceneTable, DefaultsApplyOnlyWhenTheKeyIsAbsent) {
  const auto run = SceneTable::parse(kScene, "t").section("run");
  EXPECT_EQ(run.number_or("absent", 3.0), 3.0);
  EXPECT_EQ(run.number_or("ratio", 3.0), 0.5);
  EXPECT_FALSE(error_of([&] { run.number_or("dt_s", 1.0); }).empty());
}

}  // namespace
}  // namespace hydrofrac::protocol
