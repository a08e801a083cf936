#ifndef MPTEB_EDGES_BAND_KINEMATICS_H_
#define MPTEB_EDGES_BAND_KINEMATICS_H_

// Velocities between consecutive band poses, shared by the velocity and
// acceleration edges so that both read the band the same way (teb repeats
// these lines in each edge).  Templated for ceres::Jet.

#include <cmath>
#include <type_traits>

#include "framework/geometry.h"

namespace mpteb {

// teb's fast_sigmoid: x / (1 + |x|), a smooth sign in (-1, 1).  Its first
// derivative 1 / (1 + |x|)^2 is continuous at 0, its second is not.
template <typename T>
T FastSigmoid(const T& x) {
  using std::abs;
  return x / (T(1.0) + abs(x));
}

// Arc length over chord length of a circular arc turning by angle a:
// (a / 2) / sin(a / 2), even in a, 1 at a = 0 and pi / 2 at |a| = pi.  Below
// |a| = 1e-4 the Taylor series 1 + a^2 / 24 replaces the 0 / 0 (its next term,
// 7 a^4 / 5760, is below double precision there).
template <typename T>
T ArcOverChord(const T& angle) {
  using std::abs;
  using std::sin;
  if (abs(angle) < T(1e-4)) return T(1.0) + angle * angle / T(24.0);
  const T half = angle / T(2.0);
  return half / sin(half);
}

// Signed linear velocity from pose1 to pose2 (x, y, theta) in dt seconds, as
// teb's velocity edges read it:
//
//   v = dist / dT * fast_sigmoid(100 * (dx cos th1 + dy sin th1))
//
// with dist = |p2 - p1| (SafeNorm, so finite at coincident poses) or, with
// exact_arc_length, the length of the circular arc through both poses,
// dist * ArcOverChord(NormalizeAngle(th2 - th1)).  teb writes the latter
// |angle_diff * dist / (2 sin(angle_diff / 2))| and skips it at
// angle_diff == 0; ArcOverChord is the same positive factor, smooth at 0.
// The sigmoid gives reversing a negative velocity.  dt > 0 (VertexTimeDiff
// keeps it above its positive minimum).
template <typename T>
T BandLinearVelocity(const T* pose1, const T* pose2, const T& dt,
                     bool exact_arc_length) {
  const T dx = pose2[0] - pose1[0];
  const T dy = pose2[1] - pose1[1];
  T dist = SafeNorm(dx, dy);
  if (exact_arc_length) {
    dist *= ArcOverChord(NormalizeAngle(pose2[2] - pose1[2]));
  }
  T s;
  T c;
  SinCos(pose1[2], &s, &c);
  const T forward = dx * c + dy * s;
  return dist / dt * FastSigmoid(T(100.0) * forward);
}

// Angular velocity NormalizeAngle(th2 - th1) / dt, rad/s.
template <typename T>
T BandAngularVelocity(const T* pose1, const T* pose2, const T& dt) {
  return NormalizeAngle(pose2[2] - pose1[2]) / dt;
}

// BandLinearVelocity and BandAngularVelocity (chord length, not
// exact_arc_length) of ceres::Jets seeded on (x1, y1, th1, x2, y2, th2, dt)
// with their 7 derivatives, for the hand-written Jacobians of the velocity
// and acceleration edges (kAnalyticJacobian in framework/edge.h).  Every
// value and derivative is formed with the operations ceres::Jet performs,
// in its order (a quotient f / g is f * (1 / g), a derivative of f * g is
// f * g' + f' * g), skipping only the derivative entries that are
// structurally zero: so they equal the Jet evaluation bit for bit (up to the
// sign of zeros) and the solver's results do not change, at a fraction of
// the cost of 7- or 11-wide Jet arithmetic.  The edges' tests compare them
// with autodiff for exact equality.
struct BandVelocityDerivatives {
  // Indices into the 7 derivatives.
  enum { kX1, kY1, kTheta1, kX2, kY2, kTheta2, kDt, kCount };
  double v = 0.0;
  double dv[kCount] = {};
  double omega = 0.0;
  double domega[kCount] = {};
};

inline void BandVelocitiesWithDerivatives(const double* pose1,
                                          const double* pose2, double dt,
                                          BandVelocityDerivatives* out) {
  using D = BandVelocityDerivatives;
  const double dx = pose2[0] - pose1[0];
  const double dy = pose2[1] - pose1[1];
  // SafeNorm: squared = dx * dx + dy * dy, whose derivative in x2 is
  // dx * 1 + 1 * dx, in x1 (-dx) + (-dx).
  const double squared = dx * dx + dy * dy;
  const double sq_x2 = dx + dx;
  const double sq_y2 = dy + dy;
  const double sq_x1 = -dx + -dx;
  const double sq_y1 = -dy + -dy;
  double dist;
  double dist_x1, dist_y1, dist_x2, dist_y2;
  if (squared > kSafeNormEpsilon * kSafeNormEpsilon) {
    dist = std::sqrt(squared);
    const double two_a_inverse = 1.0 / (2.0 * dist);
    dist_x1 = sq_x1 * two_a_inverse;
    dist_y1 = sq_y1 * two_a_inverse;
    dist_x2 = sq_x2 * two_a_inverse;
    dist_y2 = sq_y2 * two_a_inverse;
  } else {
    const double inverse = 1.0 / kSafeNormEpsilon;
    dist = 0.5 * (squared * inverse + kSafeNormEpsilon);
    dist_x1 = 0.5 * (sq_x1 * inverse);
    dist_y1 = 0.5 * (sq_y1 * inverse);
    dist_x2 = 0.5 * (sq_x2 * inverse);
    dist_y2 = 0.5 * (sq_y2 * inverse);
  }
  double s;
  double c;
  SinCos(pose1[2], &s, &c);
  // forward = dx * c + dy * s; its theta1 derivative dx * (-s) + dy * c.
  const double forward = dx * c + dy * s;
  const double forward_theta1 = dx * -s + dy * c;
  // sigmoid = u / (1 + |u|), u = 100 * forward.
  const double u = 100.0 * forward;
  const double sign = std::copysign(1.0, u);
  const double den_inverse = 1.0 / (1.0 + std::abs(u));
  const double sigmoid = u * den_inverse;
  auto sigmoid_of = [&](double forward_derivative) {
    const double u_d = 100.0 * forward_derivative;
    return (u_d - sigmoid * (sign * u_d)) * den_inverse;
  };
  const double sig_x1 = sigmoid_of(-c);
  const double sig_y1 = sigmoid_of(-s);
  const double sig_x2 = sigmoid_of(c);
  const double sig_y2 = sigmoid_of(s);
  const double sig_theta1 = sigmoid_of(forward_theta1);
  // q = dist / dt, v = q * sigmoid.
  const double dt_inverse = 1.0 / dt;
  const double q = dist * dt_inverse;
  out->v = q * sigmoid;
  out->dv[D::kX1] = q * sig_x1 + dist_x1 * dt_inverse * sigmoid;
  out->dv[D::kY1] = q * sig_y1 + dist_y1 * dt_inverse * sigmoid;
  out->dv[D::kTheta1] = q * sig_theta1;
  out->dv[D::kX2] = q * sig_x2 + dist_x2 * dt_inverse * sigmoid;
  out->dv[D::kY2] = q * sig_y2 + dist_y2 * dt_inverse * sigmoid;
  out->dv[D::kTheta2] = 0.0;
  out->dv[D::kDt] = -q * dt_inverse * sigmoid;
  // omega = NormalizeAngle(th2 - th1) / dt.
  out->omega = NormalizeAngle(pose2[2] - pose1[2]) * dt_inverse;
  for (double& d : out->domega) d = 0.0;
  out->domega[D::kTheta1] = -1.0 * dt_inverse;
  out->domega[D::kTheta2] = dt_inverse;
  out->domega[D::kDt] = -out->omega * dt_inverse;
}

namespace internal {

// f / g of two ceres::Jets with N derivatives df, dg, as ceres::Jet forms
// it: the value f * (1 / g) and the derivatives (df - value * dg) * (1 / g),
// into out.  For the acceleration edges' hand-written Jacobians.
template <int N>
double JetQuotient(double f, const double* df, double g, const double* dg,
                   double* out) {
  const double g_inverse = 1.0 / g;
  const double value = f * g_inverse;
  for (int i = 0; i < N; ++i) out[i] = (df[i] - value * dg[i]) * g_inverse;
  return value;
}

// The Jacobians of two penalties e_0 = P_0(a), e_1 = P_1(alpha) of
// quantities with derivatives da, dalpha over the edge's parameters (block
// sizes kSizes, concatenated): row 0 slope_0 * da, row 1 slope_1 * dalpha.
// For the velocity and acceleration edges' hand-written Jacobians.
template <int... kSizes>
inline void WritePenaltyJacobians(double slope_0, const double* da, double slope_1,
                           const double* dalpha, double** jacobians) {
  int k = 0;
  int offset = 0;
  // One block per size, each size a compile-time constant so that its loop
  // unrolls.
  auto write_block = [&](auto size_constant) {
    constexpr int kSize = decltype(size_constant)::value;
    if (double* j = jacobians[k]; j != nullptr) {
      for (int c = 0; c < kSize; ++c) {
        j[c] = slope_0 * da[offset + c];
        j[kSize + c] = slope_1 * dalpha[offset + c];
      }
    }
    ++k;
    offset += kSize;
  };
  (write_block(std::integral_constant<int, kSizes>()), ...);
}

}  // namespace internal

}  // namespace mpteb

#endif  // MPTEB_EDGES_BAND_KINEMATICS_H_
