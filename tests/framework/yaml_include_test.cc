#include "framework/yaml_include.h"

#include <filesystem>
#include <fstream>
#include <string>

#include "framework/input_error.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

// A scratch folder with the given files.
fs::path Folder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "presets");
  return dir;
}

void Write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(YamlInclude, MergesTheIncludedFilesInOrderThenTheOwnKeys) {
  const fs::path dir = Folder("yaml_include_merge");
  Write(dir / "robot.yaml", "max_vel_x: 1.0\nmpteb: {delta_mp: 3}\n");
  Write(dir / "presets" / "p.yaml",
        "include: ../robot.yaml\nmpteb: {delta_mp: 2, traffic_side: left}\n");
  Write(
      dir / "run.yaml",
      "include: [robot.yaml, presets/p.yaml]\nmpteb: {traffic_side: right}\n");
  const YAML::Node node = LoadYamlFileWithIncludes((dir / "run.yaml").string());
  EXPECT_FALSE(node["include"]);
  EXPECT_DOUBLE_EQ(node["max_vel_x"].as<double>(), 1.0);
  EXPECT_DOUBLE_EQ(node["mpteb"]["delta_mp"].as<double>(), 2.0);
  EXPECT_EQ(node["mpteb"]["traffic_side"].as<std::string>(), "right");
  // An inline map, relative to a given folder.
  const YAML::Node inline_map = ResolveYamlIncludes(
      YAML::Load("{include: presets/p.yaml, max_vel_x: 0.5}"), dir.string(),
      "e.yaml");
  EXPECT_DOUBLE_EQ(inline_map["max_vel_x"].as<double>(), 0.5);
  EXPECT_DOUBLE_EQ(inline_map["mpteb"]["delta_mp"].as<double>(), 2.0);
  // Nothing to include: the node as it is.
  EXPECT_EQ(
      ResolveYamlIncludes(YAML::Load("{a: 1}"), "", "e.yaml")["a"].as<int>(),
      1);
}

TEST(YamlInclude, ErrorsNameTheFileAndTheKey) {
  const fs::path dir = Folder("yaml_include_errors");
  Write(dir / "loop.yaml", "include: loop.yaml\n");
  Write(dir / "missing.yaml", "include: [nowhere.yaml]\n");
  Write(dir / "bad.yaml", "include: {a: 1}\n");
  auto message = [&](const std::string& file) {
    try {
      LoadYamlFileWithIncludes((dir / file).string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("loop.yaml").find("includes itself"), std::string::npos);
  const std::string missing = message("missing.yaml");
  EXPECT_NE(missing.find("missing.yaml: key 'include': no file"),
            std::string::npos)
      << missing;
  EXPECT_NE(message("bad.yaml").find("expected a file name"),
            std::string::npos);
  // Found by tests/fuzz/fuzz_params.cc: a name too long for the file
  // system made std::filesystem::is_regular_file throw.
  Write(dir / "long.yaml", "include: [" + std::string(5000, 'x') + "]\n");
  const std::string long_name = message("long.yaml");
  EXPECT_NE(long_name.find("long.yaml: key 'include': no file"),
            std::string::npos)
      << long_name.substr(0, 200);
}

}  // namespace
}  // namespace mpteb
