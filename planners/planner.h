#ifndef MPTEB_PLANNERS_PLANNER_H_
#define MPTEB_PLANNERS_PLANNER_H_

// The interface every local planner (dwa, teb, hteb, mpteb) implements.  It
// knows nothing of where its inputs come from (a simulator or a robot).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "framework/obstacles.h"
#include "framework/predicted_person.h"

namespace mpteb {

struct Pose2d {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  Eigen::Vector2d position() const { return {x, y}; }
};

struct PlanRequest {
  Pose2d start;
  // The robot's current velocity (v m/s, omega rad/s).
  double start_v = 0.0;
  double start_omega = 0.0;
  Pose2d goal;
  // Optional global plan from start to goal (with or without meaningful
  // orientations); empty: straight-line initialisation.
  std::vector<Pose2d> global_plan;
  // Static obstacles, and dynamic ones (non-zero velocity, constant-velocity
  // model).
  Obstacles obstacles;
  std::vector<Eigen::Vector2d> via_points;
  // People with their predictions.  Planners without social terms treat
  // them as dynamic circular obstacles at constant velocity.
  std::vector<PredictedPerson> people;
  // The predicted future of the robot itself when the predictor was given
  // the robot as one more agent (the paper's eq. 5); same conventions.
  std::optional<PredictedPerson> robot_prediction;
};

// `request.people` as constant-velocity circular obstacles (Obstacle::id =
// person id), appended to `obstacles`.
void AppendPeopleAsObstacles(const std::vector<PredictedPerson>& people,
                             Obstacles* obstacles);

enum class PlanStatus {
  kOk,           // a collision-free band; the command follows it
  kGoalReached,  // within the goal tolerances; the command is zero
  kInfeasible,   // no collision-free band was found; the command is zero
  kFailed,       // bad request or solver failure; the command is zero
};

const char* ToString(PlanStatus status);

// One sample of a planned trajectory.
struct TrajectoryPoint {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double v = 0.0;
  double omega = 0.0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kFailed;
  std::string reason;
  // The command: always finite and within the planner's limits.
  double v = 0.0;
  double omega = 0.0;
  std::vector<TrajectoryPoint> trajectory;
  // Edge type -> cost after the last solve (optimisation planners).
  std::map<std::string, double> cost_per_edge_type;
  std::map<std::string, int> edges_per_type;
  double total_cost = 0.0;
  double solve_ms = 0.0;
  bool oscillating = false;
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  virtual const char* Name() const = 0;
  virtual PlanResult Plan(const PlanRequest& request) = 0;
  // Forgets warm-start state (a new episode).
  virtual void Reset() = 0;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_PLANNER_H_
