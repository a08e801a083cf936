#ifndef MPTEB_PLANNERS_TEB_PLANNER_H_
#define MPTEB_PLANNERS_TEB_PLANNER_H_

#include <memory>

#include "framework/edge_config.h"
#include "planners/band_checks.h"
#include "planners/planner.h"
#include "planners/teb_band_optimizer.h"
#include "planners/teb_config.h"

namespace mpteb {

// The Timed Elastic Band planner (Rösmann et al. 2012/2017) on the
// framework: one band, warm-started between calls, checked for collisions
// along its whole length before its first segment is commanded.
class TebPlanner : public LocalPlanner {
 public:
  explicit TebPlanner(const TebConfig& config,
                      const EdgeConfig* edge_config = nullptr);

  const char* Name() const override { return "teb"; }
  PlanResult Plan(const PlanRequest& request) override;
  void Reset() override;

  const TebConfig& config() const { return config_; }
  const TimedElasticBand& band() const { return optimizer_->band(); }
  // The band kept between calls (a detour recovery may replace it by
  // another optimiser: set edge hooks with SetEdgeHook, not here).
  TebBandOptimizer* band_optimizer() { return optimizer_.get(); }
  void SetEdgeHook(TebBandOptimizer::EdgeHook hook);
  // How often the stall recovery dropped the band (TebConfig::stall_*).
  int stall_resets() const { return stall_.resets(); }
  // How often a cold band competed with the warm one, and how often it won
  // (TebConfig::detour_recovery).
  int detour_rivals() const { return detour_rivals_; }
  int detour_switches() const { return detour_switches_; }

 private:
  TebConfig config_;
  // The warm band, and the cold rival of a detour recovery.
  std::unique_ptr<TebBandOptimizer> optimizer_;
  std::unique_ptr<TebBandOptimizer> rival_;
  int detour_rivals_ = 0;
  int detour_switches_ = 0;
  OscillationDetector oscillation_;
  int recovery_calls_left_ = 0;
  int recovery_direction_ = 0;
  StallDetector stall_;
};

// Fills everything of a result that comes from a finished band: status by
// the collision check, command, trajectory.  Shared by the TEB planners.
void FinishBandResult(const TimedElasticBand& band, const TebConfig& config,
                      const Obstacles& obstacles, PlanResult* result);

// Goal-reached and goal-in-obstacle checks before planning; true when
// `result` is final.
bool CheckGoal(const PlanRequest& request, const TebConfig& config,
               PlanResult* result);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_TEB_PLANNER_H_
