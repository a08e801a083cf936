#include "edges/edge_prefer_rot_dir.h"

#include <cmath>
#include <random>
#include <vector>

#include "framework/geometry.h"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

struct TwoPoses {
  Graph graph;
  VertexPose* p1 = graph.AddVertex<VertexPose>(1.0, 1.0, 0.2);
  VertexPose* p2 = graph.AddVertex<VertexPose>(1.5, 1.0, 0.2);
};

TEST(EdgePreferRotDir, PenalisesOnlyTheOtherDirection) {
  TwoPoses band;
  EdgePreferRotDir left(band.p1, band.p2, /*prefer_left=*/true);
  EdgePreferRotDir right(band.p1, band.p2, /*prefer_left=*/false);
  // No rotation: free either way.
  EXPECT_TRUE(testing::ErrorIsZero(left));
  EXPECT_TRUE(testing::ErrorIsZero(right));
  // Turning left (counter-clockwise) by 0.5 rad: costs only when right is
  // preferred, e = 0.5.
  band.p2->Set(1.5, 1.0, 0.7);
  EXPECT_TRUE(testing::ErrorIsZero(left));
  EXPECT_TRUE(testing::ErrorNear(right, {0.5}, 1e-15));
  // Turning right by 0.5 rad: the flag flips which one costs.
  band.p2->Set(1.5, 1.0, -0.3);
  EXPECT_TRUE(testing::ErrorNear(left, {0.5}, 1e-15));
  EXPECT_TRUE(testing::ErrorIsZero(right));
}

TEST(EdgePreferRotDir, UsesTheShortestAngle) {
  // From 3 to -3 rad is a left turn of 2 pi - 6 = 0.283185 rad, not a right
  // turn of 6.
  TwoPoses band;
  band.p1->Set(0.0, 0.0, 3.0);
  band.p2->Set(0.0, 0.0, -3.0);
  EdgePreferRotDir left(band.p1, band.p2, true);
  EdgePreferRotDir right(band.p1, band.p2, false);
  EXPECT_TRUE(testing::ErrorIsZero(left));
  EXPECT_TRUE(testing::ErrorNear(right, {2.0 * M_PI - 6.0}, 1e-12));
}

TEST(EdgePreferRotDir, JacobianMatchesNumeric) {
  for (bool prefer_left : {true, false}) {
    TwoPoses band;
    EdgePreferRotDir edge(band.p1, band.p2, prefer_left);
    EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
        edge,
        [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
          testing::SampleAll(v, rng);
        },
        [](const EdgeBase& e) {
          // Kinks at no rotation and at the wrap.
          return testing::StencilStaysInOneRegion(e, [](const EdgeBase& x) {
            const double d = x.vertex(1)->data()[2] - x.vertex(0)->data()[2];
            return std::vector<int>{testing::Side(NormalizeAngle(d), 0.0),
                                    testing::WrapBranch(d)};
          });
        },
        100, prefer_left ? 51 : 52));
  }
}

TEST(EdgePreferRotDir, FiniteAtDegenerateInputs) {
  TwoPoses band;
  band.p2->Set(1.0, 1.0, 0.2);  // coincident, no rotation
  EdgePreferRotDir edge(band.p1, band.p2, true);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  band.p2->Set(1.0, 1.0, 0.2 + M_PI);  // half a turn
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

TEST(EdgePreferRotDir, LinearizeSkipsOnlyAtRest) {
  TwoPoses band;
  EdgePreferRotDir edge(band.p1, band.p2, true);
  EXPECT_TRUE(testing::HingeSkipIsExact(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SampleAll(v, rng);
      },
      100, 66));
}

}  // namespace
}  // namespace mpteb
