#include "planners/teb_config.h"

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& yaml) {
  try {
    TebConfig config;
    config.ApplyYaml(YamlMap(YAML::Load(yaml), "teb.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TebConfig, DefaultsAreTebLocalPlannersOwn) {
  const TebConfig c;
  EXPECT_DOUBLE_EQ(c.dt_ref, 0.3);
  EXPECT_DOUBLE_EQ(c.dt_hysteresis, 0.1);
  EXPECT_EQ(c.min_samples, 3);
  EXPECT_EQ(c.max_samples, 500);
  EXPECT_DOUBLE_EQ(c.max_vel_x, 0.4);
  EXPECT_DOUBLE_EQ(c.max_vel_x_backwards, 0.2);
  EXPECT_DOUBLE_EQ(c.max_vel_theta, 0.3);
  EXPECT_DOUBLE_EQ(c.acc_lim_x, 0.5);
  EXPECT_DOUBLE_EQ(c.acc_lim_theta, 0.5);
  EXPECT_DOUBLE_EQ(c.min_obstacle_dist, 0.5);
  EXPECT_DOUBLE_EQ(c.inflation_dist, 0.6);
  EXPECT_EQ(c.obstacle_poses_affected, 25);
  EXPECT_EQ(c.no_inner_iterations, 5);
  EXPECT_EQ(c.no_outer_iterations, 4);
  EXPECT_DOUBLE_EQ(c.weight_kinematics_nh, 1000.0);
  EXPECT_DOUBLE_EQ(c.weight_obstacle, 50.0);
  EXPECT_DOUBLE_EQ(c.weight_adapt_factor, 2.0);
  EXPECT_EQ(c.max_number_classes, 5);
  EXPECT_EQ(c.footprint.type, RobotFootprint::Type::kPoint);
}

TEST(TebConfig, ReadsATebRosParameterFile) {
  TebConfig c;
  c.ApplyYaml(YamlMap(YAML::Load(R"(
TebLocalPlannerROS:
  odom_topic: odom
  max_vel_x: 0.26
  dt_ref: 0.4
  min_samples: 5
  free_goal_vel: true
  footprint_model: {type: circular, radius: 0.17}
  solver: dogleg
)"),
                      "teb.yaml"));
  EXPECT_DOUBLE_EQ(c.max_vel_x, 0.26);
  EXPECT_DOUBLE_EQ(c.dt_ref, 0.4);
  EXPECT_EQ(c.min_samples, 5);
  EXPECT_TRUE(c.free_goal_vel);
  EXPECT_EQ(c.footprint.type, RobotFootprint::Type::kCircular);
  EXPECT_DOUBLE_EQ(c.footprint.radius, 0.17);
  EXPECT_EQ(c.solver, "dogleg");
}

// A file is teb's ROS form or the flat one: a key beside
// TebLocalPlannerROS would be ignored.
TEST(TebConfig, KeysBesideTebLocalPlannerRosAreErrors) {
  EXPECT_EQ(ErrorOf("{max_vel_x: 1, TebLocalPlannerROS: {max_vel_theta: 1}}"),
            "teb.yaml: key 'max_vel_x': a teb key beside TebLocalPlannerROS: "
            "put it under TebLocalPlannerROS or give every teb key at the top "
            "level");
}

TEST(TebConfig, UnknownKeysSuggestTheNearest) {
  EXPECT_EQ(ErrorOf("{max_vel_xx: 1}"),
            "teb.yaml: key 'max_vel_xx': unknown key (did you mean "
            "'max_vel_x'?)");
}

TEST(TebConfig, OutOfRangeValuesNameKeyAndRange) {
  EXPECT_THAT(ErrorOf("{max_vel_x: 0}"),
              HasSubstr("key 'max_vel_x': expected a number in [0.001, 100]"));
  EXPECT_THAT(ErrorOf("{max_vel_x: -0.4}"), HasSubstr("got -0.4"));
  EXPECT_THAT(ErrorOf("{dt_ref: 0}"), HasSubstr("key 'dt_ref'"));
  EXPECT_THAT(ErrorOf("{acc_lim_theta: .nan}"), HasSubstr("finite"));
  EXPECT_THAT(ErrorOf("{max_vel_theta: .inf}"), HasSubstr("finite"));
  EXPECT_THAT(ErrorOf("{min_samples: 1}"), HasSubstr("key 'min_samples'"));
  EXPECT_THAT(ErrorOf("{dt_ref: 0.2, dt_hysteresis: 0.3}"),
              HasSubstr("key 'dt_hysteresis': must be smaller than dt_ref"));
  EXPECT_THAT(ErrorOf("{solver: gauss}"),
              HasSubstr("expected one of {levenberg_marquardt, dogleg}"));
}

TEST(TebConfig, FootprintErrors) {
  EXPECT_THAT(ErrorOf("{footprint_model: {type: polygon, vertices: []}}"),
              HasSubstr("footprint_model.vertices': expected a list of at "
                        "least 3"));
  EXPECT_THAT(ErrorOf("{footprint_model: {type: circular}}"),
              HasSubstr("footprint_model.radius': missing"));
  EXPECT_THAT(ErrorOf("{footprint_model: {type: circular, radius: 0}}"),
              HasSubstr("footprint_model.radius'"));
  EXPECT_THAT(ErrorOf("{footprint_model: {type: hexagon}}"),
              HasSubstr("expected one of {point, circular, two_circles, "
                        "polygon}"));
  EXPECT_THAT(
      ErrorOf("{footprint_model: {type: polygon, vertices: [[0, 0], [1, 0], "
              "[1, .nan]]}}"),
      HasSubstr("footprint_model.vertices[2]'"));
}

}  // namespace
}  // namespace mpteb
