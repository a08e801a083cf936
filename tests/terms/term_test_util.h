#ifndef MPTEB_TESTS_TERMS_TERM_TEST_UTIL_H_
#define MPTEB_TESTS_TERMS_TERM_TEST_UTIL_H_

// Bands, people and scenes shared by the terms' tests (without the
// planners: a band here is a graph of poses and time differences).

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "edges/robot_footprint.h"
#include "framework/graph.h"
#include "framework/predicted_person.h"
#include "terms/builtin_terms.h"
#include "terms/social_term.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"
#include "yaml-cpp/yaml.h"

namespace mpteb {
namespace testing {

// `n` poses from `from` to `to` (all with heading `theta`), `dt` apart.
struct TestBand {
  TestBand(Eigen::Vector2d from, Eigen::Vector2d to, int n, double theta,
           double dt) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = from + (to - from) * (double(i) / (n - 1));
      poses.push_back(graph.AddVertex<VertexPose>(p.x(), p.y(), theta));
      if (i + 1 < n) dts.push_back(graph.AddVertex<VertexTimeDiff>(dt));
    }
  }
  Graph graph;
  std::vector<VertexPose*> poses;
  std::vector<VertexTimeDiff*> dts;

  // The edges of type `name` now in the graph, and their summed squared
  // (unweighted) error.
  int Count(const std::string& name) const {
    int count = 0;
    for (const auto& e : graph.edges()) count += name == e->Name();
    return count;
  }
  double SquaredError(const std::string& name) const {
    double sum = 0.0;
    for (const auto& e : graph.edges()) {
      if (name != e->Name()) continue;
      for (double r : e->ComputeError()) sum += r * r;
    }
    return sum;
  }
};

// A person walking at constant velocity, predicted as one sample.
inline PredictedPerson Walker(int id, Eigen::Vector2d position,
                              Eigen::Vector2d velocity) {
  PredictedPerson p;
  p.id = id;
  p.position = position;
  p.velocity = velocity;
  for (int j = 1; j <= 12; ++j) p.times.push_back(0.4 * j);
  std::vector<Eigen::Vector2d> sample;
  for (double t : p.times) sample.push_back(position + velocity * t);
  p.samples = {sample};
  p.weights = {1.0};
  return p;
}

// A scene with Table 1's robot (a 0.2 m disc) and `people`.
inline SocialScene Scene(std::vector<PredictedPerson> people) {
  static const RobotFootprint* const footprint =
      new RobotFootprint(RobotFootprint::Circular(0.2));
  SocialScene scene;
  scene.robot.footprint = footprint;
  scene.people = std::move(people);
  return scene;
}

// The built-in term `name` from its section (YAML flow map), prepared on
// `scene`, its edges added to `band` (cleared first).
inline std::unique_ptr<SocialTerm> AddTerm(const std::string& name,
                                           const std::string& section,
                                           const SocialScene& scene,
                                           TestBand* band) {
  std::unique_ptr<SocialTerm> term =
      MakeTerm(BuiltinTermRegistry(), name, YAML::Load(section));
  term->Prepare(scene);
  band->graph.ClearEdges();
  AddSocialTermEdges(scene, {term.get()}, &band->graph, band->poses, band->dts,
                     1.0);
  return term;
}

}  // namespace testing
}  // namespace mpteb

#endif  // MPTEB_TESTS_TERMS_TERM_TEST_UTIL_H_
