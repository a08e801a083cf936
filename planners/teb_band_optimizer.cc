#include "planners/teb_band_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edges/edge_acceleration.h"
#include "edges/edge_dynamic_obstacle.h"
#include "edges/edge_inflated_obstacle.h"
#include "edges/edge_kinematics_car_like.h"
#include "edges/edge_kinematics_diff_drive.h"
#include "edges/edge_obstacle.h"
#include "edges/edge_prefer_rot_dir.h"
#include "edges/edge_segment_obstacle.h"
#include "edges/edge_shortest_path.h"
#include "edges/edge_time_optimal.h"
#include "edges/edge_velocity.h"
#include "edges/edge_via_point.h"
#include "framework/geometry.h"
#include "planners/band_checks.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

OptimizerOptions SolverOptions(const TebConfig& config) {
  OptimizerOptions options;
  options.max_iterations = config.no_inner_iterations;
  options.num_threads = config.num_threads;
  options.verbose = config.optimization_verbose;
  // Measured on the standard scene: with Ceres' default radius (1e4, a pure
  // Gauss-Newton step) the first 4-5 steps of every solve were rejected,
  // i.e. teb's whole inner-iteration budget; from 1.0 the first step is
  // taken.
  options.initial_trust_region_radius = 1.0;
  options.strategy = config.solver == "dogleg"
                         ? OptimizerOptions::Strategy::kDogleg
                         : OptimizerOptions::Strategy::kLevenbergMarquardt;
  options.backend = config.solver_backend == "ceres"
                        ? OptimizerOptions::Backend::kCeres
                        : OptimizerOptions::Backend::kSparseLm;
  options.skip_zero_hinges = config.skip_zero_hinges;
  // An hteb cycle interleaves up to max_number_classes bands on each
  // thread, each resized from one outer iteration to the next.
  options.band_cache_size = std::max(1, config.max_number_classes) + 3;
  return options;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

TebBandOptimizer::TebBandOptimizer(const TebConfig* config)
    : config_(config), optimizer_(SolverOptions(*config)) {
  CHECK(config != nullptr);
}

void TebBandOptimizer::Reset() {
  band_.Clear();
  has_goal_ = false;
  last_result_ = OptimizerResult();
}

void TebBandOptimizer::SetObstacles(const Obstacles& obstacles) {
  obstacles_ = obstacles;
}

void TebBandOptimizer::SetStartVelocity(double v, double omega) {
  start_v_ = v;
  start_omega_ = omega;
}

double TebBandOptimizer::SelectionCost() const {
  double cost = total_cost();
  if (!config_->selection_alternative_time_cost) return cost;
  const auto it = last_result_.cost_per_edge_type.find(EdgeTimeOptimal::kName);
  if (it != last_result_.cost_per_edge_type.end()) cost -= it->second.cost;
  return cost + band_.Duration();
}

bool TebBandOptimizer::Enabled(const char* name) const {
  return edge_config_ == nullptr || edge_config_->Enabled(name);
}

bool TebBandOptimizer::WillInitialise(const PlanRequest& request) const {
  const bool goal_moved =
      !has_goal_ ||
      (request.goal.position() - last_goal_.position()).norm() >
          config_->force_reinit_new_goal_dist ||
      std::abs(NormalizeAngle(request.goal.theta - last_goal_.theta)) >
          config_->force_reinit_new_goal_angular;
  return band_.IsEmpty() || goal_moved || band_.NumPoses() < 2;
}

void TebBandOptimizer::Prepare(const PlanRequest& request) {
  *optimizer_.mutable_options() = SolverOptions(*config_);
  band_.graph()->ClearEdges();
  const bool cold = WillInitialise(request);
  if (!cold) {
    band_.UpdateAndPrune(request.start, request.goal, config_->min_samples);
  } else if (request.global_plan.size() >= 2) {
    std::vector<Pose2d> path = request.global_plan;
    path.front() = request.start;
    path.back() = request.goal;
    band_.InitFromPath(path, config_->max_vel_x, config_->min_samples,
                       config_->global_plan_overwrite_orientation);
  } else {
    band_.InitStraight(request.start, request.goal, config_->max_vel_x,
                       config_->min_samples,
                       config_->allow_init_with_backwards_motion);
    initialised_ = true;
  }
  if (cold && config_->init_turn_on_the_spot) {
    band_.TurnOnTheSpotFirst(config_->max_vel_theta);
  }
  has_goal_ = true;
  last_goal_ = request.goal;
}

void TebBandOptimizer::BreakSymmetry() {
  // An obstacle exactly on a freshly initialised band (a point on the
  // straight line, say) gives the obstacle terms no sideways gradient: by
  // symmetry the band would stay on it.  Nudge the poses that sit almost on
  // an obstacle's centre line a little to the left, deterministically, so
  // the solver can pick a side.
  const double nudge = 0.05;
  const int n = band_.NumPoses();
  for (int i = 1; i + 1 < n; ++i) {
    VertexPose* pose = band_.pose(i);
    const Eigen::Vector2d direction =
        band_.pose(i + 1)->position() - band_.pose(i - 1)->position();
    if (direction.norm() < 1e-9) continue;
    const Eigen::Vector2d unit = direction.normalized();
    for (const Obstacle& obstacle : obstacles_) {
      if (obstacle.IsDynamic()) continue;
      const Eigen::Vector2d to_obstacle =
          obstacle.ClosestPoint(pose->position()) - pose->position();
      if (to_obstacle.norm() < config_->min_obstacle_dist &&
          std::abs(Cross(unit, to_obstacle)) < 1e-3) {
        pose->Set(pose->x() - nudge * unit.y(), pose->y() + nudge * unit.x(),
                  pose->theta());
        break;
      }
    }
  }
}

bool TebBandOptimizer::Optimize() {
  return OptimizeIterations(0, config_->no_outer_iterations);
}

bool TebBandOptimizer::OptimizeIterations(int first, int last) {
  CHECK(!band_.IsEmpty());
  CHECK_GE(first, 0);
  CHECK_LE(first, last);
  CHECK_LE(last, config_->no_outer_iterations);
  if (initialised_) {
    if (config_->teb_autosize) {
      band_.AutoResize(config_->dt_ref, config_->dt_hysteresis,
                       config_->min_samples, config_->max_samples);
    }
    BreakSymmetry();
    initialised_ = false;
  }
  double weight_multiplier = std::pow(config_->weight_adapt_factor, first);
  bool ok = true;
  for (int i = first; i < last; ++i) {
    band_.graph()->ClearEdges();
    if (config_->teb_autosize) {
      band_.AutoResize(config_->dt_ref, config_->dt_hysteresis,
                       config_->min_samples, config_->max_samples);
    }
    BuildGraph(weight_multiplier);
    last_result_ = optimizer_.Optimize(band_.graph(), edge_config_);
    if (!last_result_.usable()) {
      ok = false;
      break;
    }
    weight_multiplier *= config_->weight_adapt_factor;
  }
  band_.graph()->ClearEdges();
  if (ok && last == config_->no_outer_iterations && config_->retime_band) {
    RetimeBand(*config_, start_v_, start_omega_, &band_);
  }
  return ok;
}

void TebBandOptimizer::BuildGraph(double weight_multiplier) {
  Graph* graph = band_.graph();
  const TebConfig& c = *config_;
  const int n = band_.NumPoses();

  if (Enabled(EdgeTimeOptimal::kName) && c.weight_optimaltime > 0.0) {
    for (VertexTimeDiff* dt : band_.time_diffs()) {
      graph->AddEdge<EdgeTimeOptimal>(dt)->SetWeight(c.weight_optimaltime);
    }
  }
  if (Enabled(EdgeShortestPath::kName) && c.weight_shortest_path > 0.0) {
    for (int i = 0; i + 1 < n; ++i) {
      graph->AddEdge<EdgeShortestPath>(band_.pose(i), band_.pose(i + 1))
          ->SetWeight(c.weight_shortest_path);
    }
  }
  if (Enabled(EdgeViaPoint::kName) && c.weight_viapoint > 0.0) {
    // Each via point pulls the band pose nearest to it (teb's default,
    // unordered association).
    for (const Eigen::Vector2d& via : via_points_) {
      int index = band_.ClosestPose(via);
      index = std::min(std::max(index, 1), n - 2);
      if (index < 1) continue;
      graph->AddEdge<EdgeViaPoint>(band_.pose(index), via)
          ->SetWeight(c.weight_viapoint);
    }
  }
  AddKinematicEdges(weight_multiplier);
  if (c.legacy_obstacle_association) {
    AddLegacyObstacleEdges(weight_multiplier);
  } else {
    AddObstacleEdges(weight_multiplier);
  }
  if (c.include_dynamic_obstacles) AddDynamicObstacleEdges(weight_multiplier);
  if (edge_hook_) edge_hook_(&band_, weight_multiplier);
}

void TebBandOptimizer::AddKinematicEdges(double weight_multiplier) {
  Graph* graph = band_.graph();
  const TebConfig& c = *config_;
  const int n = band_.NumPoses();

  VelocityLimits velocity;
  velocity.max_vel_x = c.max_vel_x;
  velocity.max_vel_x_backwards = c.max_vel_x_backwards;
  velocity.max_vel_theta = c.max_vel_theta;
  velocity.penalty_epsilon = c.penalty_epsilon;
  velocity.exact_arc_length = c.exact_arc_length;
  if (Enabled(EdgeVelocity::kName)) {
    for (int i = 0; i + 1 < n; ++i) {
      graph
          ->AddEdge<EdgeVelocity>(band_.pose(i), band_.pose(i + 1),
                                  band_.time_diff(i), velocity)
          ->SetWeights({c.weight_max_vel_x * weight_multiplier,
                        c.weight_max_vel_theta * weight_multiplier});
    }
  }

  AccelerationLimits acceleration;
  acceleration.acc_lim_x = c.acc_lim_x;
  acceleration.acc_lim_theta = c.acc_lim_theta;
  acceleration.penalty_epsilon = c.penalty_epsilon;
  const std::vector<double> acc_weights = {
      c.weight_acc_lim_x * weight_multiplier,
      c.weight_acc_lim_theta * weight_multiplier};
  if (n >= 2 && Enabled(EdgeAccelerationStart::kName)) {
    graph
        ->AddEdge<EdgeAccelerationStart>(band_.pose(0), band_.pose(1),
                                         band_.time_diff(0), acceleration,
                                         start_v_, start_omega_)
        ->SetWeights(acc_weights);
  }
  if (Enabled(EdgeAcceleration::kName)) {
    for (int i = 0; i + 2 < n; ++i) {
      graph
          ->AddEdge<EdgeAcceleration>(band_.pose(i), band_.pose(i + 1),
                                      band_.pose(i + 2), band_.time_diff(i),
                                      band_.time_diff(i + 1), acceleration)
          ->SetWeights(acc_weights);
    }
  }
  if (n >= 2 && !c.free_goal_vel && Enabled(EdgeAccelerationGoal::kName)) {
    graph
        ->AddEdge<EdgeAccelerationGoal>(band_.pose(n - 2), band_.pose(n - 1),
                                        band_.time_diff(n - 2), acceleration,
                                        0.0, 0.0)
        ->SetWeights(acc_weights);
  }

  if (c.min_turning_radius > 0.0) {
    if (Enabled(EdgeKinematicsCarLike::kName)) {
      for (int i = 0; i + 1 < n; ++i) {
        graph
            ->AddEdge<EdgeKinematicsCarLike>(band_.pose(i), band_.pose(i + 1),
                                             c.min_turning_radius)
            ->SetWeights({c.weight_kinematics_nh,
                          c.weight_kinematics_turning_radius});
      }
    }
  } else if (Enabled(EdgeKinematicsDiffDrive::kName)) {
    for (int i = 0; i + 1 < n; ++i) {
      graph->AddEdge<EdgeKinematicsDiffDrive>(band_.pose(i), band_.pose(i + 1))
          ->SetWeights(
              {c.weight_kinematics_nh, c.weight_kinematics_forward_drive});
    }
  }

  if (preferred_rotation_ != 0 && Enabled(EdgePreferRotDir::kName)) {
    for (int i = 0; i + 1 < n; ++i) {
      graph
          ->AddEdge<EdgePreferRotDir>(band_.pose(i), band_.pose(i + 1),
                                      preferred_rotation_ > 0)
          ->SetWeight(c.weight_prefer_rotdir);
    }
  }
}

void TebBandOptimizer::AddObstacleEdge(int pose_index,
                                       const Obstacle* obstacle,
                                       double weight_multiplier) {
  const TebConfig& c = *config_;
  ObstacleParams params;
  params.min_obstacle_dist = c.min_obstacle_dist;
  params.inflation_dist = c.inflation_dist;
  params.penalty_epsilon = c.penalty_epsilon;
  VertexPose* pose = band_.pose(pose_index);
  if (c.inflation_dist > c.min_obstacle_dist) {
    if (!Enabled(EdgeInflatedObstacle::kName)) return;
    band_.graph()
        ->AddEdge<EdgeInflatedObstacle>(pose, obstacle, &c.footprint, params)
        ->SetWeights({c.weight_obstacle * weight_multiplier,
                      c.weight_inflation});
  } else {
    if (!Enabled(EdgeObstacle::kName)) return;
    band_.graph()
        ->AddEdge<EdgeObstacle>(pose, obstacle, &c.footprint, params)
        ->SetWeight(c.weight_obstacle * weight_multiplier);
  }
}

void TebBandOptimizer::AddObstacleEdges(double weight_multiplier) {
  // teb's default association: per pose, every obstacle closer than
  // min_obstacle_dist * force_inclusion_factor, plus the closest one on the
  // left and on the right within the cut-off.
  const TebConfig& c = *config_;
  const double inclusion =
      c.min_obstacle_dist * c.obstacle_association_force_inclusion_factor;
  const double cutoff =
      c.min_obstacle_dist * c.obstacle_association_cutoff_factor;
  const int n = band_.NumPoses();
  for (int i = 1; i + 1 < n; ++i) {
    const VertexPose* pose = band_.pose(i);
    const Eigen::Vector2d heading(std::cos(pose->theta()),
                                  std::sin(pose->theta()));
    const Obstacle* left = nullptr;
    const Obstacle* right = nullptr;
    double left_distance = std::numeric_limits<double>::infinity();
    double right_distance = left_distance;
    for (const Obstacle& obstacle : obstacles_) {
      if (obstacle.IsDynamic()) continue;
      const double d = c.footprint.Distance(pose->x(), pose->y(),
                                            pose->theta(), obstacle);
      if (d < inclusion) {
        AddObstacleEdge(i, &obstacle, weight_multiplier);
        continue;
      }
      if (d > cutoff) continue;
      const Eigen::Vector2d to_obstacle =
          obstacle.ClosestPoint(pose->position()) - pose->position();
      if (Cross(heading, to_obstacle) > 0.0) {
        if (d < left_distance) {
          left_distance = d;
          left = &obstacle;
        }
      } else if (d < right_distance) {
        right_distance = d;
        right = &obstacle;
      }
    }
    if (left != nullptr) AddObstacleEdge(i, left, weight_multiplier);
    if (right != nullptr) AddObstacleEdge(i, right, weight_multiplier);
  }
  if (c.segment_obstacle_edges) AddSegmentObstacleEdges(weight_multiplier);
}

void TebBandOptimizer::AddSegmentObstacleEdges(double weight_multiplier) {
  const TebConfig& c = *config_;
  if (!Enabled(EdgeSegmentObstacle::kName)) return;
  ObstacleParams params;
  params.min_obstacle_dist = c.min_obstacle_dist;
  params.inflation_dist = std::max(c.inflation_dist, c.min_obstacle_dist);
  params.penalty_epsilon = c.penalty_epsilon;
  const double inclusion =
      c.min_obstacle_dist * c.obstacle_association_force_inclusion_factor;
  const int n = band_.NumPoses();
  for (int i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d a = band_.pose(i)->position();
    const Eigen::Vector2d b = band_.pose(i + 1)->position();
    const Eigen::Vector2d ab = b - a;
    const double length_squared = ab.squaredNorm();
    if (length_squared < 1e-12) continue;
    for (const Obstacle& obstacle : obstacles_) {
      if (obstacle.IsDynamic()) continue;
      // The segment's point nearest the obstacle, found from the obstacle's
      // point nearest the segment's middle (exact for points and circles).
      const Eigen::Vector2d target = obstacle.ClosestPoint(0.5 * (a + b));
      const double s = (target - a).dot(ab) / length_squared;
      // At the ends the pose edges already see the obstacle.
      if (s <= 0.0 || s >= 1.0) continue;
      const Eigen::Vector2d q = a + s * ab;
      if (obstacle.Distance(q) > inclusion) continue;
      band_.graph()
          ->AddEdge<EdgeSegmentObstacle>(band_.pose(i), band_.pose(i + 1),
                                         &obstacle, &c.footprint, s, params)
          ->SetWeights({c.weight_obstacle * weight_multiplier,
                        c.weight_inflation});
    }
  }
}

void TebBandOptimizer::AddLegacyObstacleEdges(double weight_multiplier) {
  // teb's legacy association: each obstacle acts on the
  // obstacle_poses_affected poses around the band pose closest to it.
  const int n = band_.NumPoses();
  const int half = config_->obstacle_poses_affected / 2;
  for (const Obstacle& obstacle : obstacles_) {
    if (obstacle.IsDynamic()) continue;
    const int closest = band_.ClosestPose(obstacle.Centroid());
    for (int i = std::max(1, closest - half);
         i <= std::min(n - 2, closest + half); ++i) {
      AddObstacleEdge(i, &obstacle, weight_multiplier);
    }
  }
}

void TebBandOptimizer::AddDynamicObstacleEdges(double weight_multiplier) {
  const TebConfig& c = *config_;
  if (!Enabled(EdgeDynamicObstacle::kName)) return;
  DynamicObstacleParams params;
  params.min_obstacle_dist = c.min_obstacle_dist;
  params.dynamic_obstacle_inflation_dist = c.dynamic_obstacle_inflation_dist;
  params.penalty_epsilon = c.penalty_epsilon;
  const int n = band_.NumPoses();
  double time = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    time += band_.time_diff(i - 1)->dt();
    for (const Obstacle& obstacle : obstacles_) {
      if (!obstacle.IsDynamic()) continue;
      band_.graph()
          ->AddEdge<EdgeDynamicObstacle>(band_.pose(i), &obstacle,
                                         &c.footprint, time, params)
          ->SetWeights({c.weight_dynamic_obstacle * weight_multiplier,
                        c.weight_dynamic_obstacle_inflation});
    }
  }
}

}  // namespace mpteb
