#include "edges/robot_footprint.h"

#include <cmath>
#include <random>
#include <vector>

#include "ceres/jet.h"
#include "gtest/gtest.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

using testing::TestFootprints;
using testing::TestObstacles;

// Expected clearances of TestFootprints() (rows: point, circular r 0.2, two
// circles, rectangle) at pose (0, 0, 0) from TestObstacles() (columns: point
// at (1, 0), circle r 0.3 at (1, 0), segment x = 1, square x in [1, 2]).
//  - point robot: 1, 1 - 0.3, 1, 1.
//  - circular: each minus 0.2.
//  - two circles: the front circle (centre (0.3, 0), r 0.2) is the closer:
//    1 - 0.3 - 0.2 = 0.5 (the rear one: 1 + 0.1 - 0.25 = 0.85); 0.5 - 0.3
//    for the circle obstacle.
//  - rectangle: its front edge is at x = 0.3: 0.7, 0.7 - 0.3, 0.7, 0.7.
constexpr double kExpected[4][4] = {
    {1.0, 0.7, 1.0, 1.0},
    {0.8, 0.5, 0.8, 0.8},
    {0.5, 0.2, 0.5, 0.5},
    {0.7, 0.4, 0.7, 0.7},
};

TEST(RobotFootprint, EveryFootprintAgainstEveryObstacleAtTheOrigin) {
  const auto footprints = TestFootprints();
  const auto obstacles = TestObstacles();
  for (size_t f = 0; f < footprints.size(); ++f) {
    for (size_t o = 0; o < obstacles.size(); ++o) {
      EXPECT_NEAR(footprints[f].footprint.Distance(0.0, 0.0, 0.0,
                                                   obstacles[o].obstacle),
                  kExpected[f][o], 1e-12)
          << footprints[f].name << " vs " << obstacles[o].name;
    }
  }
}

TEST(RobotFootprint, HeadingMovesTheShapedFootprints) {
  const auto footprints = TestFootprints();
  const Obstacle point = Obstacle::Point(1.0, 0.0);
  // Turned by pi, the rear circle (now centre (0.1, 0), r 0.25) is closer:
  // 0.9 - 0.25 = 0.65 (the front one: 1.3 - 0.2 = 1.1).  rear_offset is
  // positive backwards.
  EXPECT_NEAR(footprints[2].footprint.Distance(0.0, 0.0, M_PI, point), 0.65,
              1e-12);
  // Turned by pi / 2 the rectangle's front is its 0.2 half-width: 0.8.
  EXPECT_NEAR(footprints[3].footprint.Distance(0.0, 0.0, M_PI / 2, point), 0.8,
              1e-12);
  // Turned so that the corner (0.3, 0.2) points along +x, at radius
  // sqrt(0.13): 1 - sqrt(0.13) from the square x >= 1 (vertex to edge).
  const Obstacle square =
      Obstacle::Polygon({{1.0, -0.5}, {2.0, -0.5}, {2.0, 0.5}, {1.0, 0.5}});
  EXPECT_NEAR(
      footprints[3].footprint.Distance(0.0, 0.0, -std::atan2(0.2, 0.3), square),
      1.0 - std::sqrt(0.13), 1e-12);
  // The point and circular footprints ignore the heading.
  for (int f = 0; f < 2; ++f) {
    EXPECT_DOUBLE_EQ(footprints[f].footprint.Distance(0.0, 0.0, 1.0, point),
                     kExpected[f][0]);
  }
}

TEST(RobotFootprint, PolygonFeaturesBothWays) {
  const RobotFootprint rect = TestFootprints()[3].footprint;
  // Corner (0.3, 0.2) to the point (1, 1): sqrt(0.7^2 + 0.8^2).
  EXPECT_NEAR(rect.Distance(0.0, 0.0, 0.0, Obstacle::Point(1.0, 1.0)),
              std::sqrt(0.49 + 0.64), 1e-12);
  // Segment end point (0, 0.5) to the robot's top edge y = 0.2: 0.3.
  EXPECT_NEAR(
      rect.Distance(0.0, 0.0, 0.0, Obstacle::Segment(0.0, 0.5, 0.0, 1.5)), 0.3,
      1e-12);
  // Obstacle vertex (0, 0.6) of a diamond to the top edge: 0.4.
  const Obstacle diamond =
      Obstacle::Polygon({{0.0, 0.6}, {0.5, 1.1}, {0.0, 1.6}, {-0.5, 1.1}});
  EXPECT_NEAR(rect.Distance(0.0, 0.0, 0.0, diamond), 0.4, 1e-12);
  // Robot corner (0.3, 0.2) to the segment from (0.5, 0.0) to (0.5, 1.0),
  // the corner facing its interior: 0.2.
  EXPECT_NEAR(
      rect.Distance(0.0, 0.0, 0.0, Obstacle::Segment(0.5, 0.0, 0.5, 1.0)), 0.2,
      1e-12);
}

