#include "terms/social_term.h"

#include <typeinfo>

#include "glog/logging.h"

namespace mpteb {

VertexHuman* TermGraph::Human(const Eigen::Vector2d& position, int person_id,
                              double time, int sample) {
  if (!pooled_) {
    // By exact type (VertexHuman is final): a typeid comparison, not a
    // dynamic_cast per vertex of the graph (~1% of an MP-TEB cycle).
    for (const auto& v : graph_->vertices()) {
      if (typeid(*v) == typeid(VertexHuman)) {
        free_.push_back(static_cast<VertexHuman*>(v.get()));
      }
    }
    pooled_ = true;
  }
  if (next_ < free_.size()) {
    VertexHuman* h = free_[next_++];
    h->Set(position.x(), position.y(), person_id, time, sample);
    return h;
  }
  return graph_->AddVertex<VertexHuman>(position.x(), position.y(), person_id,
                                        time, sample);
}

void AddSocialTermEdges(const SocialScene& scene,
                        const std::vector<const SocialTerm*>& terms,
                        Graph* graph, const std::vector<VertexPose*>& poses,
                        const std::vector<VertexTimeDiff*>& time_diffs,
                        double weight_multiplier) {
  const int n = static_cast<int>(poses.size());
  if (n < 3 || terms.empty()) return;
  CHECK_EQ(time_diffs.size() + 1, poses.size());
  TermGraph sink(graph, weight_multiplier);
  const size_t num_people = scene.people_in_edges ? scene.people.size() : 0;
  double time = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    time += time_diffs[i - 1]->dt();
    if (time > scene.horizon) break;
    TermPose pose;
    pose.index = i;
    pose.time = time;
    pose.vertex = poses[i];
    pose.position = poses[i]->position();
    const double dt = std::max(time_diffs[i]->dt(), 1e-3);
    pose.velocity = (poses[i + 1]->position() - pose.position) / dt;
    for (const SocialTerm* term : terms) term->AddForPose(scene, pose, &sink);
    for (size_t j = 0; j < num_people; ++j) {
      const PredictedPerson& p = scene.people[j];
      TermPerson person(&p, static_cast<int>(j), scene.SamplesOf(p), time);
      for (const SocialTerm* term : terms) {
        term->AddForPerson(scene, pose, &person, &sink);
      }
    }
  }
}

}  // namespace mpteb
