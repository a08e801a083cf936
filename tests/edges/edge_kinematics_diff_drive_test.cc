#include "edges/edge_kinematics_diff_drive.h"

#include <cmath>
#include <random>
#include <vector>

#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "tests/edges/edges_test_util.h"

namespace mpteb {
namespace {

struct TwoPoses {
  Graph graph;
  VertexPose* p1 = graph.AddVertex<VertexPose>();
  VertexPose* p2 = graph.AddVertex<VertexPose>();
};

TEST(EdgeKinematicsDiffDrive, ZeroForAStraightForwardMove) {
  // 0.7 m along the heading 0.3: (cos + cos) sin - (sin + sin) cos = 0.
  TwoPoses band;
  band.p1->Set(1.0, -1.0, 0.3);
  band.p2->Set(1.0 + 0.7 * std::cos(0.3), -1.0 + 0.7 * std::sin(0.3), 0.3);
  EdgeKinematicsDiffDrive edge(band.p1, band.p2);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
}

TEST(EdgeKinematicsDiffDrive, ZeroForAPerfectArc) {
  // Poses on a circle of radius 2 about (0, 2), headings tangent to it:
  // p(phi) = (2 sin phi, 2 - 2 cos phi), theta = phi.  Then
  // e_0 = 2 [(cos a + cos b)(cos a - cos b) - (sin a + sin b)(sin b - sin a)]
  //     = 2 [cos^2 a + sin^2 a - cos^2 b - sin^2 b] = 0, both ways round.
  TwoPoses band;
  EdgeKinematicsDiffDrive edge(band.p1, band.p2);
  for (double b : {0.5, -0.4, 1.2}) {
    const double a = 0.2;
    band.p1->Set(2.0 * std::sin(a), 2.0 - 2.0 * std::cos(a), a);
    band.p2->Set(2.0 * std::sin(b), 2.0 - 2.0 * std::cos(b), b);
    EXPECT_NEAR(edge.ComputeError()[0], 0.0, 1e-15) << b;
  }
  // Forward along the arc: no forward-drive penalty either.
  band.p2->Set(2.0 * std::sin(0.5), 2.0 - 2.0 * std::cos(0.5), 0.5);
  EXPECT_TRUE(testing::ErrorIsZero(edge, 1e-15));
}

TEST(EdgeKinematicsDiffDrive, HandComputedViolations) {
  TwoPoses band;
  EdgeKinematicsDiffDrive edge(band.p1, band.p2);
  // 1 m sideways to the left with heading 0: e_0 = (1 + 1) * 1 - 0 = 2; the
  // forward projection is exactly 0, no forward-drive penalty.
  band.p2->Set(0.0, 1.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {2.0, 0.0}));
  // To the right: signed, -2 (teb's |e_0| is 2, the same square).
  band.p2->Set(0.0, -1.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {-2.0, 0.0}));
  // Reversing 0.5 m: nonholonomic but backwards, e_1 = 0 - (-0.5) = 0.5.
  band.p2->Set(-0.5, 0.0, 0.0);
  EXPECT_TRUE(testing::ErrorNear(edge, {0.0, 0.5}));
  // teb's weights: the cost is 1/2 (1000 * 0 + 1 * 0.25).
  edge.SetWeights({1000.0, 1.0});
  EXPECT_NEAR(edge.Cost(), 0.125, 1e-15);
}

TEST(EdgeKinematicsDiffDrive, JacobianMatchesNumeric) {
  TwoPoses band;
  EdgeKinematicsDiffDrive edge(band.p1, band.p2);
  EXPECT_TRUE(testing::JacobiansMatchNumericAtRandomPoints(
      edge,
      [](const std::vector<VertexBase*>& v, std::mt19937* rng) {
        testing::SampleAll(v, rng);
      },
      [](const EdgeBase& e) {
        // Only e_1's hinge at a zero forward projection is a kink.
        return testing::StencilStaysInOneRegion(e, [](const EdgeBase& x) {
          const double* a = x.vertex(0)->data();
          const double* b = x.vertex(1)->data();
          return std::vector<int>{testing::Side(
              (b[0] - a[0]) * std::cos(a[2]) + (b[1] - a[1]) * std::sin(a[2]),
              0.0)};
        });
      },
      100, 41));
}

TEST(EdgeKinematicsDiffDrive, FiniteForCoincidentPoses) {
  TwoPoses band;
  EdgeKinematicsDiffDrive edge(band.p1, band.p2);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
  EXPECT_TRUE(testing::ErrorIsZero(edge));
  band.p2->Set(0.0, 0.0, M_PI);
  EXPECT_TRUE(testing::ErrorAndJacobiansFinite(edge));
}

TEST(EdgeKinematicsDiffDrive, HandWrittenJacobianEqualsAutodiff) {
  TwoPoses band;
  EdgeKinematicsDiffDrive edge(band.p1, band.p2);
  edge.SetWeights({1000.0, 2.0});
  EXPECT_TRUE(edge.HasAnalyticJacobian());
  EXPECT_TRUE(testing::BandEdgeJacobianEqualsAutodiff(edge, 81));
}

}  // namespace
}  // namespace mpteb