TEST(RobotFootprint, OverlapIsZeroOrMinusThePenetration) {
  const auto footprints = TestFootprints();
  const RobotFootprint& rect = footprints[3].footprint;
  // A segment crossing the rectangle with no vertex inside either shape.
  EXPECT_EQ(
      rect.Distance(0.0, 0.0, 0.0, Obstacle::Segment(0.0, -1.0, 0.0, 1.0)),
      0.0);
  // A segment wholly inside the rectangle, and a point inside it.
  EXPECT_EQ(
      rect.Distance(0.0, 0.0, 0.0, Obstacle::Segment(-0.1, 0.0, 0.1, 0.0)),
      0.0);
  EXPECT_EQ(rect.Distance(0.0, 0.0, 0.0, Obstacle::Point(0.1, 0.05)), 0.0);
  // A polygon obstacle holding the whole robot, and crossing it.
  const Obstacle big =
      Obstacle::Polygon({{-5.0, -5.0}, {5.0, -5.0}, {5.0, 5.0}, {-5.0, 5.0}});
  const Obstacle bar =
      Obstacle::Polygon({{-0.1, -1.0}, {0.1, -1.0}, {0.1, 1.0}, {-0.1, 1.0}});
  // Centres inside a polygon: 0 for the point and the polygon footprint,
  // minus the radius for circles (no polygon penetration depth).
  for (const auto& f : footprints) {
    const double expected =
        f.name == std::string("circular")
            ? -0.2
            : (f.name == std::string("two_circles") ? -0.25 : 0.0);
    EXPECT_EQ(f.footprint.Distance(0.0, 0.0, 0.3, big), expected) << f.name;
    EXPECT_EQ(f.footprint.Distance(0.0, 0.0, 0.3, bar), expected) << f.name;
  }
  // Circles overlapping a point or circle give minus the penetration: the
  // r = 0.2 circle 0.1 m from a point, 0.1 m deep.
  EXPECT_NEAR(footprints[1].footprint.Distance(0.9, 0.0, 0.0,
                                               Obstacle::Point(1.0, 0.0)),
              -0.1, 1e-12);
  // Two circles: the front one (centre 0.3, r 0.2) is 0.1 m from the centre
  // of a circle of 0.2: 0.1 - 0.2 - 0.2.
  EXPECT_NEAR(footprints[2].footprint.Distance(0.0, 0.0, 0.0,
                                               Obstacle::Circle(0.4, 0.0, 0.2)),
              -0.3, 1e-12);
  // The rectangle (x in +-0.3) and a circle of 0.2 centred 0.1 m beyond its
  // front edge: 0.1 - 0.2.
  EXPECT_NEAR(footprints[3].footprint.Distance(0.0, 0.0, 0.0,
                                               Obstacle::Circle(0.4, 0.0, 0.2)),
              -0.1, 1e-12);
}

TEST(RobotFootprint, DegenerateObstacles) {
  const auto footprints = TestFootprints();
  // The robot exactly on a point obstacle: 0 up to SafeNorm's 5e-10 floor.
  EXPECT_NEAR(footprints[0].footprint.Distance(1.0, 0.0, 0.0,
                                               Obstacle::Point(1.0, 0.0)),
              0.0, 1e-9);
  // A zero-length segment is a point.
  const Obstacle dot = Obstacle::Segment(1.0, 0.0, 1.0, 0.0);
  for (size_t f = 0; f < footprints.size(); ++f) {
    EXPECT_NEAR(footprints[f].footprint.Distance(0.0, 0.0, 0.0, dot),
                kExpected[f][0], 1e-12)
        << footprints[f].name;
  }
  // A polygon footprint's vertex exactly on a point obstacle.
  EXPECT_NEAR(footprints[3].footprint.Distance(0.0, 0.0, 0.0,
                                               Obstacle::Point(0.3, 0.2)),
              0.0, 1e-9);
}

TEST(RobotFootprint, MovingObstacleIsShiftedByVelocityTimesTime) {
  // A point starting at (2, 0) and moving at (-0.5, 0.25) m/s is at (1, 0.5)
  // after 2 s; at time 0 it is where it starts.
  Obstacle moving = Obstacle::Point(2.0, 0.0);
  moving.velocity = Eigen::Vector2d(-0.5, 0.25);
  const auto footprints = TestFootprints();
  EXPECT_NEAR(footprints[0].footprint.Distance(0.0, 0.0, 0.0, moving), 2.0,
              1e-12);
  EXPECT_NEAR(footprints[0].footprint.Distance(0.0, 0.0, 0.0, moving, 2.0),
              std::hypot(1.0, 0.5), 1e-12);
  EXPECT_NEAR(footprints[1].footprint.Distance(0.0, 0.0, 0.0, moving, 2.0),
              std::hypot(1.0, 0.5) - 0.2, 1e-12);
  // The rectangle's corner (0.3, 0.2) to (1, 0.5).
  EXPECT_NEAR(footprints[3].footprint.Distance(0.0, 0.0, 0.0, moving, 2.0),
              std::hypot(0.7, 0.3), 1e-12);
  // Every shape moves: a square arriving from x in [3, 4] at 1 m/s is at
  // x in [1, 2] after 2 s, the distances of the table's last column.
  Obstacle square =
      Obstacle::Polygon({{3.0, -0.5}, {4.0, -0.5}, {4.0, 0.5}, {3.0, 0.5}});
  square.velocity = Eigen::Vector2d(-1.0, 0.0);
  for (size_t f = 0; f < footprints.size(); ++f) {
    EXPECT_NEAR(footprints[f].footprint.Distance(0.0, 0.0, 0.0, square, 2.0),
                kExpected[f][3], 1e-12)
        << footprints[f].name;
  }
}

