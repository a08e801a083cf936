#ifndef MPTEB_TERMS_SOCIAL_TERM_H_
#define MPTEB_TERMS_SOCIAL_TERM_H_

// A social cost term as a plug-in: the edges it adds to a band for the
// people around the robot and their predicted futures.  MP-TEB
// (planners/mpteb_planner.h) is TEB plus the terms its config lists; a term
// knows nothing of the planner.  One term is one header (its edge, if new,
// and a SocialTerm that adds it), one registration line (term_registry.h)
// and one test.  See terms/README.md.

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "edges/robot_footprint.h"
#include "framework/graph.h"
#include "framework/obstacles.h"
#include "framework/predicted_person.h"
#include "vertices/vertex_human.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {

// The robot as the terms see it (from the planner's TebConfig).
struct TermRobot {
  // Outlives every graph the terms add edges to.
  const RobotFootprint* footprint = nullptr;
  double penalty_epsilon = 0.05;   // teb's hinge margin
  double min_obstacle_dist = 0.5;  // m, teb's clearance from static obstacles
};

// One planning call as the terms see it.  Fixed while the bands are
// optimised (possibly several at once, hteb).
struct SocialScene {
  TermRobot robot;
  // The people within the planner's range, with their predictions.
  std::vector<PredictedPerson> people;
  // The robot's own predicted future, when the predictor was given the
  // robot as an agent (the paper's eq. 5).
  std::optional<PredictedPerson> robot_prediction;
  // The request's obstacles (static and moving); valid while the planner
  // plans, i.e. in Prepare() and the Add calls, null else.
  const Obstacles* obstacles = nullptr;
  // Each person's first this many predicted samples are used.
  int samples_per_person = 3;
  // Eq. 8's delta_mp: every term's weights are multiplied by it.
  double delta_mp = 1.0;
  // Terms are added to band poses up to this time from now (s).
  double horizon = 6.0;
  // +1: right-hand traffic (the robot keeps right), -1: left.
  int traffic_side = 1;
  // false: no AddForPerson calls (the band ignores the people, e.g. while
  // it drives to a give-way spot); `people` stay for Prepare().
  bool people_in_edges = true;

  // The number of `person`'s samples the terms use: at most
  // samples_per_person, at least 1 (a person without samples is predicted
  // at constant velocity).
  int SamplesOf(const PredictedPerson& person) const {
    return std::min(std::max(person.NumSamples(), 1), samples_per_person);
  }
};

// A band pose the terms are added to.
struct TermPose {
  int index = 0;      // in the band, 1 .. n - 2 (the ends are fixed)
  double time = 0.0;  // s from now: the sum of the band's dT before it
  VertexPose* vertex = nullptr;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  // The band's velocity from this pose to the next (m/s).
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

// A person at a band pose's time.  The mean prediction and its velocity
// are computed on first use and shared by the terms.
class TermPerson {
 public:
  TermPerson(const PredictedPerson* person, int index, int samples, double time)
      : person_(person), index_(index), samples_(samples), time_(time) {}

  const PredictedPerson& person() const { return *person_; }
  // Index into SocialScene::people.
  int index() const { return index_; }
  // SocialScene::SamplesOf(person()).
  int samples() const { return samples_; }
  double time() const { return time_; }
  // MeanPositionAt(time, samples).
  const Eigen::Vector2d& Mean() {
    if (!has_mean_) {
      mean_ = person_->MeanPositionAt(time_, samples_);
      has_mean_ = true;
    }
    return mean_;
  }
  // MeanVelocityAt(time, samples).
  const Eigen::Vector2d& Velocity() {
    if (!has_velocity_) {
      velocity_ = person_->MeanVelocityAt(time_, samples_);
      has_velocity_ = true;
    }
    return velocity_;
  }

 private:
  const PredictedPerson* person_;
  int index_;
  int samples_;
  double time_;
  bool has_mean_ = false;
  bool has_velocity_ = false;
  Eigen::Vector2d mean_;
  Eigen::Vector2d velocity_;
};

// Where a term puts its edges: one band's graph, and the graph's
// VertexHuman vertices handed out in turn (new ones only when they are
// used up, so the graph does not grow across its rebuilds).
class TermGraph {
 public:
  TermGraph(Graph* graph, double weight_multiplier)
      : graph_(graph), weight_multiplier_(weight_multiplier) {}

  Graph* graph() const { return graph_; }
  // weight_adapt_factor^outer iteration: teb raises its penalty weights
  // (obstacles, limits) by this on every outer iteration; clearance terms
  // do the same.
  double weight_multiplier() const { return weight_multiplier_; }
  // A predicted position as a (fixed) vertex of the graph.
  VertexHuman* Human(const Eigen::Vector2d& position, int person_id,
                     double time, int sample = 0);
  template <typename E, typename... Args>
  E* AddEdge(Args&&... args) {
    return graph_->AddEdge<E>(std::forward<Args>(args)...);
  }

 private:
  Graph* graph_;
  double weight_multiplier_;
  bool pooled_ = false;
  std::vector<VertexHuman*> free_;
  size_t next_ = 0;
};

class SocialTerm {
 public:
  virtual ~SocialTerm() = default;
  // The registry name (also the key of its section in the config).
  virtual const char* Name() const = 0;
  // Once per planning call, before any band is built (not concurrently):
  // the place for what depends on the call alone (e.g. the room the walls
  // leave beside each person).
  virtual void Prepare(const SocialScene& scene) { (void)scene; }
  // For every band pose up to the scene's horizon.  Called concurrently
  // for different bands: it may only add to `graph`.
  virtual void AddForPose(const SocialScene& scene, const TermPose& pose,
                          TermGraph* graph) const {
    (void)scene, (void)pose, (void)graph;
  }
  // For every person of the scene at that pose's time (after every term's
  // AddForPose at the pose); as concurrent.
  virtual void AddForPerson(const SocialScene& scene, const TermPose& pose,
                            TermPerson* person, TermGraph* graph) const {
    (void)scene, (void)pose, (void)person, (void)graph;
  }
  // True for a term that keeps the band clear of the people: the planner
  // then does not also hand them to TEB as constant-velocity obstacles,
  // and checks its bands against their predictions (MptebPlanner).
  virtual bool KeepsClearOfPeople() const { return false; }
};

// Adds the terms' edges to one band: for band pose i = 1 .. n - 2 at time
// t_i (sum of the dT before it) up to scene.horizon, every term's
// AddForPose, then for every person (when scene.people_in_edges) every
// term's AddForPerson, in the order of `terms`.  Thread-safe for different
// bands.
void AddSocialTermEdges(const SocialScene& scene,
                        const std::vector<const SocialTerm*>& terms,
                        Graph* graph, const std::vector<VertexPose*>& poses,
                        const std::vector<VertexTimeDiff*>& time_diffs,
                        double weight_multiplier);

}  // namespace mpteb

#endif  // MPTEB_TERMS_SOCIAL_TERM_H_
