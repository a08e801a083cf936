#include "planners/mpteb_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "glog/logging.h"
#include "planners/band_checks.h"
#include "planners/evasion.h"
#include "planners/homotopy_planner.h"
#include "planners/stop_reason.h"
#include "planners/teb_planner.h"

namespace mpteb {
namespace {

constexpr char kCollidesWithPrediction[] =
    "the band's first poses collide with a predicted person";

}  // namespace

MptebPlanner::MptebPlanner(const TebConfig& teb, const MptebConfig& mpteb,
                           const EdgeConfig* edges, int num_threads)
    : teb_(teb), mpteb_(mpteb), edges_(edges) {
  // MP-TEB's own time weight (MptebConfig::weight_optimaltime).
  teb_.weight_optimaltime = mpteb_.weight_optimaltime;
  terms_ = mpteb_.BuildTerms(edges_);
  for (const auto& term : terms_) {
    term_list_.push_back(term.get());
    keeps_clear_ = keeps_clear_ || term->KeepsClearOfPeople();
  }
  scene_.robot.footprint = &teb_.footprint;
  scene_.robot.penalty_epsilon = teb_.penalty_epsilon;
  scene_.robot.min_obstacle_dist = teb_.min_obstacle_dist;
  scene_.samples_per_person = mpteb_.people.samples_per_person;
  scene_.delta_mp = mpteb_.delta_mp;
  scene_.horizon = mpteb_.people.horizon;
  scene_.traffic_side = mpteb_.Side();
  // Called for every outer iteration of every band, concurrently for
  // different bands (hteb): the scene and the terms are read only.
  TebBandOptimizer::EdgeHook hook = [this](TimedElasticBand* band,
                                           double multiplier) {
    AddSocialTermEdges(scene_, term_list_, band->graph(), band->poses(),
                       band->time_diffs(), multiplier);
  };
  if (mpteb_.base_planner == "hteb") {
    auto homotopy = std::make_unique<HomotopyTebPlanner>(teb_, edges_,
                                                         num_threads);
    homotopy->SetEdgeHook(hook);
    const MptebConfig::ClassSearch& search = mpteb_.class_search;
    homotopy->SetClassPersonInflation(search.person_inflation.enabled
                                          ? search.person_inflation.distance
                                          : -1.0);
    homotopy->SetPeopleInBands(!keeps_clear_);
    homotopy->SetPeopleAtMeetingPoints(
        search.meeting_points.enabled ? search.meeting_points.horizon : 0.0);
    if (mpteb_.selection.clear_of_predictions && keeps_clear_) {
      homotopy->SetBandCheck(
          [this](const std::vector<TrajectoryPoint>& trajectory) {
            return PredictedClearance(trajectory, scene_.people);
          },
          kCollidesWithPrediction);
    }
    base_ = std::move(homotopy);
  } else {
    auto single = std::make_unique<TebPlanner>(teb_, edges_);
    single->SetEdgeHook(hook);
    base_ = std::move(single);
  }
  if (mpteb_.give_way.enabled) {
    const MptebConfig::GiveWay& g = mpteb_.give_way;
    GiveWayParams params;
    params.side = mpteb_.Side();
    params.range = g.range;
    params.width = g.fixed_width.enabled ? g.fixed_width.width : -1.0;
    params.advance = g.advance;
    params.oncoming_angle_deg = g.oncoming_angle_deg;
    params.robot_radius = teb_.footprint.CircumscribedRadius();
    params.wall_clearance = teb_.min_obstacle_dist;
    params.min_human_dist = g.passing_distance;
    give_way_ = std::make_unique<GiveWay>(params);
  }
}

MptebPlanner::~MptebPlanner() = default;

void MptebPlanner::Reset() {
  base_->Reset();
  if (give_way_) give_way_->Reset();
}

double MptebPlanner::PredictedClearance(
    const std::vector<TrajectoryPoint>& trajectory,
    const std::vector<PredictedPerson>& people) const {
  const int poses = std::min<int>(std::max(teb_.feasibility_check_no_poses, 2),
                                  trajectory.size());
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < poses; ++i) {
    const TrajectoryPoint& t = trajectory[i];
    for (const PredictedPerson& p : people) {
      for (int k = 0; k < scene_.SamplesOf(p); ++k) {
        const Eigen::Vector2d q = p.PositionAt(t.t, k);
        clearance = std::min(
            clearance,
            teb_.footprint.Distance(t.x, t.y, t.theta,
                                    Obstacle::Circle(q.x(), q.y(), p.radius)));
      }
    }
  }
  return clearance;
}

