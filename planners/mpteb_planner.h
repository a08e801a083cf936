#ifndef MPTEB_PLANNERS_MPTEB_PLANNER_H_
#define MPTEB_PLANNERS_MPTEB_PLANNER_H_

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "framework/edge_config.h"
#include "planners/give_way.h"
#include "planners/mpteb_config.h"
#include "planners/planner.h"
#include "planners/teb_band_optimizer.h"
#include "planners/teb_config.h"
#include "planners/timed_elastic_band.h"

namespace mpteb {

// What the social edges of one planning call are built from: the people
// in range with their predictions, the robot's own prediction, and the
// parameters.  Immutable while bands are optimised, so one context serves
// several bands optimised in parallel (hteb).
struct SocialContext {
  const TebConfig* teb = nullptr;
  const MptebConfig* mpteb = nullptr;
  const EdgeConfig* edges = nullptr;  // may be null: everything enabled
  std::vector<PredictedPerson> people;
  // false: the bands get no terms for `people` (the robot's own
  // prediction still counts), e.g. while a band to a give-way spot ignores
  // them; `people` stay for the planner's collision checks.
  bool people_in_edges = true;
  std::optional<PredictedPerson> robot_prediction;
  // With MptebConfig::priority_margin_within_walls: per person (as
  // `people`), the margin the priority side may ask at times
  // k * kPriorityRoomStep (PriorityRoom), the last one beyond; empty: the
  // full priority_margin.
  std::vector<std::vector<double>> priority_room;
};

// Time step (s) of SocialContext::priority_room.
constexpr double kPriorityRoomStep = 0.1;
// The lateral steps (m) PriorityRoom tries; no priority term asks less.
constexpr double kPriorityRoomResolution = 0.05;

// The largest lateral offset d (in kPriorityRoomResolution steps, at most
// `margin`) at which the footprint at person + d * direction (heading
// `heading`) keeps min_obstacle_dist from every static obstacle of
// `obstacles`; 0 when no step does.  `direction` is a unit vector.
double PriorityRoom(const Eigen::Vector2d& person,
                    const Eigen::Vector2d& direction, double heading,
                    double margin, const Obstacles& obstacles,
                    const TebConfig& teb);

// Counts of the social edges added by one AddSocialEdges call.
struct SocialEdgeCounts {
  int human_like = 0;
  int predicted_human = 0;
  int priority_side = 0;
  int personal_space = 0;
};

// Adds the social terms of eq. 8 to a band's graph (the TebBandOptimizer
// edge hook).  For band pose i (not the fixed first and last) at time t_i
// = sum of the dT before it, up to social_horizon:
//  - EdgeHumanLike to the closest point of the robot's own predicted path
//    (its position now, then the mean over its samples at each predicted
//    time), when there is a robot prediction and the pose does not lie
//    beyond the path's end.  The paper's eq. 5 compares positions at equal
//    times; a time-indexed target drags the poses along the path as the
//    band's timing changes between rebuilds (measured: a 1 m bend was not
//    followed within teb's 4 x 5 iterations), so the target is the path
//    itself, which is what "follow the socially acceptable path" asks;
//  - EdgePredictedHuman to each person's position at t_i in each of the
//    first max_samples samples (weights renormalised over those), when the
//    centres are within human_inflation_dist + both radii + 1 m at build
//    time (rebuilt each outer iteration, as teb's obstacle association);
//  - EdgePrioritySide for each person whose mean predicted position is
//    ahead and oncoming at t_i (PriorityApplies), its margin limited to
//    SocialContext::priority_room at t_i when that is given (none under
//    0.05 m);
//  - EdgePersonalSpace for each person within 3 sigma_front of the pose,
//    heading from the person's predicted velocity (towards the robot when
//    they stand).
// Predicted positions enter the graph as VertexHuman; the graph's existing
// VertexHuman vertices are reused so the graph does not grow across
// rebuilds.  `weight_multiplier` (weight_adapt_factor^iteration) scales
// only the clearance hinge, like teb's obstacle weights.  Thread-safe for
// different bands.
SocialEdgeCounts AddSocialEdges(const SocialContext& context,
                                TimedElasticBand* band,
                                double weight_multiplier);

// The MP-TEB planner (Canh et al. 2024, eq. 8): a TEB band planner (teb or
// hteb, MptebConfig::base_planner) whose graph also holds the social
// terms over predicted people.  People beyond people_range are left out.
// When the predicted_human edge is switched off (weight 0 or `edges:`),
// the people are handed to the base planner as constant-velocity dynamic
// obstacles instead (eq. 6 as printed, teb's EdgeDynamicObstacle), so an
// ablation never makes them invisible.  Before a band is commanded its
// first feasibility_check_no_poses poses are checked against the people's
// predicted positions (every sample used).  With MptebConfig::give_way the
// band's goal is GiveWay's spot while it gives way (the status is then kOk,
// and the command zero once the spot is reached).
class MptebPlanner : public LocalPlanner {
 public:
  // num_threads: the hteb base's TBB threads (HomotopyTebPlanner).
  MptebPlanner(const TebConfig& teb, const MptebConfig& mpteb,
               const EdgeConfig* edges = nullptr, int num_threads = 2);
  ~MptebPlanner() override;

  const char* Name() const override { return "mpteb"; }
  PlanResult Plan(const PlanRequest& request) override;
  void Reset() override;

  // The base planner (TebPlanner or HomotopyTebPlanner).
  LocalPlanner* base() { return base_.get(); }
  const SocialContext& context() const { return context_; }
  // The social edges added in the last outer iteration of the last call
  // (of the last band to finish, for hteb).
  SocialEdgeCounts last_counts() const;

 private:
  bool PredictedHumanEnabled() const;
  // The least distance (m) between the footprint at the trajectory's first
  // feasibility_check_no_poses poses and every predicted sample of
  // `people` at the same times; not > 0 when they collide.
  double PredictedClearance(const std::vector<TrajectoryPoint>& trajectory,
                            const std::vector<PredictedPerson>& people) const;

  TebConfig teb_;
  MptebConfig mpteb_;
  const EdgeConfig* edges_;
  SocialContext context_;
  std::unique_ptr<LocalPlanner> base_;
  std::unique_ptr<GiveWay> give_way_;  // null unless MptebConfig::give_way
  struct Counts;
  std::unique_ptr<Counts> counts_;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_MPTEB_PLANNER_H_
