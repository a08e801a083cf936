#ifndef MPTEB_PLANNERS_CROWD_AGENT_PLANNER_H_
#define MPTEB_PLANNERS_CROWD_AGENT_PLANNER_H_

// The crowd baselines of social-navigation benchmarks: the robot driven by
// a pedestrian model.  The model gives the (holonomic) velocity the robot
// should have; a differential-drive robot tracks it within its limits.
//  - `orca` (OrcaPlanner): ORCA, CrowdNav's ORCA robot policy;
//  - `sf` (SocialForcePlanner): the robot as a social-force agent, the same
//    model as the simulator's people (agents/social_force.h).
// Both head for the point of the global plan `lookahead` ahead (the goal
// without a plan) at max_vel_x, braking to stop at the goal, and treat the
// request's people as agents at constant velocity (they do not use the
// predicted futures) and its static obstacles as walls.

#include <string>

#include "Eigen/Core"
#include "agents/orca.h"
#include "planners/crowd_agent_config.h"
#include "planners/planner.h"
#include "planners/teb_config.h"

namespace mpteb {

class CrowdAgentPlanner : public LocalPlanner {
 public:
  // `robot`: limits, footprint (its circumscribed radius is the agent's) and
  // goal tolerance.
  CrowdAgentPlanner(const TebConfig& robot,
                    const AgentTrackingConfig& tracking);

  PlanResult Plan(const PlanRequest& request) override;
  void Reset() override {}

 protected:
  // The velocity the model wants for the robot at `position` moving with
  // `velocity`, given the preferred one; sets `reason` when it holds the
  // robot (a near-zero velocity).
  virtual Eigen::Vector2d ModelVelocity(const PlanRequest& request,
                                        const Eigen::Vector2d& position,
                                        const Eigen::Vector2d& velocity,
                                        const Eigen::Vector2d& preferred,
                                        std::string* reason) = 0;

  const TebConfig& robot() const { return robot_; }
  double radius() const { return radius_; }

 private:
  Eigen::Vector2d LookaheadPoint(const PlanRequest& request) const;

  TebConfig robot_;
  AgentTrackingConfig tracking_;
  double radius_;
};

class OrcaPlanner : public CrowdAgentPlanner {
 public:
  OrcaPlanner(const TebConfig& robot, const OrcaPlannerConfig& config);
  const char* Name() const override { return "orca"; }

 protected:
  Eigen::Vector2d ModelVelocity(const PlanRequest& request,
                                const Eigen::Vector2d& position,
                                const Eigen::Vector2d& velocity,
                                const Eigen::Vector2d& preferred,
                                std::string* reason) override;

 private:
  OrcaPlannerConfig config_;
  std::vector<agents::OrcaAgent> neighbours_;
  agents::OrcaScratch scratch_;
};

class SocialForcePlanner : public CrowdAgentPlanner {
 public:
  SocialForcePlanner(const TebConfig& robot,
                     const SocialForcePlannerConfig& config);
  const char* Name() const override { return "sf"; }

 protected:
  Eigen::Vector2d ModelVelocity(const PlanRequest& request,
                                const Eigen::Vector2d& position,
                                const Eigen::Vector2d& velocity,
                                const Eigen::Vector2d& preferred,
                                std::string* reason) override;

 private:
  SocialForcePlannerConfig config_;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_CROWD_AGENT_PLANNER_H_
