#include "planners/visibility_graph.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "planners/h_signature.h"

namespace mpteb {
namespace {

const Eigen::Vector2d kStart(0.0, 0.0);
const Eigen::Vector2d kGoal(10.0, 0.0);

VisibilityGraphOptions Inflation(double inflation) {
  VisibilityGraphOptions options;
  options.inflation = inflation;
  return options;
}

// y where the path crosses the vertical line x (the first crossing), NaN if
// it does not.
double CrossingY(const ClassPath& path, double x) {
  for (size_t i = 0; i + 1 < path.points.size(); ++i) {
    const Eigen::Vector2d& a = path.points[i];
    const Eigen::Vector2d& b = path.points[i + 1];
    if ((a.x() - x) * (b.x() - x) <= 0.0 && a.x() != b.x()) {
      const double s = (x - a.x()) / (b.x() - a.x());
      return a.y() + s * (b.y() - a.y());
    }
  }
  return std::nan("");
}

void ExpectPathsValid(const VisibilityGraph& graph,
                      const std::vector<ClassPath>& paths) {
  for (const ClassPath& path : paths) {
    ASSERT_GE(path.points.size(), 2u);
    EXPECT_EQ(path.points.front(), graph.node(VisibilityGraph::kStart));
    EXPECT_EQ(path.points.back(), graph.node(VisibilityGraph::kGoal));
    double length = 0.0;
    for (size_t i = 0; i + 1 < path.points.size(); ++i) {
      EXPECT_TRUE(graph.SegmentIsFree(path.points[i], path.points[i + 1]));
      length += (path.points[i + 1] - path.points[i]).norm();
    }
    EXPECT_NEAR(length, path.length, 1e-9);
    // The search's incremental signature equals the path's own.
    EXPECT_EQ(ComputeHSignature(path.points, graph.charges()), path.signature);
  }
  for (size_t i = 0; i < paths.size(); ++i) {
    for (size_t j = i + 1; j < paths.size(); ++j) {
      EXPECT_NE(paths[i].signature, paths[j].signature) << i << " " << j;
    }
    if (i > 0) {
      EXPECT_LE(paths[i - 1].length, paths[i].length + 1e-9);
    }
  }
}

TEST(HSignature, CrossingIsExactlyAntisymmetric) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d a(u(rng), u(rng));
    const Eigen::Vector2d b(u(rng), u(rng));
    // Every 4th charge exactly on the segment, where rounding decides.
    const double s = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    const Eigen::Vector2d c =
        i % 4 == 0 ? Eigen::Vector2d(a + s * (b - a))
                   : Eigen::Vector2d(u(rng), u(rng));
    EXPECT_EQ(WindingCrossing(a, b, c), -WindingCrossing(b, a, c));
  }
}

TEST(HSignature, SidesOfAPointDifferByOne) {
  const std::vector<Eigen::Vector2d> charges = {{5.0, 0.0}, {5.0, 3.0}};
  const std::vector<Eigen::Vector2d> above = {kStart, {5.0, 1.0}, kGoal};
  const std::vector<Eigen::Vector2d> below = {kStart, {5.0, -1.0}, kGoal};
  const std::vector<Eigen::Vector2d> straight = {kStart, kGoal};
  const HSignature a = ComputeHSignature(above, charges);
  const HSignature b = ComputeHSignature(below, charges);
  EXPECT_EQ(std::abs(a[0] - b[0]), 1);
  // The far charge is on the same side for both paths.
  EXPECT_EQ(a[1], 0);
  EXPECT_EQ(b[1], 0);
  EXPECT_EQ(ComputeHSignature({kStart, {5.0, 1.0}, kGoal}, {{5.0, -2.0}}),
            HSignature{0});
  EXPECT_EQ(ComputeHSignature(straight, {{5.0, 1.0}}), HSignature{0});
  // Going around the charge once more changes its entry by one.
  const std::vector<Eigen::Vector2d> loop = {
      kStart, {5.0, 1.0}, {6.0, 0.0}, {5.0, -1.0}, {4.0, 0.0},
      {5.0, 1.0}, kGoal};
  EXPECT_EQ(std::abs(ComputeHSignature(loop, charges)[0] - a[0]), 1);
  const std::vector<double> angles = WindingAngles(above, charges);
  EXPECT_NEAR(std::abs(angles[0]), M_PI, 1e-12);
}

