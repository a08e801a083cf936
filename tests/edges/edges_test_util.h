#ifndef MPTEB_TESTS_EDGES_EDGES_TEST_UTIL_H_
#define MPTEB_TESTS_EDGES_EDGES_TEST_UTIL_H_

// Helpers shared by the edge tests in this folder: the smoothness
// predicates' view of where the kit's numeric differences reach, and the
// footprints and obstacles of the footprint and obstacle edge tests.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "edges/robot_footprint.h"
#include "framework/edge.h"
#include "framework/obstacles.h"
#include "framework/vertex.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {
namespace testing {

struct NamedFootprint {
  std::string name;
  RobotFootprint footprint;
};

struct NamedObstacle {
  std::string name;
  Obstacle obstacle;
};

// One footprint of each type: r = 0.2; front circle 0.3 ahead r 0.2, rear
// circle 0.1 behind r 0.25; a 0.6 x 0.4 rectangle around the origin.
inline std::vector<NamedFootprint> TestFootprints() {
  return {
      {"point", RobotFootprint::Point()},
      {"circular", RobotFootprint::Circular(0.2)},
      {"two_circles", RobotFootprint::TwoCircles(0.3, 0.2, 0.1, 0.25)},
      {"polygon", RobotFootprint::Polygon(
                      {{0.3, 0.2}, {-0.3, 0.2}, {-0.3, -0.2}, {0.3, -0.2}})},
  };
}

// One obstacle of each type near x = 1.
inline std::vector<NamedObstacle> TestObstacles() {
  return {
      {"point", Obstacle::Point(1.0, 0.0)},
      {"circle", Obstacle::Circle(1.0, 0.0, 0.3)},
      {"segment", Obstacle::Segment(1.0, -1.0, 1.0, 1.0)},
      {"polygon",
       Obstacle::Polygon({{1.0, -0.5}, {2.0, -0.5}, {2.0, 0.5}, {1.0, 0.5}})},
  };
}

// A pose whose footprint's clearance from the test obstacles is mostly in
// (0, 1): x in [-0.2, 1.0], y in [-1, 1], any heading.
inline void SamplePoseNearObstacles(double* pose, std::mt19937* rng) {
  std::uniform_real_distribution<double> x(-0.2, 1.0);
  std::uniform_real_distribution<double> y(-1.0, 1.0);
  std::uniform_real_distribution<double> theta(-M_PI, M_PI);
  pose[0] = x(*rng);
  pose[1] = y(*rng);
  pose[2] = theta(*rng);
}

// A slow band for HingeSkipIsExact: the poses in order (any time_diff
// vertices among them drawn from [0.5, 1]), each a step of 0 to 0.35 m
// ahead of the one before along its heading, up to 0.05 m sideways, turning
// by up to 0.25 rad; the velocity and acceleration penalties of teb's
// defaults are at rest at some of these points and active at others.
inline void SampleSlowBand(const std::vector<VertexBase*>& vertices,
                           std::mt19937* rng) {
  std::uniform_real_distribution<double> ahead(0.0, 0.35), side(-0.05, 0.05),
      turn(-0.25, 0.25), dt(0.5, 1.0), start(-2.0, 2.0), heading(-M_PI, M_PI);
  const double* previous = nullptr;
  for (VertexBase* v : vertices) {
    double* x = v->data();
    if (v->Dimension() == 1) {
      x[0] = dt(*rng);
      continue;
    }
    if (previous == nullptr) {
      x[0] = start(*rng);
      x[1] = start(*rng);
      x[2] = heading(*rng);
    } else {
      const double a = ahead(*rng), b = side(*rng);
      const double c = std::cos(previous[2]), s = std::sin(previous[2]);
      x[0] = previous[0] + a * c - b * s;
      x[1] = previous[1] + a * s + b * c;
      x[2] = std::remainder(previous[2] + turn(*rng), 2.0 * M_PI);
    }
    previous = x;
  }
}

// How far the kit's numeric differences reach from a coordinate of value x.
// Ceres' Ridders differences (ceres/internal/numeric_diff.h) start from the
// step max(r, r |x|) * 2^(extrapolations / 2), r the kit's relative initial
// step 1e-3 and extrapolations Ceres' default 10, i.e. 32 max(1e-3,
// 1e-3 |x|), and halve it from there.  A kink within that reach can spoil
// the extrapolation (seen: relative errors of 0.35 with a kink 6e-3 away in
// the hinge's argument), so the smoothness predicates look this far; 1.25 is
// a safety factor.
inline double RiddersReach(double x) {
  return 1.25 * 32.0 * std::max(1e-3, 1e-3 * std::abs(x));
}

// True when check(edge) holds at every point the numeric differences start
// from: each coordinate of each vertex moved by +-RiddersReach.  The
// vertices are restored.
template <typename Check>
bool HoldsAcrossStencil(const EdgeBase& edge, const Check& check) {
  for (VertexBase* v : edge.vertices()) {
    for (int k = 0; k < v->Dimension(); ++k) {
      double& coordinate = v->data()[k];
      const double saved = coordinate;
      const double reach = RiddersReach(saved);
      bool holds = true;
      for (double sign : {-1.0, 1.0}) {
        coordinate = saved + sign * reach;
        holds = holds && check(edge);
      }
      coordinate = saved;
      if (!holds) return false;
    }
  }
  return true;
}

// True when region(edge), a list of integer codes that change only where
// the edge's error has a kink (the side of each hinge, the branch of each
// angle wrap, the closest feature of a distance), is the same at the
// vertices' values and across the stencil.
template <typename Region>
bool StencilStaysInOneRegion(const EdgeBase& edge, const Region& region) {
  const std::vector<int> centre = region(edge);
  return HoldsAcrossStencil(
      edge, [&](const EdgeBase& e) { return region(e) == centre; });
}

// fast_sigmoid(100 f) bends on the scale (1 + 100 |f|) / 100 around the
// forward projection f: true when that scale changes by less than a factor
// 1.25 across the stencil, i.e. the numeric differences' first steps do not
// span the bend.  f(edge) returns the forward projection.
template <typename Forward>
bool SigmoidIsGentleAcrossStencil(const EdgeBase& edge,
                                  const Forward& forward) {
  const double centre = 1.0 + 100.0 * std::abs(forward(edge));
  return HoldsAcrossStencil(edge, [&](const EdgeBase& e) {
    const double ratio = (1.0 + 100.0 * std::abs(forward(e))) / centre;
    return ratio < 1.25 && ratio > 1.0 / 1.25;
  });
}

// Region code of x against a kink at k: which side it is on.
inline int Side(double x, double k) { return x > k ? 1 : 0; }

// The branch NormalizeAngle takes for the raw angle difference d: it wraps
// where this changes, at odd multiples of pi.
inline int WrapBranch(double d) {
  return static_cast<int>(std::lround(d / (2.0 * M_PI)));
}

// The closest feature of a shape (1 point, 2 a segment, >= 3 a closed
// polygon) to p, found independently of RobotFootprint: vertex k has code k,
// the interior of edge k (from vertex k to k + 1) code n + k.  The distance
// to a shape is smooth while this stays the same (it is C1 only where the
// closest point moves between an edge's interior and its end).
struct ClosestFeature {
  double distance;
  int code;
};

inline ClosestFeature FindClosestFeature(
    const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& shape) {
  const int n = static_cast<int>(shape.size());
  if (n == 1) return {(p - shape[0]).norm(), 0};
  ClosestFeature best{std::numeric_limits<double>::infinity(), -1};
  for (int k = 0; k < (n == 2 ? 1 : n); ++k) {
    const Eigen::Vector2d& a = shape[k];
    const Eigen::Vector2d ab = shape[(k + 1) % n] - a;
    const double length_squared = ab.squaredNorm();
    const double t =
        length_squared > 0.0 ? (p - a).dot(ab) / length_squared : 0.0;
    const int code = t <= 0.0 ? k : (t >= 1.0 ? (k + 1) % n : n + k);
    const double d = (p - (a + std::clamp(t, 0.0, 1.0) * ab)).norm();
    if (d < best.distance) best = {d, code};
  }
  return best;
}

// Region codes of a footprint's distance to an obstacle at pose and time:
// which pair of features (footprint circle or vertex or edge, obstacle
// vertex or edge) is closest.  Valid while the shapes are apart.
inline std::vector<int> FootprintFeatureRegions(const RobotFootprint& footprint,
                                                const Obstacle& obstacle,
                                                const double* pose,
                                                double time) {
  // The obstacle where it is at time 0, the robot moved back by v t.
  const Eigen::Vector2d position =
      Eigen::Vector2d(pose[0], pose[1]) - obstacle.velocity * time;
  const Eigen::Vector2d heading(std::cos(pose[2]), std::sin(pose[2]));
  std::vector<Eigen::Vector2d> shape = obstacle.points;
  if (obstacle.type == Obstacle::Type::kPoint ||
      obstacle.type == Obstacle::Type::kCircle) {
    shape.resize(1);
  }
  if (footprint.type != RobotFootprint::Type::kPolygon) {
    std::vector<std::pair<Eigen::Vector2d, double>> circles = {
        {position, footprint.radius}};
    if (footprint.type == RobotFootprint::Type::kTwoCircles) {
      circles = {
          {position + footprint.front_offset * heading, footprint.front_radius},
          {position - footprint.rear_offset * heading, footprint.rear_radius}};
    }
    int best = 0;
    ClosestFeature best_feature{std::numeric_limits<double>::infinity(), -1};
    for (size_t i = 0; i < circles.size(); ++i) {
      ClosestFeature f = FindClosestFeature(circles[i].first, shape);
      f.distance -= circles[i].second;
      if (f.distance < best_feature.distance) {
        best = static_cast<int>(i);
        best_feature = f;
      }
    }
    return {best, best_feature.code};
  }
  std::vector<Eigen::Vector2d> robot;
  for (const Eigen::Vector2d& v : footprint.vertices) {
    robot.push_back(position + v.x() * heading +
                    v.y() * Eigen::Vector2d(-heading.y(), heading.x()));
  }
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> codes = {-1, -1};
  for (size_t i = 0; i < robot.size(); ++i) {
    const ClosestFeature f = FindClosestFeature(robot[i], shape);
    if (f.distance < best) {
      best = f.distance;
      codes = {static_cast<int>(i), f.code};
    }
  }
  for (size_t j = 0; j < shape.size(); ++j) {
    const ClosestFeature f = FindClosestFeature(shape[j], robot);
    if (f.distance < best) {
      best = f.distance;
      codes = {f.code, static_cast<int>(j)};
    }
  }
  return codes;
}

// For the band edges with hand-written Jacobians (velocity, acceleration,
// kinematics): AnalyticJacobianEqualsAutodiff at random points anywhere
// (SampleAll), along slow bands whose penalties are at rest at some points
// and active at others (SampleSlowBand), and at degenerate ones: every pose
// at one spot, poses 1e-12 m apart (SafeNorm's quadratic branch), moves
// exactly sideways, headings at +-pi (the angle wrap), the smallest dT.
inline ::testing::AssertionResult BandEdgeJacobianEqualsAutodiff(
    const EdgeBase& edge, unsigned seed) {
  ::testing::AssertionResult result =
      AnalyticJacobianEqualsAutodiffAtRandomPoints(edge, SampleAll, 500, seed);
  if (!result) return result;
  result = AnalyticJacobianEqualsAutodiffAtRandomPoints(edge, SampleSlowBand,
                                                        500, seed + 1);
  if (!result) return result;
  const std::vector<std::vector<double>> poses = {
      {1.0, 2.0, 0.5},
      {1.0, 2.0, 0.5},
      {1.0 + 1e-12, 2.0, 0.5},
      {1.0, 2.0 - 1e-12, -2.0},
      {1.0 - 0.3 * std::sin(0.5), 2.0 + 0.3 * std::cos(0.5), 0.5},
      {1.3, 2.0, M_PI},
      {1.6, 2.0, -M_PI + 1e-9},
      {1.6, 2.0, M_PI},
      {1.0, 2.0, -M_PI}};
  for (size_t first = 0; first < poses.size(); ++first) {
    for (double dt : {VertexTimeDiff::kDefaultMinDt, 0.3}) {
      size_t i = first;
      for (VertexBase* v : edge.vertices()) {
        if (v->Dimension() == 1) {
          v->data()[0] = dt;
          continue;
        }
        for (int k = 0; k < 3; ++k) v->data()[k] = poses[i % poses.size()][k];
        ++i;
      }
      result = AnalyticJacobianEqualsAutodiff(edge);
      if (!result) return result << " (degenerate point " << first << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace testing
}  // namespace mpteb

#endif  // MPTEB_TESTS_EDGES_EDGES_TEST_UTIL_H_