PlanResult MptebPlanner::Plan(const PlanRequest& request) {
  const auto start_time = std::chrono::steady_clock::now();
  PlanResult result;
  const std::string invalid = ValidateRequest(request);
  if (!invalid.empty()) {
    result.status = PlanStatus::kFailed;
    result.reason = invalid;
    return result;
  }
  scene_.people.clear();
  for (const PredictedPerson& p : request.people) {
    if ((p.position - request.start.position()).norm() <= mpteb_.people.range) {
      scene_.people.push_back(p);
    }
  }
  scene_.robot_prediction = request.robot_prediction;
  scene_.obstacles = &request.obstacles;
  scene_.people_in_edges = true;
  for (const auto& term : terms_) term->Prepare(scene_);

  PlanRequest inner = request;
  inner.robot_prediction.reset();
  // The teb base would turn people into constant-velocity obstacle edges:
  // it gets them only when no term keeps clear of them.  The hteb base uses
  // them for its classes either way (SetPeopleInBands).
  inner.people = scene_.people;
  if (mpteb_.base_planner != "hteb" && keeps_clear_) inner.people.clear();
  std::optional<Pose2d> spot;
  if (give_way_) {
    const std::optional<int> before = give_way_->person();
    spot = give_way_->Update(request);
    // A new goal: the bands warm-started toward the old one would be
    // dragged across the passage.
    if (give_way_->person() != before) base_->Reset();
    if (spot) {
      inner.goal = *spot;
      inner.global_plan = {request.start, *spot};
      if (mpteb_.give_way.band_ignores_people) {
        // The band does not see them; the collision checks still do.
        scene_.people_in_edges = false;
        inner.people.clear();
      }
    }
  }
  if (give_way_ && !spot) {
    const std::vector<Eigen::Vector2d> via = give_way_->Via(request);
    inner.via_points.insert(inner.via_points.end(), via.begin(), via.end());
  }
  result = base_->Plan(inner);
  scene_.obstacles = nullptr;
  if (spot && result.status == PlanStatus::kGoalReached) {
    result.status = PlanStatus::kOk;
    result.v = 0.0;
    result.omega = 0.0;
  }
  if (spot && result.status == PlanStatus::kOk) {
    result.reason =
        "giving way to person " + std::to_string(*give_way_->person());
  }

  // The base planner did not see the people: check the start of the band
  // against every predicted sample.
  if (result.status == PlanStatus::kOk && keeps_clear_) {
    if (!(PredictedClearance(result.trajectory, scene_.people) > 0.0)) {
      result.status = PlanStatus::kInfeasible;
      result.reason = kCollidesWithPrediction;
      result.v = 0.0;
      result.omega = 0.0;
    }
  }
  if (mpteb_.evasion.enabled && (result.status == PlanStatus::kInfeasible ||
                                 (result.status == PlanStatus::kOk &&
                                  std::abs(result.v) <= kForwardSpeed))) {
    EvasionParams params;
    params.horizon = mpteb_.evasion.horizon;
    params.margin = mpteb_.evasion.margin;
    const Evasion e = Evade(request, teb_, params);
    if (e.evade) {
      char reason[96];
      std::snprintf(reason, sizeof(reason),
                    "evading person %d: %.2f m clear instead of %.2f standing",
                    e.person_id, e.clearance, e.standing_clearance);
      result.status = PlanStatus::kOk;
      result.reason = reason;
      result.v = e.v;
      result.omega = e.omega;
      result.trajectory = e.rollout;
    }
  }
  result.solve_ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - start_time)
                        .count();
  return result;
}

}  // namespace mpteb