TEST(RobotFootprint, TemplatedAndDoubleVersionsAgree) {
  using Jet = ceres::Jet<double, 3>;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-1.0, 2.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> time(0.0, 2.0);
  for (const auto& f : TestFootprints()) {
    for (auto o : TestObstacles()) {
      o.obstacle.velocity = Eigen::Vector2d(0.3, -0.2);
      for (int trial = 0; trial < 20; ++trial) {
        const double pose[3] = {xy(rng), xy(rng), angle(rng)};
        const double t = time(rng);
        const Jet jet_pose[3] = {Jet(pose[0], 0), Jet(pose[1], 1),
                                 Jet(pose[2], 2)};
        const Jet d = f.footprint.Distance(jet_pose, o.obstacle, t);
        // Equal up to rounding: Jet divides by multiplying with the
        // reciprocal.
        EXPECT_NEAR(
            d.a, f.footprint.Distance(pose[0], pose[1], pose[2], o.obstacle, t),
            1e-14)
            << f.name << " vs " << o.name;
        EXPECT_TRUE(d.v.allFinite()) << f.name << " vs " << o.name;
      }
    }
  }
}

TEST(RobotFootprint, GradientOfAPointDistanceIsTheUnitDirection) {
  // d = |p - (1, 0)| at p = (0, 0): gradient (-1, 0, 0).
  using Jet = ceres::Jet<double, 3>;
  const Jet pose[3] = {Jet(0.0, 0), Jet(0.0, 1), Jet(0.0, 2)};
  const Jet d =
      RobotFootprint::Circular(0.2).Distance(pose, Obstacle::Point(1.0, 0.0));
  EXPECT_NEAR(d.v[0], -1.0, 1e-12);
  EXPECT_NEAR(d.v[1], 0.0, 1e-12);
  EXPECT_NEAR(d.v[2], 0.0, 1e-12);
}

TEST(RobotFootprint, InscribedAndCircumscribedRadii) {
  EXPECT_EQ(RobotFootprint::Point().InscribedRadius(), 0.0);
  EXPECT_EQ(RobotFootprint::Point().CircumscribedRadius(), 0.0);
  EXPECT_EQ(RobotFootprint::Circular(0.3).InscribedRadius(), 0.3);
  EXPECT_EQ(RobotFootprint::Circular(0.3).CircumscribedRadius(), 0.3);
  // Two circles r 0.3 at +-0.2: the union's boundary is closest to the
  // origin where the circles cross, at (0, +-sqrt(0.3^2 - 0.2^2)).
  const RobotFootprint two = RobotFootprint::TwoCircles(0.2, 0.3, 0.2, 0.3);
  EXPECT_NEAR(two.InscribedRadius(), std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(two.CircumscribedRadius(), 0.5, 1e-12);
  // One circle holds the origin with 0.25 - 0.1 to spare, the other is
  // apart: (0.3, 0.2) vs (-0.1, 0.25): 0.15; farthest: 0.3 + 0.2.
  const RobotFootprint apart = RobotFootprint::TwoCircles(0.6, 0.2, 0.1, 0.25);
  EXPECT_NEAR(apart.InscribedRadius(), 0.15, 1e-12);
  EXPECT_NEAR(apart.CircumscribedRadius(), 0.8, 1e-12);
  // Neither circle holds the origin.
  EXPECT_EQ(RobotFootprint::TwoCircles(0.5, 0.2, 0.5, 0.2).InscribedRadius(),
            0.0);
  // Rectangle 0.6 x 0.4: half-width 0.2 and half-diagonal sqrt(0.13).
  const RobotFootprint rect = TestFootprints()[3].footprint;
  EXPECT_NEAR(rect.InscribedRadius(), 0.2, 1e-9);
  EXPECT_NEAR(rect.CircumscribedRadius(), std::sqrt(0.13), 1e-12);
  // A polygon not around the origin has no inscribed disc.
  EXPECT_EQ(RobotFootprint::Polygon({{1.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}})
                .InscribedRadius(),
            0.0);
}

TEST(RobotFootprint, InvalidShapesAreProgrammerErrors) {
  EXPECT_DEATH(RobotFootprint::Circular(-0.1), "radius");
  EXPECT_DEATH(RobotFootprint::TwoCircles(0.1, -0.2, 0.1, 0.2), "front_radius");
  EXPECT_DEATH(RobotFootprint::Polygon({{0.0, 0.0}, {1.0, 0.0}}), "3 vertices");
}

}  // namespace
}  // namespace mpteb
