#ifndef MPTEB_TESTS_EDGE_TEST_KIT_H_
#define MPTEB_TESTS_EDGE_TEST_KIT_H_

// The checks every edge test runs (DEVELOPERS.md, "Style"):
//  - the autodiff Jacobian against numeric differences (ceres::GradientChecker)
//    through the vertices' manifolds, at many random points kept away from
//    hinge kinks;
//  - an exact zero error where the constraint holds;
//  - the hand-computed error where it is violated;
//  - finite error and Jacobians at degenerate inputs.
// Each returns a gtest AssertionResult so failures say what went wrong.

#include <functional>
#include <random>
#include <vector>

#include "framework/edge.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace testing {

struct JacobianCheckOptions {
  // Relative tolerance of GradientChecker::Probe.  GradientChecker always
  // uses Ridders' extrapolation; the kit starts it at a relative step of
  // 1e-3, and Ceres' first step is 32 times that (about 0.03-0.1 in
  // parameter units), so smoothness predicates must keep kinks that far
  // away.
  double relative_precision = 1e-6;
};

// Compares the edge's autodiff Jacobians with numeric differences at the
// vertices' current values, in the tangent spaces of their manifolds.  Fixed
// vertices are checked too: fixing is the solver's business, not the edge's.
::testing::AssertionResult JacobiansMatchNumeric(
    const EdgeBase& edge,
    const JacobianCheckOptions& options = JacobianCheckOptions());

// Draws random values into the edge's vertices.
using VertexSampler =
    std::function<void(const std::vector<VertexBase*>& vertices,
                       std::mt19937* rng)>;
// True at points that are smooth for the edge (away from hinge kinks and
// other non-differentiable places), where the numeric check is meaningful.
using SmoothnessPredicate = std::function<bool(const EdgeBase& edge)>;

// Repeats JacobiansMatchNumeric at `num_points` random points accepted by
// `is_smooth` (up to 20 draws per accepted point).  Fails if any accepted
// point fails, or if fewer than half the wanted points could be drawn.
::testing::AssertionResult JacobiansMatchNumericAtRandomPoints(
    const EdgeBase& edge, const VertexSampler& sampler,
    const SmoothnessPredicate& is_smooth, int num_points, unsigned seed,
    const JacobianCheckOptions& options = JacobianCheckOptions());

// Every component of the error is exactly 0 (|e_i| <= tolerance; default
// exact).
::testing::AssertionResult ErrorIsZero(const EdgeBase& edge,
                                       double tolerance = 0.0);

// The error equals `expected` component-wise within `tolerance`.
::testing::AssertionResult ErrorNear(const EdgeBase& edge,
                                     const std::vector<double>& expected,
                                     double tolerance = 1e-9);

// Error and all Jacobians (of the bare functor, ambient) are finite.
::testing::AssertionResult ErrorAndJacobiansFinite(const EdgeBase& edge);

// For an edge whose functor declares kHinge (framework/edge.h): at
// `num_points` random points, wherever every weighted residual is 0 the
// autodiff Jacobian is exactly 0 and Linearize returns kZeroJacobian, and
// elsewhere Linearize returns kEvaluated with residuals and Jacobians
// bitwise equal to EvaluateWeighted's.  Fails at the first point that
// breaks this, or if fewer than a tenth of the points fell on either side
// (the sampler should straddle the hinges).
::testing::AssertionResult HingeSkipIsExact(const EdgeBase& edge,
                                            const VertexSampler& sampler,
                                            int num_points, unsigned seed);

// For an edge whose functor gives its Jacobians by hand (kAnalyticJacobian
// in framework/edge.h): at the vertices' current values, EvaluateWeighted's
// residuals and Jacobians equal those of the autodiff cost function
// (MakeCostFunction) exactly (== on every entry, so only the sign of a zero
// may differ): the hand-written derivatives change no result of the solver.
// Fails for an edge without them.
::testing::AssertionResult AnalyticJacobianEqualsAutodiff(const EdgeBase& edge);
// The same at `num_points` random points.
::testing::AssertionResult AnalyticJacobianEqualsAutodiffAtRandomPoints(
    const EdgeBase& edge, const VertexSampler& sampler, int num_points,
    unsigned seed);

// Samplers for the common vertex types: uniform boxes.
void SamplePose(VertexBase* pose, std::mt19937* rng, double half_width = 3.0);
void SampleTimeDiff(VertexBase* dt, std::mt19937* rng, double min = 0.05,
                    double max = 1.0);
void SampleHuman(VertexBase* human, std::mt19937* rng,
                 double half_width = 3.0);
// Samples every vertex by its TypeName().
void SampleAll(const std::vector<VertexBase*>& vertices, std::mt19937* rng);

}  // namespace testing
}  // namespace mpteb

#endif  // MPTEB_TESTS_EDGE_TEST_KIT_H_
