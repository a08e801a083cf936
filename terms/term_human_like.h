#ifndef MPTEB_TERMS_TERM_HUMAN_LIKE_H_
#define MPTEB_TERMS_TERM_HUMAN_LIKE_H_

#include <cmath>
#include <vector>

#include "Eigen/Core"
#include "edges/edge_human_like.h"
#include "framework/options.h"
#include "framework/polyline.h"
#include "terms/social_term.h"

namespace mpteb {

// The paper's eq. 5 (EdgeHumanLike): each band pose is drawn to the closest
// point of the robot's own predicted path (its position now, then the mean
// of its samples at every predicted time), beyond `tolerance`.  The paper
// compares positions at equal times; a time-indexed target drags the poses
// along the path as the band's timing changes between rebuilds (measured: a
// 1 m bend was not followed within teb's 4 x 5 iterations), so the target
// is the path itself, which is what "follow the socially acceptable path"
// asks.  No term on a pose beyond the path's end (the prediction says
// nothing there), and none without a robot prediction.
class HumanLikeTerm final : public SocialTerm {
 public:
  static constexpr char kName[] = "human_like";
  static constexpr char kHelp[] =
      "eq. 5: band poses follow the robot's own predicted path";
  static constexpr const char* kEdgeType = EdgeHumanLike::kName;

  struct Params {
    double weight = 0.5;
    double tolerance = 0.3;  // m
    double min_path = 1.0;   // m
  };
  static const OptionTable<Params>& Options() {
    static const auto* const table =
        &(*new OptionTable<Params>())
             .Positive("weight", &Params::weight, "", 1e6,
                       "w1 of eq. 5 (times delta_mp)")
             .Double("tolerance", &Params::tolerance, "m", 0.0, 100.0,
                     "free deviation from the predicted path")
             .Double("min_path", &Params::min_path, "m", 0.0, 1000.0,
                     "no term for a predicted path shorter than this (a "
                     "robot at rest is predicted to stay put)");
    return *table;
  }

  explicit HumanLikeTerm(const Params& params) : params_(params) {}
  const char* Name() const override { return kName; }

  void Prepare(const SocialScene& scene) override {
    path_.clear();
    if (!scene.robot_prediction) return;
    const PredictedPerson& r = *scene.robot_prediction;
    const int samples = scene.SamplesOf(r);
    path_.push_back(r.position);
    for (double t : r.times) path_.push_back(r.MeanPositionAt(t, samples));
    if (r.times.empty()) path_.push_back(r.position + r.velocity * 5.0);
    // A prediction that barely moves says where the robot is, not where to
    // go: it would hold the band at the start.
    double length = 0.0;
    for (size_t j = 1; j < path_.size(); ++j) {
      length += (path_[j] - path_[j - 1]).norm();
    }
    if (length < params_.min_path) path_.clear();
  }

  void AddForPose(const SocialScene& scene, const TermPose& pose,
                  TermGraph* graph) const override {
    if (path_.empty()) return;
    const PolylineProjection on_path =
        ProjectOntoPolyline(path_, pose.position);
    if (on_path.at_end || !std::isfinite(on_path.distance)) return;
    HumanLikeParams params;
    params.tolerance = params_.tolerance;
    VertexHuman* h =
        graph->Human(on_path.point, scene.robot_prediction->id, pose.time);
    graph->AddEdge<EdgeHumanLike>(pose.vertex, h, params)
        ->SetWeight(scene.delta_mp * params_.weight);
  }

 private:
  Params params_;
  std::vector<Eigen::Vector2d> path_;  // this call's predicted path
};

}  // namespace mpteb

#endif  // MPTEB_TERMS_TERM_HUMAN_LIKE_H_
