#ifndef MPTEB_PLANNERS_TEB_BAND_OPTIMIZER_H_
#define MPTEB_PLANNERS_TEB_BAND_OPTIMIZER_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "framework/edge_config.h"
#include "framework/obstacles.h"
#include "framework/optimizer.h"
#include "planners/planner.h"
#include "planners/teb_config.h"
#include "planners/timed_elastic_band.h"

namespace mpteb {

// Optimises one band with teb's outer loop: resize, build every edge, solve
// (no_inner_iterations Ceres iterations), clear, raise the penalty weights by
// weight_adapt_factor, repeat no_outer_iterations times.  The planners (teb,
// hteb, mpteb) are built on it.
class TebBandOptimizer {
 public:
  // Adds edges of the caller's own (e.g. the social terms) to the band's
  // graph on every outer iteration; `weight_multiplier` is the current
  // penalty scale (weight_adapt_factor^iteration).
  using EdgeHook =
      std::function<void(TimedElasticBand* band, double weight_multiplier)>;

  explicit TebBandOptimizer(const TebConfig* config);

  TimedElasticBand* mutable_band() { return &band_; }
  const TimedElasticBand& band() const { return band_; }
  // Forgets the band (the next Prepare() initialises a new one).
  void Reset();

  // Inputs of the next Optimize(); the obstacles are copied.
  void SetObstacles(const Obstacles& obstacles);
  const Obstacles& obstacles() const { return obstacles_; }
  void SetViaPoints(const std::vector<Eigen::Vector2d>& via_points) {
    via_points_ = via_points;
  }
  void SetStartVelocity(double v, double omega);
  // Preferred turning direction for oscillation recovery: +1 left, -1
  // right, 0 none.
  void SetPreferredRotation(int direction) { preferred_rotation_ = direction; }
  void SetEdgeConfig(const EdgeConfig* config) { edge_config_ = config; }
  void SetEdgeHook(EdgeHook hook) { edge_hook_ = std::move(hook); }

  // (Re)initialises the band for a new request: warm start from the previous
  // band when the goal moved less than force_reinit_new_goal_dist /
  // _angular, else a straight line (or the global plan).
  void Prepare(const PlanRequest& request);
  // Whether Prepare(request) would start a new band (no band yet, or the
  // goal moved) rather than warm-start the current one.
  bool WillInitialise(const PlanRequest& request) const;

  // Runs the outer loop.  False when the solver failed (the band then holds
  // the last usable values).
  bool Optimize();
  // Runs outer iterations [first, last) of that loop: the penalty weights
  // start at weight_adapt_factor^first, and the band is retimed after the
  // last one (last == no_outer_iterations).  OptimizeIterations(0, k)
  // followed by OptimizeIterations(k, n) gives Optimize()'s band; the
  // homotopy planner screens every class with the first k and finishes only
  // the one it selects.
  bool OptimizeIterations(int first, int last);

  // After Optimize(): the cost of the last solve per edge type.
  const OptimizerResult& last_result() const { return last_result_; }
  double total_cost() const { return last_result_.final_cost; }
  // What bands are compared on: total_cost(), or with
  // selection_alternative_time_cost the total cost with the time-optimal
  // terms' cost replaced by the band's duration (s).
  double SelectionCost() const;

 private:
  void BuildGraph(double weight_multiplier);
  void AddObstacleEdges(double weight_multiplier);
  void AddLegacyObstacleEdges(double weight_multiplier);
  void AddSegmentObstacleEdges(double weight_multiplier);
  void AddObstacleEdge(int pose_index, const Obstacle* obstacle,
                       double weight_multiplier);
  void AddDynamicObstacleEdges(double weight_multiplier);
  void AddKinematicEdges(double weight_multiplier);
  bool Enabled(const char* name) const;
  void BreakSymmetry();

  const TebConfig* config_;
  TimedElasticBand band_;
  Obstacles obstacles_;
  std::vector<Eigen::Vector2d> via_points_;
  double start_v_ = 0.0;
  double start_omega_ = 0.0;
  int preferred_rotation_ = 0;
  const EdgeConfig* edge_config_ = nullptr;
  EdgeHook edge_hook_;
  Optimizer optimizer_;
  OptimizerResult last_result_;
  bool has_goal_ = false;
  // Set by a cold initialisation, for BreakSymmetry() on the next Optimize().
  bool initialised_ = false;
  Pose2d last_goal_;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_TEB_BAND_OPTIMIZER_H_
