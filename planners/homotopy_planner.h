#ifndef MPTEB_PLANNERS_HOMOTOPY_PLANNER_H_
#define MPTEB_PLANNERS_HOMOTOPY_PLANNER_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "framework/edge_config.h"
#include "planners/band_checks.h"
#include "planners/h_signature.h"
#include "planners/planner.h"
#include "planners/task_arena_pool.h"
#include "planners/teb_band_optimizer.h"
#include "planners/teb_config.h"
#include "planners/timed_elastic_band.h"

namespace mpteb {

// One band of a planning cycle of the hteb planner, after optimisation.
struct CandidateBand {
  // Class of the optimised band (winding numbers around the obstacles'
  // charges, see h_signature.h), and of the path it was started from.
  HSignature signature;
  HSignature initial_signature;
  // The visibility-graph path it was started from; empty for the warm band
  // and the straight-line fallback.
  std::vector<Eigen::Vector2d> initial_path;
  std::vector<TrajectoryPoint> trajectory;
  // TebBandOptimizer::SelectionCost() of the last solve (its total cost,
  // unless selection_alternative_time_cost).
  double cost = 0.0;
  // cost times the hysteresis / prefer-initial-plan factor it was compared
  // with (SelectCandidate).
  double selection_cost = 0.0;
  // BandCheckClearance (m), and the caller's band check's (SetBandCheck)
  // when it is smaller; collides when not > 0.
  double clearance = 0.0;
  bool solver_ok = false;
  bool collides = false;
  // Another band of the same class is better (after optimisation two
  // starts can end in one class).
  bool duplicate = false;
  // Started from the band chosen in the previous cycle.
  bool warm_start = false;
  // Same class as the warm band after its solve (the class in use).
  bool current_class = false;
  // Same class as the request's global plan (or, without one, the straight
  // line).
  bool initial_plan_class = false;
  // No class was found; this is teb's straight-line fallback.
  bool fallback = false;
  // Screening left it unfinished (not among the selection_screening_keep
  // best after the screening iterations); not selectable.
  bool screened_out = false;
  bool chosen = false;
  // Which of the planner's band optimisers holds it (internal).
  int optimizer_index = 0;
  // Outer iterations the band got: selection_screening_iterations for a
  // band that was screened and not selected, no_outer_iterations else.
  // cost is the cost after them (screened costs compare with each other,
  // not with finished ones).
  int outer_iterations = 0;
  // Outer iterations its optimiser actually ran, >= outer_iterations: while
  // the last bands are screened an idle thread may continue a screened
  // band (OuterIterations in homotopy_planner.cc), whether or not it is
  // then finished; a failed iteration counts.
  int iterations_run = 0;

