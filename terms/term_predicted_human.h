#ifndef MPTEB_TERMS_TERM_PREDICTED_HUMAN_H_
#define MPTEB_TERMS_TERM_PREDICTED_HUMAN_H_

#include "Eigen/Core"
#include "edges/edge_predicted_human.h"
#include "framework/options.h"
#include "terms/social_term.h"

namespace mpteb {

// Clearance from each person's predicted positions (EdgePredictedHuman; the
// intent of the paper's eq. 6 with time-indexed predictions): on every band
// pose, one edge per person and used sample at the pose's time, each with
// its sample's share of the weight (the shares sum to 1), for samples whose
// centre is within inflation_distance + both radii + 1 m of the pose when
// the graph is built (rebuilt every outer iteration, as teb's obstacle
// association).  The clearance weight is raised by weight_adapt_factor per
// outer iteration, like teb's obstacle weights.
//
// With constant_velocity_sample, one more sample per person with samples:
// where their velocity now takes them (position + velocity * t), with
// `share` of the weight (the predictor's samples share the rest), a hedge
// against a biased predictor (paper/README.md, "Why" point 5).
class PredictedHumanTerm final : public SocialTerm {
 public:
  static constexpr char kName[] = "predicted_human";
  static constexpr char kHelp[] =
      "eq. 6: clearance from every predicted sample of every person";
  static constexpr const char* kEdgeType = EdgePredictedHuman::kName;

  struct ConstantVelocitySample {
    bool enabled = true;
    double share = 0.5;  // in (0, 1)
  };
  struct Params {
    double weight = 100.0;
    double weight_inflation = 0.5;
    double min_distance = 0.5;        // m, robot surface to person surface
    double inflation_distance = 1.0;  // m
    ConstantVelocitySample constant_velocity_sample;
  };
  static const OptionTable<Params>& Options() {
    static const auto* const sample =
        &(*new OptionTable<ConstantVelocitySample>())
             .Bool("enabled", &ConstantVelocitySample::enabled,
                   "add the constant-velocity future as one more sample")
             .Double("share", &ConstantVelocitySample::share, "", 0.01, 0.99,
                     "its share of the weight");
    static const auto* const table =
        &(*new OptionTable<Params>())
             .Positive("weight", &Params::weight, "", 1e6,
                       "w2 of eq. 6, the clearance hinge (times delta_mp)")
             .Double("weight_inflation", &Params::weight_inflation, "", 0.0,
                     1e6, "the soft hinge out to inflation_distance")
             .Double("min_distance", &Params::min_distance, "m", 0.0, 100.0,
                     "clearance wanted, robot surface to person surface")
             .Double("inflation_distance", &Params::inflation_distance, "m",
                     0.0, 100.0, "the soft hinge's reach (>= min_distance)")
             .Group("constant_velocity_sample",
                    &Params::constant_velocity_sample, sample)
             .Check([](const YamlMap& map, const Params& p) {
               if (p.inflation_distance < p.min_distance) {
                 map.Fail("inflation_distance",
                          "must be >= min_distance (" +
                              FormatOptionValue(p.min_distance) + ")");
               }
             });
    return *table;
  }

  explicit PredictedHumanTerm(const Params& params) : params_(params) {}
  const char* Name() const override { return kName; }
  bool KeepsClearOfPeople() const override { return true; }

  void Prepare(const SocialScene& scene) override {
    reach_ = scene.robot.footprint->CircumscribedRadius();
  }

  void AddForPerson(const SocialScene& scene, const TermPose& pose,
                    TermPerson* person, TermGraph* graph) const override {
    const PredictedPerson& p = person->person();
    const int samples = person->samples();
    const double time = pose.time;
    double total = 0.0;
    for (int k = 0; k < samples; ++k) {
      total += p.NumSamples() ? p.weights[k] : 1.0;
    }
    // Sample `samples`, when the hedge is on: the constant-velocity future.
    const double cv_share =
        p.NumSamples() > 0 && params_.constant_velocity_sample.enabled
            ? params_.constant_velocity_sample.share
            : 0.0;
    const int terms = cv_share > 0.0 ? samples + 1 : samples;
    for (int k = 0; k < terms; ++k) {
      const bool cv = k == samples;
      const Eigen::Vector2d q =
          cv ? Eigen::Vector2d(p.position + p.velocity * time)
             : p.PositionAt(time, k);
      if ((q - pose.position).norm() >
          params_.inflation_distance + p.radius + reach_ + 1.0) {
        continue;
      }
      PredictedHumanParams edge;
      edge.min_human_dist = params_.min_distance;
      edge.human_inflation_dist = params_.inflation_distance;
      edge.penalty_epsilon = scene.robot.penalty_epsilon;
      edge.person_radius = p.radius;
      if (cv) {
        edge.sample_weight = cv_share;
      } else {
        const double w = p.NumSamples() ? p.weights[k] : 1.0;
        edge.sample_weight = total > 0.0 ? w / total : 1.0 / samples;
        // Only with the hedge, so that without it the arithmetic stays the
        // paper's, bit for bit.
        if (cv_share > 0.0) edge.sample_weight *= 1.0 - cv_share;
      }
      VertexHuman* h = graph->Human(q, p.id, time, k);
      graph
          ->AddEdge<EdgePredictedHuman>(pose.vertex, h, scene.robot.footprint,
                                        edge)
          ->SetWeights(
              {scene.delta_mp * params_.weight * graph->weight_multiplier(),
               scene.delta_mp * params_.weight_inflation});
    }
  }

 private:
  Params params_;
  double reach_ = 0.0;  // the footprint's circumscribed radius
};

}  // namespace mpteb

#endif  // MPTEB_TERMS_TERM_PREDICTED_HUMAN_H_
