#include "planners/mpteb_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <typeinfo>

#include "edges/edge_human_like.h"
#include "edges/edge_personal_space.h"
#include "edges/edge_predicted_human.h"
#include "edges/edge_priority_side.h"
#include "glog/logging.h"
#include "planners/band_checks.h"
#include "planners/homotopy_planner.h"
#include "planners/polyline.h"
#include "planners/teb_planner.h"
#include "vertices/vertex_human.h"

namespace mpteb {
namespace {

constexpr char kCollidesWithPrediction[] =
    "the band's first poses collide with a predicted person";

bool Enabled(const SocialContext& c, const char* name, double weight) {
  return weight > 0.0 && c.mpteb->delta_mp > 0.0 &&
         (c.edges == nullptr || c.edges->Enabled(name));
}

// Hands out the graph's VertexHuman vertices in turn, adding new ones only
// when the pool is used up.
class HumanPool {
 public:
  explicit HumanPool(Graph* graph) : graph_(graph) {
    // By exact type (VertexHuman is final): a typeid comparison, not a
    // dynamic_cast per vertex of the graph (~1% of an MP-TEB cycle).
    for (const auto& v : graph->vertices()) {
      if (typeid(*v) == typeid(VertexHuman)) {
        free_.push_back(static_cast<VertexHuman*>(v.get()));
      }
    }
  }
  VertexHuman* Get(const Eigen::Vector2d& p, int id, double time,
                   int sample = 0) {
    if (next_ < free_.size()) {
      VertexHuman* h = free_[next_++];
      h->Set(p.x(), p.y(), id, time, sample);
      return h;
    }
    return graph_->AddVertex<VertexHuman>(p.x(), p.y(), id, time, sample);
  }

