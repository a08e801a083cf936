#include "framework/yaml_util.h"

#include <cstdio>
#include <fstream>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

// Runs `body` and returns the InputError message ("" if none was thrown).
template <typename F>
std::string ErrorOf(F body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

YamlMap Map(const std::string& text) {
  return YamlMap(YAML::Load(text), "robot.yaml");
}

TEST(YamlMap, ReadsValuesAndDefaults) {
  const YamlMap map = Map("{v: 0.4, n: 3, on: true, name: teb, xs: [1, 2]}");
  EXPECT_DOUBLE_EQ(map.GetDouble("v", 0.0, 1.0), 0.4);
  EXPECT_DOUBLE_EQ(map.GetDouble("missing", 7.0, 0.0, 10.0), 7.0);
  EXPECT_EQ(map.GetInt("n", 0, 10), 3);
  EXPECT_TRUE(map.GetBool("on"));
  EXPECT_EQ(map.GetEnum("name", {"teb", "dwa"}), "teb");
  EXPECT_EQ(map.GetDoubles("xs", 2), (std::vector<double>{1, 2}));
}

TEST(YamlMap, ErrorsNameFileKeyAndRange) {
  const YamlMap map = Map("{robot: {max_vel_x: -1, speed: .inf, w: abc}}");
  const YamlMap robot = map.GetMap("robot");
  EXPECT_EQ(ErrorOf([&] { robot.GetDouble("max_vel_x", 0.0, 10.0); }),
            "robot.yaml: key 'robot.max_vel_x': expected a number in [0, 10], "
            "got -1");
  EXPECT_THAT(ErrorOf([&] { robot.GetDouble("speed"); }),
              HasSubstr("expected a finite number"));
  EXPECT_THAT(ErrorOf([&] { robot.GetDouble("w"); }),
              HasSubstr("'robot.w': expected a number"));
  EXPECT_EQ(ErrorOf([&] { robot.GetDouble("absent"); }),
            "robot.yaml: key 'robot.absent': missing (required)");
  EXPECT_THAT(ErrorOf([&] { Map("{n: 2.5}").GetInt("n", 0, 5); }),
              HasSubstr("expected a whole number in [0, 5]"));
  EXPECT_THAT(ErrorOf([&] { Map("{n: teb}").GetEnum("n", {"dwa", "mpteb"}); }),
              HasSubstr("expected one of {dwa, mpteb}, got 'teb'"));
  EXPECT_THAT(ErrorOf([&] { Map("{xs: [1, .nan]}").GetDoubles("xs", 2); }),
              HasSubstr("all finite"));
  EXPECT_THAT(ErrorOf([&] { Map("{xs: [1]}").GetDoubles("xs", 2); }),
              HasSubstr("expected a list of 2 numbers, got 1"));
  EXPECT_THAT(ErrorOf([&] { Map("[1, 2]"); }), HasSubstr("expected a map"));
}

TEST(YamlMap, UnknownKeySuggestsNearest) {
  const YamlMap map = Map("{max_vel_xx: 1, totally_unrelated_key: 2}");
  EXPECT_EQ(ErrorOf([&] { map.CheckKeys({"max_vel_x", "max_vel_theta",
                                         "totally_unrelated_key"}); }),
            "robot.yaml: key 'max_vel_xx': unknown key (did you mean "
            "'max_vel_x'?)");
  EXPECT_EQ(ErrorOf([&] { Map("{zzz: 1}").CheckKeys({"max_vel_x"}); }),
            "robot.yaml: key 'zzz': unknown key");
}

TEST(YamlMap, SequencesOfMapsKeepIndexedPaths) {
  const YamlMap map = Map("{people: [{speed: 1.0}, {speed: -2}]}");
  const std::vector<YamlMap> people = map.GetMapSequence("people");
  ASSERT_EQ(people.size(), 2u);
  EXPECT_THAT(ErrorOf([&] { people[1].GetDouble("speed", 0.0, 3.0); }),
              HasSubstr("'people[1].speed'"));
}

TEST(LoadYamlFile, MissingFileAndSyntaxErrors) {
  EXPECT_EQ(ErrorOf([] { LoadYamlFile("/nonexistent/scene.yaml"); }),
            "/nonexistent/scene.yaml: cannot open file");
  const std::string path = ::testing::TempDir() + "/broken.yaml";
  std::ofstream(path) << "a: [1, 2\n";
  EXPECT_THAT(ErrorOf([&] { LoadYamlFile(path); }),
              HasSubstr("broken.yaml: YAML syntax error at line"));
  std::remove(path.c_str());
}

TEST(NearestName, OnlySuggestsPlausibleTypos) {
  EXPECT_EQ(NearestName("velocty", {"velocity", "acceleration"}), "velocity");
  EXPECT_EQ(NearestName("q", {"velocity", "acceleration"}), "");
}

TEST(MergeYaml, MergesMapsAndReplacesTheRest) {
  const YAML::Node base =
      YAML::Load("a: 1\nb: {c: 2, d: [1, 2]}\ne: {f: 3}\n");
  const YAML::Node over = YAML::Load("b: {c: 5, d: [9]}\ng: 7\n");
  const YAML::Node merged = MergeYaml(base, over);
  EXPECT_EQ(merged["a"].as<int>(), 1);
  EXPECT_EQ(merged["b"]["c"].as<int>(), 5);
  ASSERT_EQ(merged["b"]["d"].size(), 1u);
  EXPECT_EQ(merged["b"]["d"][0].as<int>(), 9);
  EXPECT_EQ(merged["e"]["f"].as<int>(), 3);
  EXPECT_EQ(merged["g"].as<int>(), 7);
  // The inputs are untouched.
  EXPECT_EQ(base["b"]["c"].as<int>(), 2);
  EXPECT_FALSE(base["g"]);
  EXPECT_EQ(MergeYaml(base, YAML::Node())["a"].as<int>(), 1);
}

}  // namespace
}  // namespace mpteb
