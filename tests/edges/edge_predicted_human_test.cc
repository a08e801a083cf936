#include "edges/edge_predicted_human.h"

#include <cmath>
#include <random>
#include <vector>

#include "edges/robot_footprint.h"
#include "framework/graph.h"
#include "framework/obstacles.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

// The hinges' kinks with the defaults: 0.5 + 0.05 and 1.0.
constexpr double kHardKink = 0.55;
constexpr double kSoftKink = 1.0;

TEST(EdgePredictedHuman, ZeroWhenThePersonIsFarEnough) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  // Person 2 m ahead at t = 1.2 s in sample 3: clearance 2 - 0.3 = 1.7.
  VertexHuman* human = graph.AddVertex<VertexHuman>(2.0, 0.0, 4, 1.2, 3);
  const RobotFootprint footprint = RobotFootprint::Circular(0.2);
  EdgePredictedHuman edge(pose, human, &footprint, PredictedHumanParams());
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  // Clearance 1.6 - 0.2 - 0.3 = 1.1, just beyond the soft kink: zero; at
  // 1.4 - 0.5 = 0.9 inside it: not.
  human->set_estimate({0.0, 1.6});
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  human->set_estimate({0.0, 1.4});
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.1}, 1e-12));
}

TEST(EdgePredictedHuman, HandComputed) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* human = graph.AddVertex<VertexHuman>(0.6, 0.8, 0, 1.0);
  const RobotFootprint point = RobotFootprint::Point();
  EdgePredictedHuman edge(pose, human, &point, PredictedHumanParams());
  // Point robot, person centre 1.0 away: d = 1.0 - 0.3 = 0.7;
  // e = {max(0, 0.55 - 0.7), 1.0 - 0.7} = {0, 0.3}.
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.3}, 1e-12));
  // Person at (0.6, 0): d = 0.3, e = {0.55 - 0.3, 1.0 - 0.3}.
  human->set_estimate({0.6, 0.0});
  EXPECT_TRUE(testing::ErrorNear(edge, {0.25, 0.7}, 1e-12));
  // The same relative placement elsewhere: robot (1, 1), person (1.6, 1).
  pose->Set(1.0, 1.0, 0.3);
  human->set_estimate({1.6, 1.0});
  EXPECT_TRUE(testing::ErrorNear(edge, {0.25, 0.7}, 1e-12));

  // Circular robot r = 0.2 at the origin, person at (0.8, 0.6) (centre 1.0
  // away): d = 1.0 - 0.2 - 0.3 = 0.5, e = {0.05, 0.5}.
  pose->Set(0.0, 0.0, 0.0);
  human->set_estimate({0.8, 0.6});
  const RobotFootprint circle = RobotFootprint::Circular(0.2);
  EdgePredictedHuman round(pose, human, &circle, PredictedHumanParams());
  EXPECT_TRUE(testing::ErrorNear(round, {0.05, 0.5}, 1e-12));

  // The 0.6 x 0.4 rectangle, person at (1, 0): facing it (theta = 0) the
  // front edge is at x = 0.3, d = 1.0 - 0.3 - 0.3 = 0.4, e = {0.15, 0.6};
  // turned by pi/2 the side at x = 0.2 faces it, d = 0.5, e = {0.05, 0.5}.
  const RobotFootprint box = RobotFootprint::Polygon(
      {{0.3, 0.2}, {-0.3, 0.2}, {-0.3, -0.2}, {0.3, -0.2}});
  human->set_estimate({1.0, 0.0});
  EdgePredictedHuman boxed(pose, human, &box, PredictedHumanParams());
  EXPECT_TRUE(testing::ErrorNear(boxed, {0.15, 0.6}, 1e-12));
  pose->Set(0.0, 0.0, M_PI / 2.0);
  EXPECT_TRUE(testing::ErrorNear(boxed, {0.05, 0.5}, 1e-12));
}