 private:
  Graph* graph_;
  std::vector<VertexHuman*> free_;
  size_t next_ = 0;
};

Eigen::Vector2d MeanVelocity(const PredictedPerson& p, double t, int count) {
  constexpr double kDt = 0.05;
  const double t0 = std::max(t - kDt, 0.0);
  return (p.MeanPositionAt(t0 + 2.0 * kDt, count) -
          p.MeanPositionAt(t0, count)) /
         (2.0 * kDt);
}

int SamplesUsed(const PredictedPerson& p, const MptebConfig& c) {
  return std::min(std::max(p.NumSamples(), 1), c.max_samples);
}

// The robot's predicted path as a polyline: its position now, then the
// mean of its samples at every predicted time.
std::vector<Eigen::Vector2d> PredictedPath(const PredictedPerson& r,
                                           int samples) {
  std::vector<Eigen::Vector2d> path = {r.position};
  for (double t : r.times) path.push_back(r.MeanPositionAt(t, samples));
  if (r.times.empty()) path.push_back(r.position + r.velocity * 5.0);
  return path;
}

}  // namespace

double PriorityRoom(const Eigen::Vector2d& person,
                    const Eigen::Vector2d& direction, double heading,
                    double margin, const Obstacles& obstacles,
                    const TebConfig& teb) {
  // From the full margin inwards: the widest offset the walls allow.
  constexpr double kStep = kPriorityRoomResolution;
  for (int k = static_cast<int>(std::floor(margin / kStep + 1e-9)); k > 0;
       --k) {
    const Eigen::Vector2d q = person + direction * (k * kStep);
    bool free = true;
    for (const Obstacle& o : obstacles) {
      if (o.IsDynamic()) continue;
      if (!(teb.footprint.Distance(q.x(), q.y(), heading, o) >=
            teb.min_obstacle_dist)) {
        free = false;
        break;
      }
    }
    if (free) return std::min(margin, k * kStep);
  }
  return 0.0;
}

SocialEdgeCounts AddSocialEdges(const SocialContext& context,
                                TimedElasticBand* band,
                                double weight_multiplier) {
  CHECK(context.teb != nullptr && context.mpteb != nullptr);
  const MptebConfig& c = *context.mpteb;
  const TebConfig& teb = *context.teb;
  SocialEdgeCounts counts;
  const int n = band->NumPoses();
  if (n < 3) return counts;
  Graph* graph = band->graph();
  HumanPool pool(graph);

  const bool human_like = context.robot_prediction.has_value() &&
                          Enabled(context, EdgeHumanLike::kName,
                                  c.weight_human_like);
  const bool predicted = Enabled(context, EdgePredictedHuman::kName,
                                 c.weight_predicted_human +
                                     c.weight_predicted_human_inflation);
  const bool priority = Enabled(context, EdgePrioritySide::kName,
                                c.weight_priority_side);
  const bool personal = Enabled(context, EdgePersonalSpace::kName,
                                c.weight_personal_space);
  const size_t num_people = context.people_in_edges ? context.people.size() : 0;
  if (!human_like && num_people == 0) return counts;

  HumanLikeParams human_like_params;
  human_like_params.tolerance = c.human_like_tolerance;
  PrioritySideParams priority_params;
  priority_params.side = c.Side();
  priority_params.margin = c.priority_margin;
  priority_params.range = c.priority_range;
  priority_params.oncoming_angle_deg = c.priority_oncoming_angle_deg;
  priority_params.while_reversing = c.priority_while_reversing;
  const bool person_frame = c.priority_frame == "person";
  const double reach = teb.footprint.CircumscribedRadius();
  const double personal_cutoff = 3.0 * c.personal_space_sigma_front;
  std::vector<Eigen::Vector2d> robot_path =
      human_like ? PredictedPath(*context.robot_prediction,
                                 SamplesUsed(*context.robot_prediction, c))
                 : std::vector<Eigen::Vector2d>();
  // A prediction that barely moves (a robot at rest is predicted to stay)
  // says where the robot is, not where to go: it would hold the band at
  // the start.
  double path_length = 0.0;
  for (size_t j = 1; j < robot_path.size(); ++j) {
    path_length += (robot_path[j] - robot_path[j - 1]).norm();
  }
  if (path_length < c.human_like_min_path) robot_path.clear();

  double time = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    time += band->time_diff(i - 1)->dt();
    if (time > c.social_horizon) break;
    VertexPose* pose = band->pose(i);
    const Eigen::Vector2d p = pose->position();

    // Not when the closest point is the path's end: the pose lies beyond
    // the prediction, which then says nothing.
    const PolylineProjection on_path = robot_path.empty()
                                           ? PolylineProjection{}
                                           : ProjectOntoPolyline(robot_path, p);
    if (!robot_path.empty() && !on_path.at_end &&
        std::isfinite(on_path.distance)) {
      VertexHuman* h =
          pool.Get(on_path.point, context.robot_prediction->id, time);
      graph->AddEdge<EdgeHumanLike>(pose, h, human_like_params)
          ->SetWeight(c.delta_mp * c.weight_human_like);
      ++counts.human_like;
    }
    // The robot's velocity along the band here, for the priority gating.
    const VertexPose* next = band->pose(i + 1);
    const double dt = std::max(band->time_diff(i)->dt(), 1e-3);
    const Eigen::Vector2d robot_velocity = (next->position() - p) / dt;

    for (size_t j = 0; j < num_people; ++j) {
      const PredictedPerson& person = context.people[j];
      const int samples = SamplesUsed(person, c);
      if (predicted) {
        double total = 0.0;
        for (int k = 0; k < samples; ++k) {
          total += person.NumSamples() ? person.weights[k] : 1.0;
        }
        // Sample `samples`, when the hedge is on: the constant-velocity
        // future.
        const double cv_share =
            person.NumSamples() > 0 ? c.constant_velocity_sample : 0.0;
        const int terms = cv_share > 0.0 ? samples + 1 : samples;
        for (int k = 0; k < terms; ++k) {
          const bool cv = k == samples;
          const Eigen::Vector2d q =
              cv ? Eigen::Vector2d(person.position + person.velocity * time)
                 : person.PositionAt(time, k);
          if ((q - p).norm() >
              c.human_inflation_dist + person.radius + reach + 1.0) {
            continue;
          }
          PredictedHumanParams params;
          params.min_human_dist = c.min_human_dist;
          params.human_inflation_dist = c.human_inflation_dist;
          params.penalty_epsilon = teb.penalty_epsilon;
          params.person_radius = person.radius;
          if (cv) {
            params.sample_weight = cv_share;
          } else {
            const double w = person.NumSamples() ? person.weights[k] : 1.0;
            params.sample_weight = total > 0.0 ? w / total : 1.0 / samples;
            // Only when the hedge is on, so that without it the arithmetic
            // stays the paper's, bit for bit.
            if (cv_share > 0.0) params.sample_weight *= 1.0 - cv_share;
          }
          VertexHuman* h = pool.Get(q, person.id, time, k);
          graph
              ->AddEdge<EdgePredictedHuman>(pose, h, &teb.footprint, params)
              ->SetWeights({c.delta_mp * c.weight_predicted_human *
                                weight_multiplier,
                            c.delta_mp * c.weight_predicted_human_inflation});
          ++counts.predicted_human;
        }
      }
      if (!priority && !personal) continue;
      const Eigen::Vector2d mean = person.MeanPositionAt(time, samples);
      const Eigen::Vector2d velocity = MeanVelocity(person, time, samples);
      double margin = priority_params.margin;
      bool room_for_it = true;
      if (priority && !context.priority_room.empty()) {
        const std::vector<double>& room = context.priority_room[j];
        const size_t k = std::min<size_t>(
            static_cast<size_t>(std::lround(time / kPriorityRoomStep)),
            room.size() - 1);
        margin = std::min(margin, room[k]);
        room_for_it = margin >= kPriorityRoomResolution;
      }
      if (priority && room_for_it &&
          PriorityApplies(Eigen::Vector3d(p.x(), p.y(), pose->theta()),
                          robot_velocity, mean, velocity, priority_params)) {
        VertexHuman* h = pool.Get(mean, person.id, time);
        PrioritySideParams params = priority_params;
        params.margin = margin;
        // Gated on a walking person, so the direction is defined.
        if (person_frame) {
          params.frame_heading = std::atan2(-velocity.y(), -velocity.x());
        }
        graph->AddEdge<EdgePrioritySide>(pose, h, params)
            ->SetWeight(c.delta_mp * c.weight_priority_side);
        ++counts.priority_side;
      }
      if (personal && (mean - p).norm() < personal_cutoff) {
        PersonalSpaceParams params;
        params.sigma_front = c.personal_space_sigma_front;
        params.sigma_rear = c.personal_space_sigma_rear;
        params.sigma_side = c.personal_space_sigma_side;
        params.heading = PersonalSpaceHeading(mean, velocity, p);
        VertexHuman* h = pool.Get(mean, person.id, time);
        graph->AddEdge<EdgePersonalSpace>(pose, h, params)
            ->SetWeight(c.delta_mp * c.weight_personal_space);
        ++counts.personal_space;
      }
    }
  }
  return counts;
}

