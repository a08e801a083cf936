#include "agents/social_force.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace mpteb {
namespace agents {
namespace {

TEST(SocialForceTest, MoussaidForceBrakesAndTurnsRightHeadOn) {
  MoussaidParams params;
  // Other person straight ahead (+x), approaching: relative velocity +x.
  const Eigen::Vector2d f = MoussaidForce(params, Eigen::Vector2d(1, 0), 2.0,
                                          Eigen::Vector2d(2.4, 0));
  EXPECT_LT(f.x(), 0.0);  // brakes
  EXPECT_LT(f.y(), 0.0);  // turns right (tie broken to the right)
  // Other slightly to the left: pushed to the right, more than straight on.
  const Eigen::Vector2d g =
      MoussaidForce(params, Eigen::Vector2d(1, 0.1).normalized(), 2.0,
                    Eigen::Vector2d(2.4, 0));
  EXPECT_LT(g.y(), 0.0);
  // Other slightly to the right: pushed to the left.
  const Eigen::Vector2d h =
      MoussaidForce(params, Eigen::Vector2d(1, -0.1).normalized(), 2.0,
                    Eigen::Vector2d(2.4, 0));
  EXPECT_GT(h.y(), 0.0);
  // Decays with distance.
  const Eigen::Vector2d far = MoussaidForce(params, Eigen::Vector2d(1, 0), 6.0,
                                            Eigen::Vector2d(2.4, 0));
  EXPECT_LT(far.norm(), 0.5 * f.norm());
}

TEST(SocialForceTest, DistanceToContactIsTheWalkBeforeTouching) {
  const Eigen::Vector2d origin(0.0, 0.0);
  const Eigen::Vector2d x(1.0, 0.0);
  const Eigen::Vector2d still(0.0, 0.0);
  // A standing body 2 m ahead: touch after 2 - 0.6 m.
  EXPECT_NEAR(DistanceToContact(origin, x, 1.0, 0.3, {2.0, 0.0}, still, 0.3),
              1.4, 1e-12);
  // Coming toward at 1 m/s: closing at 2 m/s, 0.7 s, 0.7 m walked.
  EXPECT_NEAR(
      DistanceToContact(origin, x, 1.0, 0.3, {2.0, 0.0}, {-1.0, 0.0}, 0.3), 0.7,
      1e-12);
  // Off to the side by 0.4 m: touch where the lateral gap is 0.6 m,
  // sqrt(0.6^2 - 0.4^2) short of its centre.
  EXPECT_NEAR(DistanceToContact(origin, x, 1.0, 0.3, {2.0, 0.4}, still, 0.3),
              2.0 - std::sqrt(0.36 - 0.16), 1e-12);
  // Passing 0.7 m to the side, walking away, or faster ahead: never.
  EXPECT_TRUE(std::isinf(
      DistanceToContact(origin, x, 1.0, 0.3, {2.0, 0.7}, still, 0.3)));
  EXPECT_TRUE(std::isinf(
      DistanceToContact(origin, x, 1.0, 0.3, {-2.0, 0.0}, still, 0.3)));
  EXPECT_TRUE(std::isinf(
      DistanceToContact(origin, x, 1.0, 0.3, {2.0, 0.0}, {1.5, 0.0}, 0.3)));
  // Overlapping: 0 when closing, never when parting.
  EXPECT_EQ(DistanceToContact(origin, x, 1.0, 0.3, {0.5, 0.0}, still, 0.3),
            0.0);
  EXPECT_TRUE(std::isinf(
      DistanceToContact(origin, -x, 1.0, 0.3, {0.5, 0.0}, still, 0.3)));
  // Degenerate: no speed, same place.
  EXPECT_TRUE(std::isinf(
      DistanceToContact(origin, x, 0.0, 0.3, {2.0, 0.0}, still, 0.3)));
  EXPECT_FALSE(
      std::isnan(DistanceToContact(origin, x, 1.0, 0.3, origin, still, 0.3)));
}

// A body at rest with another coming head-on: the approach is scaled to
// keep 0.5 s before contact; a body to the side is grazed: only the part
// toward it is slowed.
TEST(SocialForceTest, SlowForBodiesSlowsTheApproachAndKeepsTheSide) {
  struct Other {
    Eigen::Vector2d position, velocity;
    double radius;
  };
  auto slow = [](const Eigen::Vector2d& wanted,
                 const std::vector<Other>& others) {
    return SlowForBodies(Eigen::Vector2d::Zero(), 0.3, wanted, 0.5,
                         [&](const auto& consider) {
                           for (const Other& o : others) {
                             consider(o.position, o.velocity, o.radius);
                           }
                         });
  };
  // Nothing near: unchanged.
  EXPECT_EQ(slow({1.0, 0.0}, {}), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(slow({1.0, 0.0}, {{{5.0, 0.0}, {0.0, 0.0}, 0.3}}),
            Eigen::Vector2d(1.0, 0.0));
  // A standing body 1 m ahead: touch after 0.4 m; at most 0.4 / 0.5 m/s.
  const Eigen::Vector2d head_on =
      slow({1.0, 0.0}, {{{1.0, 0.0}, {0.0, 0.0}, 0.3}});
  EXPECT_NEAR(head_on.x(), 0.8, 1e-12);
  EXPECT_NEAR(head_on.y(), 0.0, 1e-12);
  // Off to the side by 0.5 m, 0.7 m ahead: slowed toward it, the sideways
  // part of the slowed velocity points away from it.
  const Eigen::Vector2d graze =
      slow({1.3, 0.0}, {{{0.7, 0.5}, {0.0, 0.0}, 0.3}});
  EXPECT_LT(graze.norm(), 1.3);
  EXPECT_LT(graze.y(), 0.0);
  EXPECT_GT(graze.x(), 0.0);
  // Touching and closing: the approach goes to zero, the slide stays.
  const Eigen::Vector2d touching =
      slow({1.0, 1.0}, {{{0.6, 0.0}, {0.0, 0.0}, 0.3}});
  EXPECT_NEAR(touching.x(), 0.0, 1e-12);
  EXPECT_NEAR(touching.y(), 1.0, 1e-12);
  // Zero wanted speed: zero.
  EXPECT_EQ(slow({0.0, 0.0}, {{{0.6, 0.0}, {0.0, 0.0}, 0.3}}),
            Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace agents
}  // namespace mpteb
