#include "planners/planner.h"

namespace mpteb {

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
