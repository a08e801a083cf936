#ifndef MPTEB_TERMS_TERM_PRIORITY_SIDE_H_
#define MPTEB_TERMS_TERM_PRIORITY_SIDE_H_

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "edges/edge_priority_side.h"
#include "edges/robot_footprint.h"
#include "framework/obstacles.h"
#include "framework/options.h"
#include "terms/social_term.h"

namespace mpteb {

// Time step (s) of the priority room PrioritySideTerm keeps per person.
inline constexpr double kPriorityRoomStep = 0.1;
// The lateral steps (m) PriorityRoom tries; no priority term asks less.
inline constexpr double kPriorityRoomResolution = 0.05;

// The largest lateral offset d (in kPriorityRoomResolution steps, at most
// `margin`) at which `footprint` at person + d * direction (heading
// `heading`) keeps `clearance` from every static obstacle of `obstacles`;
// 0 when no step does.  `direction` is a unit vector.
inline double PriorityRoom(const Eigen::Vector2d& person,
                           const Eigen::Vector2d& direction, double heading,
                           double margin, const Obstacles& obstacles,
                           const RobotFootprint& footprint, double clearance) {
  // From the full margin inwards: the widest offset the walls allow.
  constexpr double kStep = kPriorityRoomResolution;
  for (int k = static_cast<int>(std::floor(margin / kStep + 1e-9)); k > 0;
       --k) {
    const Eigen::Vector2d q = person + direction * (k * kStep);
    bool free = true;
    for (const Obstacle& o : obstacles) {
      if (o.IsDynamic()) continue;
      if (!(footprint.Distance(q.x(), q.y(), heading, o) >= clearance)) {
        free = false;
        break;
      }
    }
    if (free) return std::min(margin, k * kStep);
  }
  return 0.0;
}

// The paper's eq. 7 (EdgePrioritySide): an oncoming person ahead of a band
// pose (PriorityApplies, on their mean prediction at the pose's time) is
// kept on the non-priority side, at least `margin` across the pose's
// heading (frame robot, the paper's) or across the person's walking
// direction (frame person: turning toward the wall does not satisfy it).
// The side is the scene's traffic side.  With margin_within_walls the
// margin asked of each pose is limited to the room the walls leave beside
// the person at that time (PriorityRoom at min_obstacle_dist, in 0.05 m
// steps; no term where there is less than 0.05 m): otherwise the term asks
// for 0.8 m where a passage leaves less, and the band can only meet it by
// waiting until the person is out of the passage.
class PrioritySideTerm final : public SocialTerm {
 public:
  static constexpr char kName[] = "priority_side";
  static constexpr char kHelp[] =
      "eq. 7: oncoming people pass on the non-priority side";
  static constexpr const char* kEdgeType = EdgePrioritySide::kName;

  struct Params {
    double weight = 10.0;
    double margin = 0.8;  // m
    double range = 6.0;   // m
    double oncoming_angle_deg = 60.0;
    bool while_reversing = false;
    std::string frame = "robot";
    bool margin_within_walls = true;
  };
  static const OptionTable<Params>& Options() {
    static const auto* const table =
        &(*new OptionTable<Params>())
             .Positive("weight", &Params::weight, "", 1e6,
                       "the weight of eq. 7's term (times delta_mp)")
             .Double("margin", &Params::margin, "m", 1e-3, 100.0,
                     "lateral offset asked of an oncoming person")
             .Double("range", &Params::range, "m", 1e-3, 1000.0,
                     "people farther ahead than this are not oncoming")
             .Double("oncoming_angle_deg", &Params::oncoming_angle_deg, "deg",
                     0.0, 180.0,
                     "half-angle around head-on in which a person is "
                     "oncoming")
             .Bool("while_reversing", &Params::while_reversing,
                   "also on band poses that drive backwards")
             .Enum("frame", &Params::frame, {"robot", "person"},
                   "offset across the pose's heading or the person's walk")
             .Bool("margin_within_walls", &Params::margin_within_walls,
                   "ask no more margin than the walls leave beside the "
                   "person");
    return *table;
  }

  explicit PrioritySideTerm(const Params& params) : params_(params) {}
  const char* Name() const override { return kName; }

  // Per person (as SocialScene::people), the margin the term may ask at
  // times k * kPriorityRoomStep, the last one beyond; empty without
  // margin_within_walls.  Set by Prepare().
  const std::vector<std::vector<double>>& room() const { return room_; }

  void Prepare(const SocialScene& scene) override {
    room_.clear();
    if (!params_.margin_within_walls) return;
    static const Obstacles kNoObstacles;
    const Obstacles& obstacles =
        scene.obstacles != nullptr ? *scene.obstacles : kNoObstacles;
    const int steps =
        static_cast<int>(std::ceil(scene.horizon / kPriorityRoomStep));
    for (const PredictedPerson& p : scene.people) {
      const int samples = scene.SamplesOf(p);
      std::vector<double>& room = room_.emplace_back();
      for (int k = 0; k <= steps; ++k) {
        const double t = k * kPriorityRoomStep;
        const Eigen::Vector2d v = p.MeanVelocityAt(t, samples);
        if (!(v.norm() > 1e-3)) {
          room.push_back(params_.margin);
          continue;
        }
        // An oncoming robot heads against the person's walking direction;
        // its priority side of the person is to its right (side +1).
        const Eigen::Vector2d heading = -v.normalized();
        const Eigen::Vector2d right(heading.y(), -heading.x());
        room.push_back(PriorityRoom(
            p.MeanPositionAt(t, samples), scene.traffic_side * right,
            std::atan2(heading.y(), heading.x()), params_.margin, obstacles,
            *scene.robot.footprint, scene.robot.min_obstacle_dist));
      }
    }
  }

  void AddForPerson(const SocialScene& scene, const TermPose& pose,
                    TermPerson* person, TermGraph* graph) const override {
    PrioritySideParams params;
    params.side = scene.traffic_side;
    params.margin = params_.margin;
    params.range = params_.range;
    params.oncoming_angle_deg = params_.oncoming_angle_deg;
    params.while_reversing = params_.while_reversing;
    double margin = params.margin;
    if (!room_.empty()) {
      const std::vector<double>& room = room_[person->index()];
      const size_t k = std::min<size_t>(
          static_cast<size_t>(std::lround(pose.time / kPriorityRoomStep)),
          room.size() - 1);
      margin = std::min(margin, room[k]);
      if (!(margin >= kPriorityRoomResolution)) return;
    }
    const Eigen::Vector2d mean = person->Mean();
    const Eigen::Vector2d velocity = person->Velocity();
    const Eigen::Vector3d robot(pose.position.x(), pose.position.y(),
                                pose.vertex->theta());
    if (!PriorityApplies(robot, pose.velocity, mean, velocity, params)) return;
    params.margin = margin;
    // Gated on a walking person, so the direction is defined.
    if (params_.frame == "person") {
      params.frame_heading = std::atan2(-velocity.y(), -velocity.x());
    }
    VertexHuman* h = graph->Human(mean, person->person().id, pose.time);
    graph->AddEdge<EdgePrioritySide>(pose.vertex, h, params)
        ->SetWeight(scene.delta_mp * params_.weight);
  }

 private:
  Params params_;
  std::vector<std::vector<double>> room_;
};

}  // namespace mpteb

#endif  // MPTEB_TERMS_TERM_PRIORITY_SIDE_H_
