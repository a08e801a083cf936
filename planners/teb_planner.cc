#include "planners/teb_planner.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include "framework/geometry.h"
#include "planners/initial_path.h"

namespace mpteb {

bool CheckGoal(const PlanRequest& request, const TebConfig& config,
               PlanResult* result) {
  const std::string invalid = ValidateRequest(request);
  if (!invalid.empty()) {
    result->status = PlanStatus::kFailed;
    result->reason = invalid;
    return true;
  }
  const double distance =
      (request.goal.position() - request.start.position()).norm();
  const double yaw = std::abs(NormalizeAngle(request.goal.theta -
                                             request.start.theta));
  if (distance < config.xy_goal_tolerance && yaw < config.yaw_goal_tolerance) {
    result->status = PlanStatus::kGoalReached;
    result->reason = "within the goal tolerances";
    result->trajectory = {{0.0, request.start.x, request.start.y,
                           request.start.theta, 0.0, 0.0}};
    return true;
  }
  for (const Obstacle& o : request.obstacles) {
    if (o.IsDynamic()) continue;
    if (config.footprint.Distance(request.goal.x, request.goal.y,
                                  request.goal.theta, o) <= 0.0) {
      result->status = PlanStatus::kInfeasible;
      result->reason = "the goal is inside an obstacle";
      return true;
    }
  }
  return false;
}

void FinishBandResult(const TimedElasticBand& band, const TebConfig& config,
                      const Obstacles& obstacles, PlanResult* result) {
  result->trajectory = BandTrajectory(band);
  const double clearance = BandCheckClearance(band, config, obstacles);
  if (!(clearance > 0.0)) {
    result->status = PlanStatus::kInfeasible;
    result->reason = "the optimised band collides with an obstacle";
    result->v = 0.0;
    result->omega = 0.0;
    return;
  }
  result->status = PlanStatus::kOk;
  FirstSegmentCommand(band, config, &result->v, &result->omega);
}

TebPlanner::TebPlanner(const TebConfig& config, const EdgeConfig* edge_config)
    : config_(config),
      optimizer_(std::make_unique<TebBandOptimizer>(&config_)),
      rival_(std::make_unique<TebBandOptimizer>(&config_)) {
  optimizer_->SetEdgeConfig(edge_config);
  rival_->SetEdgeConfig(edge_config);
}

void TebPlanner::SetEdgeHook(TebBandOptimizer::EdgeHook hook) {
  optimizer_->SetEdgeHook(hook);
  rival_->SetEdgeHook(std::move(hook));
}

void TebPlanner::Reset() {
  optimizer_->Reset();
  rival_->Reset();
  oscillation_.Clear();
  recovery_calls_left_ = 0;
  recovery_direction_ = 0;
  stall_.Clear();
}

PlanResult TebPlanner::Plan(const PlanRequest& request) {
  const auto start_time = std::chrono::steady_clock::now();
  PlanResult result;
  if (CheckGoal(request, config_, &result)) return result;

  Obstacles obstacles = request.obstacles;
  if (config_.include_dynamic_obstacles) {
    AppendPeopleAsObstacles(request.people, &obstacles);
  }
  // A new band starts from the shortest path around what is in the way
  // (people at their current positions count, as in hteb's classes); a
  // two-point path is the straight line, teb's own start then.
  auto prepare_cold = [&](TebBandOptimizer* optimizer) {
    std::vector<Pose2d> around;
    if (config_.init_around_obstacles && request.global_plan.size() < 2) {
      around = ShortestPathAround(
          obstacles, request.start, request.goal,
          config_.footprint.CircumscribedRadius() + config_.min_obstacle_dist);
    }
    if (around.size() > 2) {
      PlanRequest init = request;
      init.global_plan = std::move(around);
      optimizer->Prepare(init);
    } else {
      optimizer->Prepare(request);
    }
  };
  const bool warm = !optimizer_->WillInitialise(request);
  if (warm) {
    optimizer_->Prepare(request);
  } else {
    prepare_cold(optimizer_.get());
  }
  // A warm band that drives backwards may hold a loop it cannot undo: a
  // cold band competes with it (TebConfig::detour_recovery).
  const bool rival = warm && DetourRecoveryDue(config_, optimizer_->band());
  if (rival) {
    ++detour_rivals_;
    rival_->Reset();
    prepare_cold(rival_.get());
  }
  const int rotation = recovery_calls_left_ > 0 ? recovery_direction_ : 0;
  if (recovery_calls_left_ > 0) --recovery_calls_left_;
  auto optimize = [&](TebBandOptimizer* optimizer) {
    optimizer->SetObstacles(obstacles);
    optimizer->SetViaPoints(request.via_points);
    optimizer->SetStartVelocity(request.start_v, request.start_omega);
    optimizer->SetPreferredRotation(rotation);
    return optimizer->Optimize();
  };
  bool ok = optimize(optimizer_.get());
  if (rival) {
    const bool rival_ok = optimize(rival_.get());
    // As hteb selects: a band the solver finished before one it did not,
    // one that does not collide before one that does, then the cheaper.
    auto rank = [&](const TebBandOptimizer& o, bool solved) {
      const bool collides =
          !(BandCheckClearance(o.band(), config_, obstacles) > 0.0);
      return std::make_tuple(!solved, collides, o.SelectionCost());
    };
    if (rank(*rival_, rival_ok) < rank(*optimizer_, ok)) {
      std::swap(optimizer_, rival_);
      ok = rival_ok;
      ++detour_switches_;
    }
  }

  if (!ok) {
    result.status = PlanStatus::kFailed;
    result.reason = "solver failed: " + optimizer_->last_result().message;
  } else {
    FinishBandResult(optimizer_->band(), config_, obstacles, &result);
  }
  for (const auto& [name, cost] :
       optimizer_->last_result().cost_per_edge_type) {
    result.cost_per_edge_type[name] = cost.cost;
    result.edges_per_type[name] = cost.count;
  }
  result.total_cost = optimizer_->total_cost();

  if (config_.oscillation_recovery) {
    oscillation_.Add(result.v / config_.max_vel_x,
                     result.omega / config_.max_vel_theta);
    result.oscillating =
        oscillation_.Detect(config_.oscillation_v_eps,
                            config_.oscillation_omega_eps);
    if (result.oscillating && recovery_calls_left_ == 0) {
      // Commit to the current turning direction for a while (teb's
      // recovery); counted in calls at the usual 10 Hz.
      recovery_direction_ = result.omega >= 0.0 ? 1 : -1;
      recovery_calls_left_ =
          static_cast<int>(10.0 * config_.oscillation_recovery_min_duration);
      oscillation_.Clear();
    }
  }
  if (stall_.Update(config_, request, result.status)) optimizer_->Reset();
  result.solve_ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - start_time)
                        .count();
  return result;
}

}  // namespace mpteb
