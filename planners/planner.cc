#include "planners/planner.h"

namespace mpteb {

void AppendPeopleAsObstacles(const std::vector<PredictedPerson>& people,
                             Obstacles* obstacles) {
  for (const PredictedPerson& p : people) {
    Obstacle o = Obstacle::Circle(p.position.x(), p.position.y(), p.radius);
    o.velocity = p.velocity;
    o.id = p.id;
    obstacles->push_back(o);
  }
}

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kGoalReached:
      return "goal_reached";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace mpteb