TEST(VisibilityGraph, NoObstaclesGivesTheStraightLine) {
  const VisibilityGraph graph({}, kStart, kGoal);
  EXPECT_EQ(graph.NumNodes(), 2);
  EXPECT_EQ(graph.NumArcs(), 1);
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].points.size(), 2u);
  EXPECT_NEAR(paths[0].length, 10.0, 1e-12);
  EXPECT_TRUE(paths[0].signature.empty());
}

TEST(VisibilityGraph, OneObstacleOnTheLineGivesLeftAndRight) {
  const VisibilityGraph graph({Obstacle::Point(5.0, 0.0)}, kStart, kGoal,
                              Inflation(0.5));
  ASSERT_EQ(graph.regions().size(), 1u);
  EXPECT_EQ(graph.regions()[0].outer.size(), 8u);
  EXPECT_FALSE(graph.SegmentIsFree(kStart, kGoal));
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_EQ(paths.size(), 2u);
  ExpectPathsValid(graph, paths);
  const double y0 = CrossingY(paths[0], 5.0);
  const double y1 = CrossingY(paths[1], 5.0);
  EXPECT_GT(std::abs(y0), 0.5);
  EXPECT_GT(std::abs(y1), 0.5);
  EXPECT_LT(y0 * y1, 0.0);  // one above, one below
  // Mirror images: the same length.
  EXPECT_NEAR(paths[0].length, paths[1].length, 1e-6);
  EXPECT_LT(paths[0].length, 10.2);
}

TEST(VisibilityGraph, TwoObstaclesSideBySideGiveThreeClasses) {
  // 2 m apart: 0.9 m between the inflated polygons.
  const VisibilityGraph graph(
      {Obstacle::Point(5.0, 1.0), Obstacle::Point(5.0, -1.0)}, kStart, kGoal,
      Inflation(0.5));
  EXPECT_EQ(graph.regions().size(), 2u);
  EXPECT_FALSE(graph.used_union());
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_EQ(paths.size(), 3u);
  ExpectPathsValid(graph, paths);
  // The shortest goes straight between them; the others around both.
  EXPECT_NEAR(paths[0].length, 10.0, 1e-3);
  EXPECT_NEAR(CrossingY(paths[0], 5.0), 0.0, 1e-3);
  const double y1 = CrossingY(paths[1], 5.0);
  const double y2 = CrossingY(paths[2], 5.0);
  EXPECT_GT(std::abs(y1), 1.5);
  EXPECT_GT(std::abs(y2), 1.5);
  EXPECT_LT(y1 * y2, 0.0);
}

TEST(VisibilityGraph, WallWithAGapGivesThroughAndAround) {
  // Wall x = 5 from y = 0.8 to 4 and from -0.8 to -4: a 1.6 m gap, 0.5 m
  // wide once inflated.
  const VisibilityGraph graph({Obstacle::Segment(5.0, 0.8, 5.0, 4.0),
                               Obstacle::Segment(5.0, -0.8, 5.0, -4.0)},
                              kStart, kGoal, Inflation(0.5));
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_EQ(paths.size(), 3u);
  ExpectPathsValid(graph, paths);
  int through = 0, above = 0, below = 0;
  for (const ClassPath& path : paths) {
    const double y = CrossingY(path, 5.0);
    if (std::abs(y) < 0.8) ++through;
    if (y > 4.0) ++above;
    if (y < -4.0) ++below;
  }
  EXPECT_EQ(through, 1);
  EXPECT_EQ(above, 1);
  EXPECT_EQ(below, 1);
  EXPECT_LT(std::abs(CrossingY(paths[0], 5.0)), 0.8);  // the shortest
}