TEST(EdgePredictedHuman, SampleWeightScalesTheCostLinearly) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* human = graph.AddVertex<VertexHuman>(0.6, 0.0, 0, 1.0, 1);
  const RobotFootprint point = RobotFootprint::Point();
  EdgePredictedHuman unit(pose, human, &point, PredictedHumanParams());
  // Unit sample weight: e = {0.25, 0.7}, cost 1/2 (0.0625 + 0.49).
  const double unit_cost = unit.Cost();
  EXPECT_NEAR(unit_cost, 0.5 * (0.0625 + 0.49), 1e-12);
  for (double w : {0.0, 0.25, 0.5, 2.0}) {
    PredictedHumanParams params;
    params.sample_weight = w;
    EdgePredictedHuman edge(pose, human, &point, params);
    EXPECT_NEAR(edge.Cost(), w * unit_cost, 1e-12) << "w = " << w;
    // The residuals by sqrt(w).
    EXPECT_TRUE(testing::ErrorNear(
        edge, {std::sqrt(w) * 0.25, std::sqrt(w) * 0.7}, 1e-12))
        << "w = " << w;
  }
  // Four samples of weight 1/4 at the same place add up to one of weight 1:
  // the expectation.
  PredictedHumanParams quarter;
  quarter.sample_weight = 0.25;
  EdgePredictedHuman q(pose, human, &point, quarter);
  EXPECT_NEAR(4.0 * q.Cost(), unit_cost, 1e-12);
}

TEST(EdgePredictedHuman, PushesAwayFromThePerson) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* human = graph.AddVertex<VertexHuman>(0.7, 0.0, 0, 1.0);
  const RobotFootprint footprint = RobotFootprint::Circular(0.2);
  EdgePredictedHuman edge(pose, human, &footprint, PredictedHumanParams());
  const double close = edge.Cost();
  EXPECT_GT(close, 0.0);
  pose->Set(0.0, 0.2, 0.0);  // sideways, away
  EXPECT_LT(edge.Cost(), close);
  pose->Set(0.2, 0.0, 0.0);  // towards the person
  EXPECT_GT(edge.Cost(), close);
}

TEST(EdgePredictedHuman, JacobianMatchesNumericForEveryFootprint) {
  unsigned seed = 410;
  for (const auto& f : testing::TestFootprints()) {
    for (double radius : {0.0, 0.3}) {
      Graph graph;
      VertexPose* pose = graph.AddVertex<VertexPose>();
      VertexHuman* human = graph.AddVertex<VertexHuman>();
      PredictedHumanParams params;
      params.person_radius = radius;
      params.sample_weight = 0.4;
      EdgePredictedHuman edge(pose, human, &f.footprint, params);
      // The person as the obstacle the footprint helpers of the test util
      // understand.
      auto person_at = [radius](const double* h) {
        return radius > 0.0 ? Obstacle::Circle(h[0], h[1], radius)
                            : Obstacle::Point(h[0], h[1]);
      };
      EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
          edge,
          [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
            std::uniform_real_distribution<double> offset(-1.5, 1.5);
            testing::SampleHuman(v[1], rng, 1.0);
            testing::SamplePose(v[0], rng);
            v[0]->data()[0] = v[1]->data()[0] + offset(*rng);
            v[0]->data()[1] = v[1]->data()[1] + offset(*rng);
          },
          [&](const EdgeBase& e) {
            const double* p = e.vertex(0)->data();
            const Obstacle person = person_at(e.vertex(1)->data());
            if (f.footprint.Distance(p[0], p[1], p[2], person) < 0.1) {
              return false;
            }
            return testing::StencilStaysInOneRegion(e, [&](const EdgeBase& x) {
              const double* q = x.vertex(0)->data();
              const Obstacle o = person_at(x.vertex(1)->data());
              std::vector<int> regions =
                  testing::FootprintFeatureRegions(f.footprint, o, q, 0.0);
              const double d = f.footprint.Distance(q[0], q[1], q[2], o);
              regions.push_back(testing::Side(d, kHardKink));
              regions.push_back(testing::Side(d, kSoftKink));
              return regions;
            });
          },
          100, ++seed))
          << f.name << " radius " << radius;
    }
  }
}