struct MptebPlanner::Counts {
  std::atomic<int> human_like{0};
  std::atomic<int> predicted_human{0};
  std::atomic<int> priority_side{0};
  std::atomic<int> personal_space{0};
};

MptebPlanner::MptebPlanner(const TebConfig& teb, const MptebConfig& mpteb,
                           const EdgeConfig* edges, int num_threads)
    : teb_(teb), mpteb_(mpteb), edges_(edges), counts_(new Counts) {
  teb_.weight_optimaltime *= mpteb_.weight_optimaltime_factor;
  context_.teb = &teb_;
  context_.mpteb = &mpteb_;
  context_.edges = edges_;
  // Called for every outer iteration of every band; the last iteration's
  // counts stay.
  TebBandOptimizer::EdgeHook hook = [this](TimedElasticBand* band,
                                           double multiplier) {
    const SocialEdgeCounts c = AddSocialEdges(context_, band, multiplier);
    counts_->human_like = c.human_like;
    counts_->predicted_human = c.predicted_human;
    counts_->priority_side = c.priority_side;
    counts_->personal_space = c.personal_space;
  };
  if (mpteb_.base_planner == "hteb") {
    auto homotopy = std::make_unique<HomotopyTebPlanner>(teb_, edges_,
                                                         num_threads);
    homotopy->SetEdgeHook(hook);
    homotopy->SetClassPersonInflation(mpteb_.class_person_inflation);
    homotopy->SetPeopleInBands(!PredictedHumanEnabled());
    homotopy->SetPeopleAtMeetingPoints(mpteb_.class_meeting_horizon);
    if (mpteb_.select_clear_of_predictions && PredictedHumanEnabled()) {
      homotopy->SetBandCheck(
          [this](const std::vector<TrajectoryPoint>& trajectory) {
            return PredictedClearance(trajectory, context_.people);
          },
          kCollidesWithPrediction);
    }
    base_ = std::move(homotopy);
  } else {
    auto single = std::make_unique<TebPlanner>(teb_, edges_);
    single->SetEdgeHook(hook);
    base_ = std::move(single);
  }
  if (mpteb_.give_way) {
    GiveWayParams params;
    params.side = mpteb_.Side();
    params.range = mpteb_.give_way_range;
    params.width = mpteb_.give_way_width;
    params.advance = mpteb_.give_way_advance;
    params.oncoming_angle_deg = mpteb_.priority_oncoming_angle_deg;
    params.robot_radius = teb_.footprint.CircumscribedRadius();
    params.wall_clearance = teb_.min_obstacle_dist;
    params.min_human_dist = mpteb_.min_human_dist;
    give_way_ = std::make_unique<GiveWay>(params);
  }
}