  // "chosen", "collides", "duplicate", "solver-failed" or "candidate".
  std::string Status() const;
};

// teb's selectBestTeb on finished candidates: among those that the solver
// finished, that do not collide, are not duplicates and not screened out,
// the lowest of
// cost * selection_cost_hysteresis (the class in use) or
// cost * selection_prefer_initial_plan (the initial plan's class) or cost.
// Sets selection_cost of every candidate and chosen of the winner; returns
// its index, -1 when none qualifies.
int SelectCandidate(const TebConfig& config,
                    std::vector<CandidateBand>* candidates);

// Marks duplicate every candidate whose class another one holds better
// (collision-free before colliding, then cheaper; ties by order).  Screened-
// out candidates take no part (their costs are not comparable).
void MarkDuplicateClasses(std::vector<CandidateBand>* candidates);

// The selection of one cycle, on candidates read out after the same number
// of outer iterations: marks current_class (the class of candidate 0, the
// warm band, when `have_warm`), the duplicates (MarkDuplicateClasses) and
// the winner (SelectCandidate, its index in *chosen, -1 for none); returns
// the indices of the selectable candidates, cheapest selection cost first
// (ties in candidate order).  The screening finishes the first
// selection_screening_keep of them.
std::vector<int> SelectionOrder(const TebConfig& config, bool have_warm,
                                std::vector<CandidateBand>* candidates,
                                int* chosen);

// TEB with homotopy-class planning (teb_local_planner's HomotopyClassPlanner
// without its sampled roadmap): every cycle
//  1. the obstacles (and people, at their current positions) are inflated by
//     footprint.CircumscribedRadius() + min_obstacle_dist and merged where
//     they overlap; the reduced visibility graph of their corners
//     (visibility_graph.h) gives the shortest path of each of up to
//     max_number_classes homotopy classes (FindClassPaths, h_signature.h);
//  2. the band chosen in the previous cycle is warm-started (teb's
//     updateAndPrune) and counts as one of the classes; each other class
//     initialises a new band from its path;
//  3. all bands are optimised in parallel (TBB, one TebBandOptimizer each,
//     `num_threads` at a time, one task per outer iteration, the warm
//     band's first one beside the class search of step 1;
//     TebConfig::num_threads is Ceres' per solve): by default every band
//     gets selection_screening_iterations outer iterations and the
//     selection_screening_keep best the rest (0: every band in full); a
//     detour rival (TebConfig::detour_recovery) and the warm band are
//     always finished;
//  4. bands that collide (BandCheckClearance) or ended in a class another
//     band holds more cheaply are dropped; the cheapest of the rest wins
//     (SelectCandidate: teb's hysteresis and initial-plan preference).
// Without any class (e.g. a walled-in goal) the straight line is optimised
// as teb does, and the result's reason says so; the status then follows its
// collision check (kInfeasible when it collides).
// With enable_homotopy_class_planning false only one class (the shortest)
// is planned, plus the warm band.  teb's oscillation recovery is not done
// here (see TebPlanner).
class HomotopyTebPlanner : public LocalPlanner {
 public:
  explicit HomotopyTebPlanner(const TebConfig& config,
                              const EdgeConfig* edge_config = nullptr,
                              int num_threads = 2);
  ~HomotopyTebPlanner() override;
  HomotopyTebPlanner(const HomotopyTebPlanner&) = delete;
  HomotopyTebPlanner& operator=(const HomotopyTebPlanner&) = delete;

  const char* Name() const override { return "hteb"; }
  PlanResult Plan(const PlanRequest& request) override;
  void Reset() override;

  // Adds the caller's edges to every band's graph on every outer iteration
  // (TebBandOptimizer::SetEdgeHook).  The hook is called concurrently from
  // up to num_threads threads, each time for a different band: it must only
  // touch the band it is given and state that is read-only during Plan()
  // (or synchronise its own writes).
  void SetEdgeHook(TebBandOptimizer::EdgeHook hook);
  // The caller's own collision check of a band (e.g. MP-TEB's of the band's
  // first poses against predicted people, who are not obstacles of the
  // bands): returns a clearance, not > 0 when the band collides.  It joins
  // BandCheckClearance in every candidate's read-out, so a band that fails
  // it loses the selection to the next best one, as a band that collides
  // with an obstacle does (teb_local_planner's isTrajectoryFeasible also
  // tries the next best band).  Called concurrently from the band threads:
  // it must only read state that is fixed during Plan().  When every band
  // fails it, the result follows the cheapest one as kInfeasible with
  // `reason`.
  using BandCheck = std::function<double(const std::vector<TrajectoryPoint>&)>;
  void SetBandCheck(BandCheck check, std::string reason) {
    band_check_ = std::move(check);
    band_check_reason_ = std::move(reason);
  }
  // true (the default): PlanRequest::people are constant-velocity dynamic
  // obstacles in every band and in the class search.  false: they only
  // shape the classes (at their current positions); a caller with its own
  // terms for people (MP-TEB, through the edge hook) sets this.
  void SetPeopleInBands(bool in_bands) { people_in_bands_ = in_bands; }
  // With people not in the bands: horizon > 0 puts each person in the class
  // search where a robot following the global plan at max_vel_x (from its
  // current speed, at acc_lim_x) would come closest to the person's mean
  // prediction within `horizon` s (FindMeetingPoint), instead of at their
  // current position; 0 (the default): current positions.  A class is then
  // a side to pass the person on where the two meet, which is the decision
  // the band has to make; around the current position of someone still
  // metres away it says little (and in a corridor the graph may hold no
  // class at all until they are close).
  void SetPeopleAtMeetingPoints(double horizon) { meeting_horizon_ = horizon; }
  // >= 0: people are inflated by this much in the class search instead of
  // the footprint's radius + min_obstacle_dist (VisibilityGraphOptions::
  // person_inflation); negative (the default): as every obstacle.
  void SetClassPersonInflation(double inflation) {
    class_person_inflation_ = inflation;
  }
  // For tests: called on the searching thread just before the class search
  // whenever the warm band's first iteration has been handed to a second
  // thread (see warm_ran_ahead()), e.g. to give that thread time to start.
  void SetClassSearchHookForTesting(std::function<void()> hook) {
    class_search_hook_ = std::move(hook);
  }
  // How often the stall recovery dropped the warm band (TebConfig::stall_*).
  int stall_resets() const { return stall_.resets(); }
  // How often a new band of the warm band's class competed with it, and how
  // often it was chosen (TebConfig::detour_recovery).
  int detour_rivals() const { return detour_rivals_; }
  int detour_switches() const { return detour_switches_; }
  // For tests: the band that the next cycle warm-starts, nullptr when there
  // is none.
  TimedElasticBand* MutableWarmBandForTesting();