TEST(VisibilityGraph, OverlappingObstaclesMergeAndCloseTheGap) {
  // 0.9 m apart: the 0.5 m inflations overlap.
  const VisibilityGraph graph(
      {Obstacle::Point(5.0, 0.45), Obstacle::Point(5.0, -0.45)}, kStart,
      kGoal, Inflation(0.5));
  EXPECT_TRUE(graph.used_union());
  ASSERT_EQ(graph.regions().size(), 1u);
  EXPECT_EQ(graph.regions()[0].obstacles.size(), 2u);
  EXPECT_FALSE(graph.SegmentIsFree({5.0, -3.0}, {5.0, 3.0}));
  EXPECT_FALSE(graph.PointIsFree({5.0, 0.0}));
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_EQ(paths.size(), 2u);
  ExpectPathsValid(graph, paths);
  for (const ClassPath& path : paths) {
    EXPECT_GT(std::abs(CrossingY(path, 5.0)), 0.9);
  }
}

TEST(VisibilityGraph, PersonInflationOpensAGapBesideAPerson) {
  // A wall along y = -1.0 (inflated by 0.35 m: blocked below about -0.65)
  // and a person (a circle with an id) at (5, 0.3), 1.0 m from the wall
  // surface to surface.  Inflated by 1.0 m the person closes the gap; by
  // 0.25 m they block only down to about -0.3 (the polygons overshoot the
  // disc by up to 8%), which leaves a channel around y = -0.45.
  Obstacle person = Obstacle::Circle(5.0, 0.3, 0.3);
  person.id = 7;
  const Obstacles obstacles = {Obstacle::Segment(-1.0, -1.0, 11.0, -1.0),
                               person};
  VisibilityGraphOptions options = Inflation(0.35);
  options.person_inflation = 1.0;
  const VisibilityGraph closed(obstacles, kStart, kGoal, options);
  EXPECT_FALSE(closed.PointIsFree({5.0, -0.45}));
  for (const ClassPath& path : FindClassPaths(closed, 5)) {
    EXPECT_GT(CrossingY(path, 5.0), 0.3) << "passes below the person";
  }
  options.person_inflation = 0.25;
  const VisibilityGraph open(obstacles, kStart, kGoal, options);
  EXPECT_TRUE(open.PointIsFree({5.0, -0.45}));
  const std::vector<ClassPath> paths = FindClassPaths(open, 5);
  ExpectPathsValid(open, paths);
  int below = 0;
  for (const ClassPath& path : paths) {
    if (CrossingY(path, 5.0) < 0.3) ++below;
  }
  EXPECT_EQ(below, 1);
  // Negative: people get `inflation` like everything else (0.35 leaves the
  // channel open too); the wall is inflated by 0.35 in every case.
  options.person_inflation = -1.0;
  const VisibilityGraph same(obstacles, kStart, kGoal, options);
  EXPECT_TRUE(same.PointIsFree({5.0, -0.5}));
  EXPECT_FALSE(same.PointIsFree({5.0, -0.7}));
}

TEST(VisibilityGraph, ExactlyTouchingObstaclesMerge) {
  // Inflated discs touch at (5, 0): a zero-width gap is no gap.
  const VisibilityGraph graph(
      {Obstacle::Circle(5.0, 0.6, 0.1), Obstacle::Circle(5.0, -0.6, 0.1)},
      kStart, kGoal, Inflation(0.5));
  ASSERT_EQ(graph.regions().size(), 1u);
  EXPECT_TRUE(graph.regions()[0].holes.empty());
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_EQ(paths.size(), 2u);
  ExpectPathsValid(graph, paths);
  for (const ClassPath& path : paths) {
    EXPECT_GT(std::abs(CrossingY(path, 5.0)), 1.0);
  }
}

TEST(VisibilityGraph, WalledInGoalHasNoClass) {
  // A ring of points around the goal whose inflations overlap.
  Obstacles ring;
  for (int k = 0; k < 12; ++k) {
    const double a = k * 2.0 * M_PI / 12;
    ring.push_back(Obstacle::Point(10.0 + 1.5 * std::cos(a), 1.5 * std::sin(a)));
  }
  const VisibilityGraph graph(ring, kStart, kGoal, Inflation(0.5));
  ASSERT_EQ(graph.regions().size(), 1u);
  EXPECT_EQ(graph.regions()[0].holes.size(), 1u);
  EXPECT_TRUE(graph.goal_free());
  EXPECT_TRUE(FindClassPaths(graph, 5).empty());
}