MptebPlanner::~MptebPlanner() = default;

void MptebPlanner::Reset() {
  base_->Reset();
  if (give_way_) give_way_->Reset();
}

SocialEdgeCounts MptebPlanner::last_counts() const {
  SocialEdgeCounts c;
  c.human_like = counts_->human_like;
  c.predicted_human = counts_->predicted_human;
  c.priority_side = counts_->priority_side;
  c.personal_space = counts_->personal_space;
  return c;
}

bool MptebPlanner::PredictedHumanEnabled() const {
  return Enabled(context_, EdgePredictedHuman::kName,
                 mpteb_.weight_predicted_human +
                     mpteb_.weight_predicted_human_inflation);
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
      for (int k = 0; k < SamplesUsed(p, mpteb_); ++k) {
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
  context_.people.clear();
  for (const PredictedPerson& p : request.people) {
    if ((p.position - request.start.position()).norm() <= mpteb_.people_range) {
      context_.people.push_back(p);
    }
  }
  context_.robot_prediction = request.robot_prediction;
  context_.priority_room.clear();
  // Only read by the priority-side terms.
  if (mpteb_.priority_margin_within_walls &&
      Enabled(context_, EdgePrioritySide::kName, mpteb_.weight_priority_side)) {
    const int steps =
        static_cast<int>(std::ceil(mpteb_.social_horizon / kPriorityRoomStep));
    for (const PredictedPerson& p : context_.people) {
      const int samples = SamplesUsed(p, mpteb_);
      std::vector<double>& room = context_.priority_room.emplace_back();
      for (int k = 0; k <= steps; ++k) {
        const double t = k * kPriorityRoomStep;
        const Eigen::Vector2d v = MeanVelocity(p, t, samples);
        if (!(v.norm() > 1e-3)) {
          room.push_back(mpteb_.priority_margin);
          continue;
        }
        // An oncoming robot heads against the person's walking direction;
        // its priority side of the person is to its right (side +1).
        const Eigen::Vector2d heading = -v.normalized();
        const Eigen::Vector2d right(heading.y(), -heading.x());
        room.push_back(
            PriorityRoom(p.MeanPositionAt(t, samples), mpteb_.Side() * right,
                         std::atan2(heading.y(), heading.x()),
                         mpteb_.priority_margin, request.obstacles, teb_));
      }
    }
  }

  PlanRequest inner = request;
  inner.robot_prediction.reset();
  // The teb base would turn people into constant-velocity obstacle edges:
  // it gets them only when the predicted-human edges are off.  The hteb
  // base uses them for its classes either way (SetPeopleInBands).
  inner.people = context_.people;
  if (mpteb_.base_planner != "hteb" && PredictedHumanEnabled()) {
    inner.people.clear();
  }
  std::optional<Pose2d> spot;
  context_.people_in_edges = true;
  if (give_way_) {
    const std::optional<int> before = give_way_->person();
    spot = give_way_->Update(request);
    // A new goal: the bands warm-started toward the old one would be
    // dragged across the passage.
    if (give_way_->person() != before) base_->Reset();
    if (spot) {
      inner.goal = *spot;
      inner.global_plan = {request.start, *spot};
      if (mpteb_.give_way_band_ignores_people) {
        // The band does not see them; the collision checks still do.
        context_.people_in_edges = false;
        inner.people.clear();
      }
    }
  }
  result = base_->Plan(inner);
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
  if (result.status == PlanStatus::kOk && PredictedHumanEnabled()) {
    if (!(PredictedClearance(result.trajectory, context_.people) > 0.0)) {
      result.status = PlanStatus::kInfeasible;
      result.reason = kCollidesWithPrediction;
      result.v = 0.0;
      result.omega = 0.0;
    }
  }
  result.solve_ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - start_time)
                        .count();
  return result;
}

}  // namespace mpteb