  const TebConfig& config() const { return config_; }
  int num_threads() const { return num_threads_; }
  // The last cycle's bands, in the order they were planned (the warm band
  // first, then new classes shortest path first); empty after a goal check
  // ended the cycle.
  const std::vector<CandidateBand>& candidates() const { return candidates_; }
  // Index into candidates() of the band the result follows, -1 for none.
  int chosen_index() const { return chosen_; }
  // Classes the visibility-graph search found in the last cycle (before
  // the warm band and the max_number_classes cut).
  int classes_found() const { return classes_found_; }
  // Whether the last cycle's warm band ran its first outer iteration on a
  // second thread beside the class search (it does when a TBB worker takes
  // it up before the search ends; else it is queued with the others).
  bool warm_ran_ahead() const { return warm_ran_ahead_; }
  // The band the last result follows (empty when there was none).
  const TimedElasticBand& band() const;

 private:
  // One call of Plan(), as named steps (homotopy_planner.cc).
  class Cycle;

  TebBandOptimizer* Optimizer(int i);
  void AppendPeopleAtMeetingPoints(const PlanRequest& request,
                                   const std::vector<Eigen::Vector2d>& route,
                                   Obstacles* obstacles) const;

  TebConfig config_;
  const EdgeConfig* edge_config_;
  int num_threads_;
  // The threads' arena, null with one thread.
  std::unique_ptr<PooledTaskArena> arena_;
  TebBandOptimizer::EdgeHook edge_hook_;
  BandCheck band_check_;
  std::string band_check_reason_;
  bool people_in_bands_ = true;
  double meeting_horizon_ = 0.0;
  double class_person_inflation_ = -1.0;
  StallDetector stall_;
  int detour_rivals_ = 0;
  int detour_switches_ = 0;
  // One per band; [0] holds the band chosen last cycle when has_current_.
  // Pointers, because each optimiser keeps &config_ and its edges point at
  // its own obstacles.
  std::vector<std::unique_ptr<TebBandOptimizer>> optimizers_;
  bool has_current_ = false;
  std::vector<CandidateBand> candidates_;
  int chosen_ = -1;
  int chosen_optimizer_ = -1;
  int classes_found_ = 0;
  bool warm_ran_ahead_ = false;
  std::function<void()> class_search_hook_;
  TimedElasticBand empty_band_;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_HOMOTOPY_PLANNER_H_
