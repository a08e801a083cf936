#include "edges/builtin_edges.h"

#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "edges/edge_acceleration.h"
#include "edges/edge_dynamic_obstacle.h"
#include "edges/edge_human_like.h"
#include "edges/edge_inflated_obstacle.h"
#include "edges/edge_kinematics_car_like.h"
#include "edges/edge_kinematics_diff_drive.h"
#include "edges/edge_obstacle.h"
#include "edges/edge_personal_space.h"
#include "edges/edge_predicted_human.h"
#include "edges/edge_prefer_rot_dir.h"
#include "edges/edge_priority_side.h"
#include "edges/edge_segment_obstacle.h"
#include "edges/edge_shortest_path.h"
#include "edges/edge_time_optimal.h"
#include "edges/edge_velocity.h"
#include "edges/edge_via_point.h"
#include "edges/robot_footprint.h"
#include "framework/obstacles.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

template <typename E, typename... VertexTypes, size_t... I>
std::unique_ptr<EdgeBase> MakeEdge(const std::vector<VertexBase*>& v,
                                   std::index_sequence<I...>) {
  return std::make_unique<E>(static_cast<VertexTypes*>(v[I])...);
}

template <typename... VertexTypes, typename Make, size_t... I>
std::unique_ptr<EdgeBase> CallFactory(const Make& make,
                                      const std::vector<VertexBase*>& v,
                                      std::index_sequence<I...>) {
  return make(static_cast<VertexTypes*>(v[I])...);
}

// Registers edge type E whose constructor takes VertexTypes*... (default
// parameters).
template <typename E, typename... VertexTypes>
void RegisterSimple(EdgeRegistry* registry, const std::string& description) {
  EdgeTypeInfo info;
  info.name = E::kName;
  info.group = E::kGroup;
  info.vertex_types = {VertexTypes::kTypeName...};
  info.description = description;
  info.factory = [](const std::vector<VertexBase*>& v) {
    CHECK_EQ(v.size(), sizeof...(VertexTypes));
    return MakeEdge<E, VertexTypes...>(
        v, std::index_sequence_for<VertexTypes...>());
  };
  registry->Register(std::move(info));
}

// Registers edge type E on VertexTypes*... whose constructor needs more
// arguments: make(VertexTypes*...) supplies them with default parameters.
template <typename E, typename... VertexTypes, typename Make>
void RegisterWithFactory(EdgeRegistry* registry, const std::string& description,
                         Make make) {
  EdgeTypeInfo info;
  info.name = E::kName;
  info.group = E::kGroup;
  info.vertex_types = {VertexTypes::kTypeName...};
  info.description = description;
  info.factory = [make](const std::vector<VertexBase*>& v) {
    CHECK_EQ(v.size(), sizeof...(VertexTypes));
    return CallFactory<VertexTypes...>(
        make, v, std::index_sequence_for<VertexTypes...>());
  };
  registry->Register(std::move(info));
}

// What the obstacle edges' default factories point at; the registry's edges
// may outlive any caller, so these are never destroyed.
const Obstacle& DefaultStaticObstacle() {
  static const Obstacle* const obstacle =
      new Obstacle(Obstacle::Point(1.0, 0.0));
  return *obstacle;
}

// A person 2 m ahead walking towards the robot at 0.5 m/s.
const Obstacle& DefaultDynamicObstacle() {
  static const Obstacle* const obstacle = [] {
    auto* o = new Obstacle(Obstacle::Point(2.0, 0.0));
    o->velocity = Eigen::Vector2d(-0.5, 0.0);
    return o;
  }();
  return *obstacle;
}

const RobotFootprint& DefaultFootprint() {
  static const RobotFootprint* const footprint =
      new RobotFootprint(RobotFootprint::Point());
  return *footprint;
}

}  // namespace