TEST(EdgePredictedHuman, HandWrittenJacobiansEqualAutodiff) {
  // The point and circular footprints take the hand-written path; the
  // others autodiff.  Points within 2 m of the person (both hinges active,
  // one, or none) and, for SafeNorm's quadratic branch, on the person.
  unsigned seed = 470;
  for (const auto& f : testing::TestFootprints()) {
    const bool analytic = f.footprint.type == RobotFootprint::Type::kPoint ||
                          f.footprint.type == RobotFootprint::Type::kCircular;
    for (double radius : {0.0, 0.3}) {
      for (double weight : {1.0, 1.0 / 3.0, 0.0}) {
        Graph graph;
        VertexPose* pose = graph.AddVertex<VertexPose>();
        VertexHuman* human = graph.AddVertex<VertexHuman>(1.0, -0.5, 0, 1.0);
        PredictedHumanParams params;
        params.person_radius = radius;
        params.sample_weight = weight;
        EdgePredictedHuman edge(pose, human, &f.footprint, params);
        edge.SetWeights({50.0, 2.0});
        EXPECT_TRUE(edge.HasAnalyticJacobian());
        if (!analytic) {
          EXPECT_FALSE(edge.functor().AnalyticJacobianApplies()) << f.name;
          continue;
        }
        EXPECT_TRUE(edge.functor().AnalyticJacobianApplies()) << f.name;
        auto near_person = [](const std::vector<VertexBase*>& v,
                              std::mt19937* rng) {
          std::uniform_real_distribution<double> u(-2.0, 2.0);
          testing::SampleHuman(v[1], rng);
          const double* h = v[1]->data();
          static_cast<VertexPose*>(v[0])->Set(h[0] + u(*rng), h[1] + u(*rng),
                                              u(*rng));
        };
        EXPECT_TRUE(testing::AnalyticJacobianEqualsAutodiffAtRandomPoints(
            edge, near_person, 200, seed++))
            << f.name << " radius " << radius << " weight " << weight;
        // On the person, and a hair off it: SafeNorm's quadratic branch.
        for (double offset : {0.0, 1e-12, -3e-10}) {
          pose->Set(1.0 + offset, -0.5 - offset, 0.3);
          EXPECT_TRUE(testing::AnalyticJacobianEqualsAutodiff(edge))
              << f.name << " offset " << offset;
        }
      }
    }
  }
}

TEST(EdgePredictedHuman, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(1.0, -1.0, M_PI);
  VertexHuman* human = graph.AddVertex<VertexHuman>(1.0, -1.0, 0, 0.0);
  for (const auto& f : testing::TestFootprints()) {
    for (double radius : {0.0, 0.3}) {
      PredictedHumanParams params;
      params.person_radius = radius;
      EdgePredictedHuman edge(pose, human, &f.footprint, params);
      // The robot's centre on the person's, heading at +pi and -pi.
      pose->set_estimate({1.0, -1.0, M_PI});
      EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge)) << f.name;
      const std::vector<double> at_plus_pi = edge.ComputeError();
      pose->set_estimate({1.0, -1.0, -M_PI});
      EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge)) << f.name;
      const std::vector<double> at_minus_pi = edge.ComputeError();
      for (size_t i = 0; i < at_plus_pi.size(); ++i) {
        EXPECT_NEAR(at_plus_pi[i], at_minus_pi[i], 1e-12) << f.name;
      }
    }
  }
  // Point robot on a person of radius 0.3: d = -0.3 (signed, so the band
  // is pushed out), e = {0.55 + 0.3, 1.0 + 0.3}.
  const RobotFootprint point = RobotFootprint::Point();
  EdgePredictedHuman on(pose, human, &point, PredictedHumanParams());
  EXPECT_TRUE(testing::ErrorNear(on, {0.85, 1.3}, 1e-8));
}

TEST(EdgePredictedHuman, BadArgumentsAreProgrammerErrors) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  VertexHuman* human = graph.AddVertex<VertexHuman>();
  const RobotFootprint point = RobotFootprint::Point();
  EXPECT_DEATH(EdgePredictedHuman(pose, human, nullptr, PredictedHumanParams()),
               "footprint");
  PredictedHumanParams negative_weight;
  negative_weight.sample_weight = -0.5;
  EXPECT_DEATH(EdgePredictedHuman(pose, human, &point, negative_weight),
               "sample_weight");
  PredictedHumanParams negative_radius;
  negative_radius.person_radius = -0.1;
  EXPECT_DEATH(EdgePredictedHuman(pose, human, &point, negative_radius),
               "person_radius");
}

TEST(EdgePredictedHuman, LinearizeSkipsOnlyAtRest) {
  unsigned seed = 420;
  for (const auto& f : testing::TestFootprints()) {
    Graph graph;
    VertexPose* pose = graph.AddVertex<VertexPose>();
    VertexHuman* human = graph.AddVertex<VertexHuman>();
    PredictedHumanParams params;
    params.person_radius = 0.3;
    params.sample_weight = 0.4;
    EdgePredictedHuman edge(pose, human, &f.footprint, params);
    EXPECT_TRUE(testing::HingeSkipIsExact(
        edge,
        [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
          std::uniform_real_distribution<double> offset(-2.5, 2.5);
          testing::SampleHuman(v[1], rng, 1.0);
          testing::SamplePose(v[0], rng);
          v[0]->data()[0] = v[1]->data()[0] + offset(*rng);
          v[0]->data()[1] = v[1]->data()[1] + offset(*rng);
        },
        100, ++seed))
        << f.name;
  }
}

}  // namespace
}  // namespace mpteb
