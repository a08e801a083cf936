#ifndef MPTEB_TERMS_TERM_PERSONAL_SPACE_H_
#define MPTEB_TERMS_TERM_PERSONAL_SPACE_H_

#include "Eigen/Core"
#include "edges/edge_personal_space.h"
#include "framework/options.h"
#include "terms/social_term.h"

namespace mpteb {

// Beyond the paper: an asymmetric Gaussian personal space
// (EdgePersonalSpace, Kirby 2009) around each person's mean prediction at
// the band pose's time, for people within 3 sigma_front of the pose,
// oriented along their predicted velocity (towards the robot when they
// stand).  Not in MP-TEB's default terms: measured on multi_persons (seed
// 1, weight 1) it cost 6.9 s to the goal and 0.12 m of minimum distance,
// the band dawdling in the Gaussian's tail.
class PersonalSpaceTerm final : public SocialTerm {
 public:
  static constexpr char kName[] = "personal_space";
  static constexpr char kHelp[] =
      "beyond the paper: Gaussian personal space around each person";
  static constexpr const char* kEdgeType = EdgePersonalSpace::kName;

  struct Params {
    double weight = 1.0;
    double sigma_front = 1.2;  // m
    double sigma_rear = 0.6;   // m
    double sigma_side = 0.6;   // m
  };
  static const OptionTable<Params>& Options() {
    static const auto* const table =
        &(*new OptionTable<Params>())
             .Positive("weight", &Params::weight, "", 1e6,
                       "the Gaussian's weight (times delta_mp)")
             .Double("sigma_front", &Params::sigma_front, "m", 1e-3, 100.0,
                     "standard deviation ahead of the person")
             .Double("sigma_rear", &Params::sigma_rear, "m", 1e-3, 100.0,
                     "standard deviation behind the person")
             .Double("sigma_side", &Params::sigma_side, "m", 1e-3, 100.0,
                     "standard deviation to the person's sides");
    return *table;
  }

  explicit PersonalSpaceTerm(const Params& params) : params_(params) {}
  const char* Name() const override { return kName; }

  void AddForPerson(const SocialScene& scene, const TermPose& pose,
                    TermPerson* person, TermGraph* graph) const override {
    const Eigen::Vector2d mean = person->Mean();
    if (!((mean - pose.position).norm() < 3.0 * params_.sigma_front)) return;
    PersonalSpaceParams params;
    params.sigma_front = params_.sigma_front;
    params.sigma_rear = params_.sigma_rear;
    params.sigma_side = params_.sigma_side;
    params.heading =
        PersonalSpaceHeading(mean, person->Velocity(), pose.position);
    VertexHuman* h = graph->Human(mean, person->person().id, pose.time);
    graph->AddEdge<EdgePersonalSpace>(pose.vertex, h, params)
        ->SetWeight(scene.delta_mp * params_.weight);
  }

 private:
  Params params_;
};

}  // namespace mpteb

#endif  // MPTEB_TERMS_TERM_PERSONAL_SPACE_H_
