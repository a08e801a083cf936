#include "edges/edge_personal_space.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "ceres/cost_function.h"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

PersonalSpaceParams Heading(double heading) {
  PersonalSpaceParams params;
  params.heading = heading;
  return params;
}

// The robot's offset from the person along their heading.
double Along(const EdgeBase& edge, double heading) {
  const double* p = edge.vertex(0)->data();
  const double* h = edge.vertex(1)->data();
  return std::cos(heading) * (p[0] - h[0]) + std::sin(heading) * (p[1] - h[1]);
}

// d e / d (x, y) of the robot's position, from the autodiff Jacobian.
std::vector<double> PositionGradient(const EdgeBase& edge) {
  std::unique_ptr<ceres::CostFunction> cost = edge.MakeErrorFunction();
  const double* parameters[] = {edge.vertex(0)->data(), edge.vertex(1)->data()};
  double residual;
  double pose_jacobian[3];
  double human_jacobian[2];
  double* jacobians[] = {pose_jacobian, human_jacobian};
  EXPECT_TRUE(cost->Evaluate(parameters, &residual, jacobians));
  return {pose_jacobian[0], pose_jacobian[1]};
}

TEST(EdgePersonalSpace, NegligibleFarFromThePerson) {
  Graph graph;
  VertexHuman* person = graph.AddVertex<VertexHuman>(0.0, 0.0, 2, 1.0);
  // 20 m in front: q = 400 / (2 * 1.44) = 138.9, e = exp(-69.4) ~ 7e-31.
  // (A Gaussian has no exact zero; see the header.)
  VertexPose* pose = graph.AddVertex<VertexPose>(20.0, 0.0, 0.0);
  EdgePersonalSpace edge(pose, person, PersonalSpaceParams());
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-20));
  // 3 m to the side: q = 9 / 0.72 = 12.5, e = exp(-6.25).
  pose->Set(0.0, 3.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {std::exp(-6.25)}, 1e-15));
  EXPECT_LT(edge.ComputeError()[0], 2e-3);
}

TEST(EdgePersonalSpace, HandComputed) {
  Graph graph;
  VertexHuman* person = graph.AddVertex<VertexHuman>(0.0, 0.0, 0, 1.0);
  VertexPose* pose = graph.AddVertex<VertexPose>(1.2, 0.0, 2.0);
  EdgePersonalSpace edge(pose, person, PersonalSpaceParams());
  // Person at the origin walking +x, robot 1.2 m in front: dx = 1.2,
  // q = 1.44 / (2 * 1.2^2) = 0.5, e = exp(-0.25) = 0.7788; the cost with
  // w = 1 is 1/2 e^2 = 1/2 exp(-0.5), half the Gaussian.
  EXPECT_TRUE(testing::ErrorNear(edge, {std::exp(-0.25)}, 1e-12));
  EXPECT_NEAR(edge.Cost(), 0.5 * std::exp(-0.5), 1e-12);
  // 1.2 m behind: s_x = 0.6, q = 1.44 / 0.72 = 2, e = exp(-1): the rear is
  // tighter.
  pose->Set(-1.2, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {std::exp(-1.0)}, 1e-12));
  // (-0.6, 0.6): q = 0.36 / 0.72 + 0.36 / 0.72 = 1, e = exp(-0.5).
  pose->Set(-0.6, 0.6, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {std::exp(-0.5)}, 1e-12));
  // On the person: e = 1.
  pose->Set(0.0, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {1.0}, 0.0));

  // Person at (1, 1) walking +y: the robot at (1, 2.2) is 1.2 m in front
  // (e = exp(-0.25)), at (2.2, 1) 1.2 m to their right (dy = -1.2, q = 2,
  // e = exp(-1)).
  person->set_estimate({1.0, 1.0});
  EdgePersonalSpace north(pose, person, Heading(M_PI / 2.0));
  pose->Set(1.0, 2.2, 0.0);
  EXPECT_TRUE(testing::ErrorNear(north, {std::exp(-0.25)}, 1e-12));
  pose->Set(2.2, 1.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(north, {std::exp(-1.0)}, 1e-12));
}

TEST(EdgePersonalSpace, TheRobotsHeadingDoesNotMatter) {
  Graph graph;
  VertexHuman* person = graph.AddVertex<VertexHuman>(0.5, -0.5, 0, 1.0);
  VertexPose* pose = graph.AddVertex<VertexPose>(1.0, 0.0, 0.0);
  EdgePersonalSpace edge(pose, person, Heading(0.3));
  const std::vector<double> e = edge.ComputeError();
  pose->Set(1.0, 0.0, 2.5);
  EXPECT_EQ(edge.ComputeError(), e);
}