void RegisterBuiltinEdges(EdgeRegistry* registry) {
  CHECK(registry != nullptr);
  RegisterSimple<EdgeTimeOptimal, VertexTimeDiff>(registry,
                                                  "time optimality: e = dT");
  RegisterSimple<EdgeShortestPath, VertexPose, VertexPose>(
      registry, "path length: e = p_{i+1} - p_i (squared: distance^2)");
  RegisterWithFactory<EdgeVelocity, VertexPose, VertexPose, VertexTimeDiff>(
      registry, "linear and angular velocity limits between two poses",
      [](VertexPose* p1, VertexPose* p2, VertexTimeDiff* dt) {
        return std::make_unique<EdgeVelocity>(p1, p2, dt, VelocityLimits());
      });
  RegisterWithFactory<EdgeAcceleration, VertexPose, VertexPose, VertexPose,
                      VertexTimeDiff, VertexTimeDiff>(
      registry, "linear and angular acceleration limits over three poses",
      [](VertexPose* p1, VertexPose* p2, VertexPose* p3, VertexTimeDiff* dt1,
         VertexTimeDiff* dt2) {
        return std::make_unique<EdgeAcceleration>(p1, p2, p3, dt1, dt2,
                                                  AccelerationLimits());
      });
  RegisterWithFactory<EdgeAccelerationStart, VertexPose, VertexPose,
                      VertexTimeDiff>(
      registry, "acceleration limits from the robot's start velocity",
      [](VertexPose* p1, VertexPose* p2, VertexTimeDiff* dt) {
        return std::make_unique<EdgeAccelerationStart>(
            p1, p2, dt, AccelerationLimits(), 0.0, 0.0);
      });
  RegisterWithFactory<EdgeAccelerationGoal, VertexPose, VertexPose,
                      VertexTimeDiff>(
      registry, "acceleration limits into the goal velocity",
      [](VertexPose* p1, VertexPose* p2, VertexTimeDiff* dt) {
        return std::make_unique<EdgeAccelerationGoal>(
            p1, p2, dt, AccelerationLimits(), 0.0, 0.0);
      });
  RegisterSimple<EdgeKinematicsDiffDrive, VertexPose, VertexPose>(
      registry, "diff-drive nonholonomic constraint and forward drive");
  RegisterWithFactory<EdgeKinematicsCarLike, VertexPose, VertexPose>(
      registry, "car-like nonholonomic constraint and minimum turning radius",
      [](VertexPose* p1, VertexPose* p2) {
        return std::make_unique<EdgeKinematicsCarLike>(p1, p2, 1.0);
      });
  RegisterWithFactory<EdgeObstacle, VertexPose>(
      registry, "minimum clearance from a static obstacle",
      [](VertexPose* pose) {
        return std::make_unique<EdgeObstacle>(pose, &DefaultStaticObstacle(),
                                              &DefaultFootprint(),
                                              ObstacleParams());
      });
  RegisterWithFactory<EdgeInflatedObstacle, VertexPose>(
      registry, "minimum clearance plus soft inflation from a static obstacle",
      [](VertexPose* pose) {
        return std::make_unique<EdgeInflatedObstacle>(
            pose, &DefaultStaticObstacle(), &DefaultFootprint(),
            ObstacleParams());
      });
  RegisterWithFactory<EdgeSegmentObstacle, VertexPose, VertexPose>(
      registry, "clearance of the pose interpolated between two band poses",
      [](VertexPose* p1, VertexPose* p2) {
        return std::make_unique<EdgeSegmentObstacle>(
            p1, p2, &DefaultStaticObstacle(), &DefaultFootprint(), 0.5,
            ObstacleParams());
      });
  RegisterWithFactory<EdgeDynamicObstacle, VertexPose>(
      registry, "predicted clearance from a constant-velocity obstacle",
      [](VertexPose* pose) {
        return std::make_unique<EdgeDynamicObstacle>(
            pose, &DefaultDynamicObstacle(), &DefaultFootprint(), 1.0,
            DynamicObstacleParams());
      });
  RegisterWithFactory<EdgeViaPoint, VertexPose>(
      registry, "attraction to a via-point: e = p_i - v", [](VertexPose* pose) {
        return std::make_unique<EdgeViaPoint>(pose, Eigen::Vector2d(1.0, 0.0));
      });
  RegisterWithFactory<EdgePreferRotDir, VertexPose, VertexPose>(
      registry, "penalises turning against the preferred direction",
      [](VertexPose* p1, VertexPose* p2) {
        return std::make_unique<EdgePreferRotDir>(p1, p2, true);
      });
  // The social edges (MP-TEB): the VertexHuman is a predicted position at
  // the pose's time, (0, 0) by default.
  RegisterWithFactory<EdgeHumanLike, VertexPose, VertexHuman>(
      registry,
      "attraction to the robot's own predicted position, dead band "
      "tolerance: e = (1 - tol / max(|d|, tol)) d",
      [](VertexPose* pose, VertexHuman* prediction) {
        return std::make_unique<EdgeHumanLike>(pose, prediction,
                                               HumanLikeParams());
      });
  RegisterWithFactory<EdgePredictedHuman, VertexPose, VertexHuman>(
      registry,
      "clearance from one person's predicted position in one sample, "
      "weighted by the sample's probability",
      [](VertexPose* pose, VertexHuman* human) {
        return std::make_unique<EdgePredictedHuman>(
            pose, human, &DefaultFootprint(), PredictedHumanParams());
      });
  RegisterWithFactory<EdgePrioritySide, VertexPose, VertexHuman>(
      registry,
      "bounded hinge keeping an oncoming person on the traffic side's "
      "passing side (paper eq. 7)",
      [](VertexPose* pose, VertexHuman* person) {
        return std::make_unique<EdgePrioritySide>(pose, person,
                                                  PrioritySideParams());
      });
  RegisterWithFactory<EdgePersonalSpace, VertexPose, VertexHuman>(
      registry, "asymmetric Gaussian personal space around a person",
      [](VertexPose* pose, VertexHuman* person) {
        return std::make_unique<EdgePersonalSpace>(pose, person,
                                                   PersonalSpaceParams());
      });
}

const EdgeRegistry& BuiltinEdgeRegistry() {
  static const EdgeRegistry* const registry = [] {
    auto* r = new EdgeRegistry();
    RegisterBuiltinEdges(r);
    return r;
  }();
  return *registry;
}

}  // namespace mpteb
