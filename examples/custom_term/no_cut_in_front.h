#ifndef MPTEB_EXAMPLES_CUSTOM_TERM_NO_CUT_IN_FRONT_H_
#define MPTEB_EXAMPLES_CUSTOM_TERM_NO_CUT_IN_FRONT_H_

// A social cost term written outside the mpteb tree: the robot should not
// cut in front of a walking person.  One header: the edge (a functor and a
// thin class, as every edge), the term that adds it to a band from its YAML
// section, and the registration call.

#include <algorithm>
#include <cmath>

#include "Eigen/Core"
#include "framework/edge.h"
#include "framework/options.h"
#include "terms/social_term.h"
#include "terms/term_registry.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"

namespace no_cut {

// [edge]
// Keeps a band pose out of the zone a walking person is about to walk
// through: the rectangle ahead of the person, `length` long along their
// walking direction u (heading phi) and 2 * half_width wide.  With
// d = p_i - h, a = d . u (ahead of the person), l = d . n (to their left):
//
//   e = max(0, min(a, length - a, half_width - |l|))                [m]
//
// how deep the robot's centre is inside the zone (the shortest way out);
// 0 outside it.  A hinge: 0 only on the branch returning a constant.
// Vertices: VertexPose p_i (3), VertexHuman h (2, fixed).
struct NoCutInFrontCost {
  static constexpr bool kHinge = true;
  double heading = 0.0;     // phi, rad: the person's walking direction
  double length = 1.5;      // m: the zone's reach ahead of the person
  double half_width = 0.5;  // m

  template <typename T>
  bool operator()(const T* const pose, const T* const human,
                  T* residual) const {
    using std::abs;
    const T dx = pose[0] - human[0];
    const T dy = pose[1] - human[1];
    const T a = std::cos(heading) * dx + std::sin(heading) * dy;
    const T l = -std::sin(heading) * dx + std::cos(heading) * dy;
    T depth = a;
    if (T(length) - a < depth) depth = T(length) - a;
    if (T(half_width) - abs(l) < depth) depth = T(half_width) - abs(l);
    residual[0] = depth > T(0.0) ? depth : T(0.0);
    return true;
  }
};

class EdgeNoCutInFront final
    : public mpteb::Edge<NoCutInFrontCost, 1, mpteb::VertexPose,
                         mpteb::VertexHuman> {
 public:
  static constexpr char kName[] = "no_cut_in_front";
  static constexpr char kGroup[] = "social";
  EdgeNoCutInFront(mpteb::VertexPose* pose, mpteb::VertexHuman* person,
                   const NoCutInFrontCost& cost)
      : Edge(cost, pose, person) {}
  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};
// [edge]

// [term]
// On every band pose, for every person walking faster than min_speed at the
// pose's time (their mean prediction then): the zone they cover in
// `headway` seconds.
class NoCutInFrontTerm final : public mpteb::SocialTerm {
 public:
  static constexpr char kName[] = "no_cut_in_front";
  static constexpr char kHelp[] =
      "do not cut in front of a walking person (examples/custom_term)";
  static constexpr const char* kEdgeType = EdgeNoCutInFront::kName;

  struct Params {
    double weight = 20.0;
    double headway = 1.5;     // s
    double half_width = 0.5;  // m
    double min_speed = 0.2;   // m/s
  };
  static const mpteb::OptionTable<Params>& Options() {
    static const auto* const table =
        &(*new mpteb::OptionTable<Params>())
             .Positive("weight", &Params::weight, "", 1e6,
                       "the term's weight (times delta_mp)")
             .Double("headway", &Params::headway, "s", 0.0, 10.0,
                     "the zone is where the person walks within this time")
             .Double("half_width", &Params::half_width, "m", 0.0, 10.0,
                     "the zone's half width")
             .Double("min_speed", &Params::min_speed, "m/s", 0.01, 10.0,
                     "slower people get no zone");
    return *table;
  }

  explicit NoCutInFrontTerm(const Params& params) : params_(params) {}
  const char* Name() const override { return kName; }

  void AddForPerson(const mpteb::SocialScene& scene,
                    const mpteb::TermPose& pose, mpteb::TermPerson* person,
                    mpteb::TermGraph* graph) const override {
    const Eigen::Vector2d velocity = person->Velocity();
    const double speed = velocity.norm();
    if (!(speed > params_.min_speed)) return;
    NoCutInFrontCost cost;
    cost.heading = std::atan2(velocity.y(), velocity.x());
    cost.length = params_.headway * speed;
    cost.half_width = params_.half_width;
    const Eigen::Vector2d mean = person->Mean();
    // Far from the zone the edge is 0: leave it out of the graph.
    if ((pose.position - mean).norm() > cost.length + cost.half_width) return;
    mpteb::VertexHuman* h = graph->Human(mean, person->person().id, pose.time);
    graph->AddEdge<EdgeNoCutInFront>(pose.vertex, h, cost)
        ->SetWeight(scene.delta_mp * params_.weight);
  }

 private:
  Params params_;
};
// [term]

// [register]
inline void RegisterNoCutInFront(mpteb::TermRegistry* registry) {
  mpteb::RegisterTerm<NoCutInFrontTerm>(registry);
}
// [register]

}  // namespace no_cut

#endif  // MPTEB_EXAMPLES_CUSTOM_TERM_NO_CUT_IN_FRONT_H_
