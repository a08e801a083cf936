#include "planners/scene.h"

#include "framework/input_error.h"
#include "framework/yaml_util.h"

namespace mpteb {
namespace {

Pose2d ReadPose(const YamlMap& map, const std::string& key) {
  const std::vector<double> v = map.GetDoubles(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector2d ReadPoint(const YamlMap& map, const std::string& key) {
  const std::vector<double> v = map.GetDoubles(key, 2);
  return {v[0], v[1]};
}

Obstacle ReadObstacle(const YamlMap& map) {
  const std::string type =
      map.GetEnum("type", {"point", "circle", "segment", "polygon"});
  Obstacle obstacle;
  if (type == "point") {
    map.CheckKeys({"type", "position", "velocity"});
    const Eigen::Vector2d p = ReadPoint(map, "position");
    obstacle = Obstacle::Point(p.x(), p.y());
  } else if (type == "circle") {
    map.CheckKeys({"type", "position", "radius", "velocity"});
    const Eigen::Vector2d p = ReadPoint(map, "position");
    obstacle = Obstacle::Circle(p.x(), p.y(), map.GetDouble("radius", 1e-3, 1e3));
  } else if (type == "segment") {
    map.CheckKeys({"type", "from", "to", "velocity"});
    const Eigen::Vector2d a = ReadPoint(map, "from");
    const Eigen::Vector2d b = ReadPoint(map, "to");
    obstacle = Obstacle::Segment(a.x(), a.y(), b.x(), b.y());
  } else {
    map.CheckKeys({"type", "vertices", "velocity"});
    std::vector<Eigen::Vector2d> vertices;
    for (const auto& v : map.GetDoubleTuples("vertices", 2)) {
      vertices.emplace_back(v[0], v[1]);
    }
    if (vertices.size() < 3) {
      map.Fail("vertices", "a polygon needs at least 3 vertices, got " +
                               std::to_string(vertices.size()));
    }
    obstacle = Obstacle::Polygon(vertices);
  }
  if (map.Has("velocity")) obstacle.velocity = ReadPoint(map, "velocity");
  return obstacle;
}

}  // namespace

Scene LoadScene(const std::string& path, const TebConfig& base) {
  const YamlMap map(LoadYamlFile(path), path);
  map.CheckKeys({"start", "start_velocity", "goal", "robot", "obstacles",
                 "via_points", "global_plan"});
  Scene scene;
  scene.name = path;
  scene.config = base;
  scene.request.start = ReadPose(map, "start");
  if (map.Has("start_velocity")) {
    const std::vector<double> v = map.GetDoubles("start_velocity", 2);
    scene.request.start_v = v[0];
    scene.request.start_omega = v[1];
  }
  scene.request.goal = ReadPose(map, "goal");
  if (map.Has("robot")) {
    const YamlMap robot = map.GetMap("robot");
    robot.CheckKeys({"max_vel_x", "max_vel_x_backwards", "max_vel_theta",
                     "acc_lim_x", "acc_lim_theta", "min_turning_radius",
                     "footprint_model"});
    scene.config.ApplyYaml(robot);
  }
  if (map.Has("obstacles")) {
    for (const YamlMap& o : map.GetMapSequence("obstacles")) {
      scene.request.obstacles.push_back(ReadObstacle(o));
    }
  }
  if (map.Has("via_points")) {
    for (const auto& v : map.GetDoubleTuples("via_points", 2)) {
      scene.request.via_points.emplace_back(v[0], v[1]);
    }
  }
  if (map.Has("global_plan")) {
    for (const auto& v : map.GetDoubleTuples("global_plan", 3)) {
      scene.request.global_plan.push_back({v[0], v[1], v[2]});
    }
  }
  // The goal must be reachable by the footprint at all.
  for (size_t i = 0; i < scene.request.obstacles.size(); ++i) {
    const Obstacle& o = scene.request.obstacles[i];
    if (o.IsDynamic()) continue;
    const Pose2d& g = scene.request.goal;
    if (scene.config.footprint.Distance(g.x, g.y, g.theta, o) <= 0.0) {
      map.Fail("goal", "the goal lies inside obstacles[" + std::to_string(i) +
                           "] (with the robot's footprint)");
    }
  }
  return scene;
}

Scene StandardScene() {
  Scene scene;
  scene.name = "built-in standard scene";
  scene.request.start = {0.0, 0.0, 0.0};
  scene.request.goal = {10.0, 0.0, 0.0};
  for (const auto& p : std::vector<Eigen::Vector2d>{
           {2.0, 0.2}, {3.5, -0.2}, {5.0, 0.2}, {6.5, -0.2}, {8.0, 0.2}}) {
    scene.request.obstacles.push_back(Obstacle::Point(p.x(), p.y()));
  }
  return scene;
}

}  // namespace mpteb
