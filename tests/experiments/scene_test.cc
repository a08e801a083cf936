#include "planners/scene.h"

#include <filesystem>
#include <fstream>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "planners/teb_planner.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

std::string WriteScene(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string LoadError(const std::string& name, const std::string& text) {
  const std::string path = WriteScene(name, text);
  try {
    LoadScene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, ShippedScenesLoadAndPlan) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(MPTEB_SOURCE_DIR) + "/experiments/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const Scene scene = LoadScene(entry.path().string());
    TebPlanner planner(scene.config);
    const PlanResult result = planner.Plan(scene.request);
    EXPECT_EQ(result.status, PlanStatus::kOk)
        << entry.path() << ": " << result.reason;
  }
  EXPECT_GE(count, 4);
}

TEST(Scene, ReadsEveryKey) {
  const std::string path = WriteScene("full.yaml", R"(
start: [0, 0, 0.1]
start_velocity: [0.2, 0.05]
goal: [5, 1, 0]
robot: {max_vel_x: 0.7, footprint_model: {type: circular, radius: 0.25}}
obstacles:
  - {type: point, position: [1, 1]}
  - {type: circle, position: [2, -1], radius: 0.4}
  - {type: segment, from: [3, 2], to: [3, 3]}
  - {type: polygon, vertices: [[4, -2], [5, -2], [4.5, -1.5]]}
  - {type: point, position: [0, 5], velocity: [0.1, -0.3]}
via_points: [[2.5, 0.5]]
global_plan: [[0, 0, 0], [2.5, 0.5, 0], [5, 1, 0]]
)");
  const Scene scene = LoadScene(path);
  EXPECT_DOUBLE_EQ(scene.request.start.theta, 0.1);
  EXPECT_DOUBLE_EQ(scene.request.start_v, 0.2);
  EXPECT_DOUBLE_EQ(scene.config.max_vel_x, 0.7);
  EXPECT_DOUBLE_EQ(scene.config.footprint.radius, 0.25);
  ASSERT_EQ(scene.request.obstacles.size(), 5u);
  EXPECT_EQ(scene.request.obstacles[3].type, Obstacle::Type::kPolygon);
  EXPECT_TRUE(scene.request.obstacles[4].IsDynamic());
  EXPECT_EQ(scene.request.via_points.size(), 1u);
  EXPECT_EQ(scene.request.global_plan.size(), 3u);
}

TEST(Scene, BadInputNamesFileAndKey) {
  EXPECT_THAT(LoadError("inside.yaml",
                        "{start: [0, 0, 0], goal: [5, 0, 0], obstacles: "
                        "[{type: circle, position: [5, 0], radius: 1}]}"),
              HasSubstr("inside.yaml: key 'goal': the goal lies inside "
                        "obstacles[0]"));
  EXPECT_THAT(LoadError("zero.yaml",
                        "{start: [0, 0, 0], goal: [5, 0, 0], robot: "
                        "{max_vel_x: 0}}"),
              HasSubstr("zero.yaml: key 'robot.max_vel_x': expected a number "
                        "in [0.001, 100], got 0"));
  EXPECT_THAT(LoadError("negative.yaml",
                        "{start: [0, 0, 0], goal: [5, 0, 0], robot: "
                        "{acc_lim_x: -1}}"),
              HasSubstr("key 'robot.acc_lim_x'"));
  EXPECT_THAT(LoadError("empty_footprint.yaml",
                        "{start: [0, 0, 0], goal: [5, 0, 0], robot: "
                        "{footprint_model: {type: polygon, vertices: []}}}"),
              HasSubstr("key 'robot.footprint_model.vertices'"));
  EXPECT_THAT(LoadError("nan.yaml", "{start: [0, .nan, 0], goal: [5, 0, 0]}"),
              HasSubstr("key 'start': expected a list of 3 numbers (all "
                        "finite)"));
  EXPECT_THAT(LoadError("inf.yaml",
                        "{start: [0, 0, 0], goal: [5, 0, 0], obstacles: "
                        "[{type: point, position: [.inf, 0]}]}"),
              HasSubstr("key 'obstacles[0].position'"));
  EXPECT_THAT(LoadError("typo.yaml", "{start: [0, 0, 0], gaol: [5, 0, 0]}"),
              HasSubstr("key 'gaol': unknown key (did you mean 'goal'?)"));
  EXPECT_THAT(LoadError("missing.yaml", "{start: [0, 0, 0]}"),
              HasSubstr("key 'goal': missing"));
  EXPECT_THAT(LoadError("shape.yaml",
                        "{start: [0, 0, 0], goal: [5, 0, 0], obstacles: "
                        "[{type: polygon, vertices: [[0, 1], [1, 1]]}]}"),
              HasSubstr("needs at least 3 vertices"));
}

}  // namespace
}  // namespace mpteb