TEST(VisibilityGraph, StartInsideAnInflationShrinksIt) {
  // 0.3 m from the start, inflation 0.5.
  const VisibilityGraph graph({Obstacle::Point(0.3, 0.0)}, kStart, kGoal,
                              Inflation(0.5));
  ASSERT_EQ(graph.inflation().size(), 1u);
  EXPECT_GT(graph.inflation()[0], 0.0);
  EXPECT_LT(graph.inflation()[0], 0.15 + 1e-9);
  EXPECT_TRUE(graph.start_free());
  EXPECT_EQ(graph.charges().size(), 1u);
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  EXPECT_EQ(paths.size(), 2u);
  ExpectPathsValid(graph, paths);
}

TEST(VisibilityGraph, ObstacleOnTheStartIsLeftOut) {
  const VisibilityGraph graph(
      {Obstacle::Circle(0.0, 0.0, 0.4), Obstacle::Point(5.0, 0.0)}, kStart,
      kGoal, Inflation(0.5));
  EXPECT_LT(graph.inflation()[0], 0.0);
  EXPECT_GT(graph.inflation()[1], 0.0);
  EXPECT_EQ(graph.charges().size(), 1u);
  EXPECT_EQ(graph.charge_obstacles(), std::vector<int>{1});
  EXPECT_EQ(FindClassPaths(graph, 5).size(), 2u);
}

TEST(VisibilityGraph, GoalEqualToStart) {
  const VisibilityGraph graph({Obstacle::Point(5.0, 0.0)}, kStart, kStart,
                              Inflation(0.5));
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_GE(paths.size(), 1u);
  EXPECT_NEAR(paths[0].length, 0.0, 1e-12);
  ExpectPathsValid(graph, paths);
}

TEST(VisibilityGraph, NonConvexPolygonIsInflatedWhole) {
  // A U open to the left (towards the start), its pocket 1 m wide: the
  // inflation narrows the pocket but the outside stays passable.
  const Obstacle u = Obstacle::Polygon({{4.0, 1.5},
                                        {7.0, 1.5},
                                        {7.0, -1.5},
                                        {4.0, -1.5},
                                        {4.0, -0.5},
                                        {6.0, -0.5},
                                        {6.0, 0.5},
                                        {4.0, 0.5}});
  const VisibilityGraph graph({u}, kStart, kGoal, Inflation(0.2));
  EXPECT_TRUE(graph.used_union());
  ASSERT_EQ(graph.regions().size(), 1u);
  // The pocket's middle stays free (0.5 m from the walls), the walls'
  // inflation does not.
  EXPECT_TRUE(graph.PointIsFree({5.0, 0.0}));
  EXPECT_FALSE(graph.PointIsFree({5.0, 0.65}));
  EXPECT_FALSE(graph.PointIsFree({7.15, 0.0}));
  EXPECT_TRUE(graph.PointIsFree({7.3, 0.0}));
  const std::vector<ClassPath> paths = FindClassPaths(graph, 5);
  ASSERT_EQ(paths.size(), 2u);
  ExpectPathsValid(graph, paths);
}

TEST(VisibilityGraph, RandomScenesGiveDistinctValidClasses) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(1.0, 9.0), y(-3.0, 3.0),
      r(0.05, 0.4);
  for (int scene = 0; scene < 20; ++scene) {
    Obstacles obstacles;
    for (int i = 0; i < 8; ++i) {
      if (i % 3 == 2) {
        obstacles.push_back(Obstacle::Circle(x(rng), y(rng), r(rng)));
      } else {
        obstacles.push_back(Obstacle::Point(x(rng), y(rng)));
      }
    }
    const VisibilityGraph graph(obstacles, kStart, kGoal, Inflation(0.4));
    const std::vector<ClassPath> paths = FindClassPaths(graph, 8);
    EXPECT_GE(paths.size(), 1u) << scene;
    ExpectPathsValid(graph, paths);
  }
}

}  // namespace
}  // namespace mpteb
