#ifndef MPTEB_PLANNERS_MPTEB_PLANNER_H_
#define MPTEB_PLANNERS_MPTEB_PLANNER_H_

#include <memory>
#include <vector>

#include "framework/edge_config.h"
#include "planners/give_way.h"
#include "planners/mpteb_config.h"
#include "planners/planner.h"
#include "planners/teb_band_optimizer.h"
#include "planners/teb_config.h"
#include "planners/timed_elastic_band.h"
#include "terms/social_term.h"

namespace mpteb {

// The MP-TEB planner (Canh et al. 2024, eq. 8): a TEB band planner (teb or
// hteb, MptebConfig::base_planner) whose graph also holds the social terms
// its config lists (plug-ins, terms/social_term.h), added to every band on
// every outer iteration (AddSocialTermEdges).  People beyond
// people.range are left out.  When no term keeps the band clear of the
// people (SocialTerm::KeepsClearOfPeople: predicted_human left out or
// switched off), the people are handed to the base planner as
// constant-velocity dynamic obstacles instead (eq. 6 as printed, teb's
// EdgeDynamicObstacle), so an ablation never makes them invisible; when
// one does, the band's first feasibility_check_no_poses poses are checked
// against every used predicted sample before it is commanded.  With
// give_way the band's goal is GiveWay's spot while it gives way (the
// status is then kOk, and the command zero once the spot is reached).  The
// edges each band held after its last solve are in
// PlanResult::edges_per_type.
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
  // The TEB parameters of the bands (MptebConfig::weight_optimaltime as
  // the time weight).
  const TebConfig& teb() const { return teb_; }
  // The last call's scene (its obstacles pointer is null between calls).
  const SocialScene& scene() const { return scene_; }
  // The terms in every band, in order.
  const std::vector<std::unique_ptr<SocialTerm>>& terms() const {
    return terms_;
  }
  // Whether a term keeps the bands clear of the people.
  bool keeps_clear_of_people() const { return keeps_clear_; }

 private:
  // The least distance (m) between the footprint at the trajectory's first
  // feasibility_check_no_poses poses and every predicted sample of
  // `people` at the same times; not > 0 when they collide.
  double PredictedClearance(const std::vector<TrajectoryPoint>& trajectory,
                            const std::vector<PredictedPerson>& people) const;

  TebConfig teb_;
  MptebConfig mpteb_;
  const EdgeConfig* edges_;
  std::vector<std::unique_ptr<SocialTerm>> terms_;
  std::vector<const SocialTerm*> term_list_;
  bool keeps_clear_ = false;
  SocialScene scene_;
  std::unique_ptr<LocalPlanner> base_;
  std::unique_ptr<GiveWay> give_way_;  // null unless give_way.enabled
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_MPTEB_PLANNER_H_
