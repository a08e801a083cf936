#ifndef MPTEB_VERTICES_VERTEX_TIME_DIFF_H_
#define MPTEB_VERTICES_VERTEX_TIME_DIFF_H_

#include "ceres/manifold.h"
#include "framework/vertex.h"

namespace mpteb {

// Keeps a scalar above a lower bound m without Ceres' bound constraints.
// Ceres enforces bounds by projecting each trust-region step onto the box,
// so while time optimality presses dT against its bound the model and the
// actual decrease disagree and steps get rejected.  This manifold instead
// moves up like Euclidean space and approaches the bound geometrically:
//
//   Plus(x, d)  = x + d                        for d >= 0
//               = m + s * exp(d / s)           for d <  0,  s = x - m
//
// which is C1 at d = 0 (slope 1) and never goes below m.  Measured on the
// 12-pose chain of edges/chain_scene.h (every dT ends at its bound):
// 5 Levenberg-Marquardt iterations to convergence with this manifold, 10
// with a Ceres lower bound, same final cost.
class LowerBoundManifold final : public IdentityPlusJacobianManifold {
 public:
  explicit LowerBoundManifold(double lower_bound) : lower_(lower_bound) {}

  int AmbientSize() const override { return 1; }
  int TangentSize() const override { return 1; }
  bool Plus(const double* x, const double* delta,
            double* x_plus_delta) const override;
  bool Minus(const double* y, const double* x,
             double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;

  double lower_bound() const { return lower_; }

 private:
  double lower_;
};

// The time interval dT (seconds) between two consecutive band poses: teb's
// VertexTimeDiff.  dT stays above a positive minimum (through its
// manifold), so velocities (distance / dT) stay finite during the solve.
class VertexTimeDiff : public Vertex<1> {
 public:
  static constexpr char kTypeName[] = "time_diff";
  // Default minimum of dT, seconds.
  static constexpr double kDefaultMinDt = 0.01;

  explicit VertexTimeDiff(double dt = 0.1, double min_dt = kDefaultMinDt);

  const char* TypeName() const override { return kTypeName; }
  ceres::Manifold* manifold() const override;

  double dt() const { return estimate_[0]; }
  // CHECKs dt >= min_dt.
  void set_dt(double dt);
  double min_dt() const { return manifold_.lower_bound(); }

 private:
  // Per vertex, because the bound is; ceres::Problem does not own it.
  mutable LowerBoundManifold manifold_;
};

}  // namespace mpteb

#endif  // MPTEB_VERTICES_VERTEX_TIME_DIFF_H_