TEST(EdgePersonalSpace, SmoothWhereTheFrontMeetsTheRear) {
  Graph graph;
  VertexHuman* person = graph.AddVertex<VertexHuman>(0.0, 0.0, 0, 1.0);
  VertexPose* pose = graph.AddVertex<VertexPose>(1e-7, 0.5, 0.0);
  EdgePersonalSpace edge(pose, person, PersonalSpaceParams());
  // Just in front of and just behind the person's lateral axis: the same
  // value and gradient; d e / d x ~ 0 on both sides.
  const double front = edge.ComputeError()[0];
  const std::vector<double> front_gradient = PositionGradient(edge);
  pose->Set(-1e-7, 0.5, 0.0);
  const double rear = edge.ComputeError()[0];
  const std::vector<double> rear_gradient = PositionGradient(edge);
  EXPECT_NEAR(front, rear, 1e-12);
  EXPECT_NEAR(front_gradient[0], 0.0, 1e-6);
  EXPECT_NEAR(rear_gradient[0], 0.0, 1e-6);
  EXPECT_NEAR(front_gradient[1], rear_gradient[1], 1e-9);
  // Away from the axis the gradient along x does not vanish.
  pose->Set(0.6, 0.5, 0.0);
  EXPECT_LT(PositionGradient(edge)[0], -0.1);
}

TEST(EdgePersonalSpace, JacobianMatchesNumeric) {
  unsigned seed = 610;
  for (double heading : {0.0, 1.0, -2.5, M_PI}) {
    Graph graph;
    VertexPose* pose = graph.AddVertex<VertexPose>();
    VertexHuman* person = graph.AddVertex<VertexHuman>();
    EdgePersonalSpace edge(pose, person, Heading(heading));
    EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
        edge,
        [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
          testing::SamplePose(v[0], rng, 1.5);
          testing::SampleHuman(v[1], rng, 0.5);
        },
        [heading](const EdgeBase& e) {
          return testing::StencilStaysInOneRegion(e, [&](const EdgeBase& x) {
            return std::vector<int>{testing::Side(Along(x, heading), 0.0)};
          });
        },
        100, ++seed))
        << "heading " << heading;
  }
}

TEST(EdgePersonalSpace, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexHuman* person = graph.AddVertex<VertexHuman>(0.3, 0.3, 0, 1.0);
  VertexPose* pose = graph.AddVertex<VertexPose>(0.3, 0.3, M_PI);
  // On the person: e = 1, Jacobian 0.
  EdgePersonalSpace edge(pose, person, PersonalSpaceParams());
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_NEAR(PositionGradient(edge)[0], 0.0, 1e-15);
  EXPECT_NEAR(PositionGradient(edge)[1], 0.0, 1e-15);
  // The person's heading at +pi and -pi: the same error.
  pose->Set(-0.5, 0.6, -M_PI);
  EdgePersonalSpace plus(pose, person, Heading(M_PI));
  EdgePersonalSpace minus(pose, person, Heading(-M_PI));
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(plus));
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(minus));
  EXPECT_NEAR(plus.ComputeError()[0], minus.ComputeError()[0], 1e-15);
  // Facing -x the robot at x = -0.5 is 0.8 m in front: q = 0.64 / 2.88 +
  // 0.09 / 0.72.
  EXPECT_TRUE(testing::ErrorNear(
      plus, {std::exp(-0.5 * (0.64 / 2.88 + 0.09 / 0.72))}, 1e-12));
}

TEST(PersonalSpaceHeading, VelocityThenTheRobot) {
  const Eigen::Vector2d person(1.0, 1.0);
  const Eigen::Vector2d robot(1.0, 3.0);
  // Walking: the direction of the velocity.
  EXPECT_NEAR(PersonalSpaceHeading(person, {-1.0, 0.0}, robot), M_PI, 1e-15);
  EXPECT_NEAR(PersonalSpaceHeading(person, {0.5, -0.5}, robot), -M_PI / 4.0,
              1e-15);
  // Standing (0.05 m/s < 0.1): facing the robot, which is at +y.
  EXPECT_NEAR(PersonalSpaceHeading(person, {0.05, 0.0}, robot), M_PI / 2.0,
              1e-15);
  EXPECT_NEAR(PersonalSpaceHeading(person, Eigen::Vector2d::Zero(), robot),
              M_PI / 2.0, 1e-15);
  // Standing under the robot: 0.
  EXPECT_EQ(PersonalSpaceHeading(person, Eigen::Vector2d::Zero(), person), 0.0);
}

TEST(EdgePersonalSpace, BadParametersAreProgrammerErrors) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  VertexHuman* person = graph.AddVertex<VertexHuman>();
  PersonalSpaceParams flat;
  flat.sigma_side = 0.0;
  EXPECT_DEATH(EdgePersonalSpace(pose, person, flat), "sigma");
  PersonalSpaceParams lost = Heading(std::nan(""));
  EXPECT_DEATH(EdgePersonalSpace(pose, person, lost), "heading");
}

}  // namespace
}  // namespace mpteb
