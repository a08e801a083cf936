#ifndef MPTEB_FRAMEWORK_GEOMETRY_H_
#define MPTEB_FRAMEWORK_GEOMETRY_H_

// Geometry helpers templated on the scalar so that edge functors can use them
// with ceres::Jet.  Every function is finite, with finite derivatives, at
// degenerate inputs (coincident points, zero-length segments).

#include <cmath>
#include <cstdint>
#include <cstring>

#include "Eigen/Core"
#include "ceres/jet.h"

namespace mpteb {

// Squared norms below this are treated as zero by SafeNorm.
inline constexpr double kSafeNormEpsilon = 1e-9;

// sqrt(x^2 + y^2) with a finite derivative at the origin.  sqrt has an
// infinite derivative at 0
// (https://github.com/ceres-solver/ceres-solver/issues/447: NaN Jacobians for
// coincident poses); below kSafeNormEpsilon the norm is replaced by the
// C1-continuous quadratic 0.5 * (n^2 / eps + eps), which matches sqrt's value
// and slope at n = eps and has zero slope at n = 0.
template <typename T>
T SafeNorm(const T& x, const T& y) {
  using std::sqrt;
  const T squared = x * x + y * y;
  if (squared > T(kSafeNormEpsilon * kSafeNormEpsilon)) return sqrt(squared);
  return T(0.5) * (squared / T(kSafeNormEpsilon) + T(kSafeNormEpsilon));
}

// The derivatives of SafeNorm(x, y) by x and y exactly as ceres::Jet
// arithmetic gives them when x and y each carry one unit derivative
// (x * x contributes x * 1 + 1 * x, Jet's sqrt divides by 2 sqrt, the
// quadratic branch's Jet division multiplies by the inverse): for
// hand-written Jacobians that must equal autodiff's bit for bit
// (kAnalyticJacobian in framework/edge.h).
inline void SafeNormJetGradient(double x, double y, double* dx, double* dy) {
  const double squared = x * x + y * y;
  if (squared > kSafeNormEpsilon * kSafeNormEpsilon) {
    const double inverse = 1.0 / (2.0 * std::sqrt(squared));
    *dx = (x + x) * inverse;
    *dy = (y + y) * inverse;
  } else {
    const double inverse = 1.0 / kSafeNormEpsilon;
    *dx = 0.5 * ((x + x) * inverse);
    *dy = 0.5 * ((y + y) * inverse);
  }
}

namespace geometry_internal {
inline double Value(double x) { return x; }
template <typename T, int N>
double Value(const ceres::Jet<T, N>& x) {
  return Value(x.a);
}

// Per-thread memo of sin and cos, direct-mapped on the angle's bits.  Every
// slot starts as angle +0.0 (bits 0, which hash to slot 0): sin 0, cos 1,
// exact, so a look-up never sees a wrong pair.  Constant-initialised, so
// the thread_local needs no guard.
struct SinCosMemo {
  static constexpr int kBits = 8;
  static constexpr int kSize = 1 << kBits;
  constexpr SinCosMemo() {
    for (int i = 0; i < kSize; ++i) cos[i] = 1.0;
  }
  uint64_t key[kSize] = {};
  double sin[kSize] = {};
  double cos[kSize] = {};
};
}  // namespace geometry_internal

// *s = sin(angle), *c = cos(angle).  The band's terms take sin and cos of
// the same pose angles many times per solver evaluation (the velocity,
// acceleration and kinematics terms of one pose all do, in the residual
// pass and again in the Jacobian pass): sincos was 13% of a TEB planning
// call.  A double goes through a small per-thread memo keyed by its bits,
// so a repeated angle is a table look-up; the values are std::sin's and
// std::cos's own, bit for bit, so no result depends on the memo.  A Jet
// takes its value's pair from the double version and forms the
// derivatives as ceres' sin(Jet) and cos(Jet) do, so it is bit for bit
// theirs too.
inline void SinCos(double angle, double* s, double* c) {
  static thread_local geometry_internal::SinCosMemo memo;
  uint64_t bits;
  std::memcpy(&bits, &angle, sizeof(bits));
  const int slot =
      static_cast<int>((bits * 0x9E3779B97F4A7C15ull) >>
                       (64 - geometry_internal::SinCosMemo::kBits));
  if (memo.key[slot] != bits) {
    memo.key[slot] = bits;
    memo.sin[slot] = std::sin(angle);
    memo.cos[slot] = std::cos(angle);
  }
  *s = memo.sin[slot];
  *c = memo.cos[slot];
}

template <typename T, int N>
void SinCos(const ceres::Jet<T, N>& angle, ceres::Jet<T, N>* s,
            ceres::Jet<T, N>* c) {
  T sin_a;
  T cos_a;
  SinCos(angle.a, &sin_a, &cos_a);
  *s = ceres::Jet<T, N>(sin_a, cos_a * angle.v);
  *c = ceres::Jet<T, N>(cos_a, -sin_a * angle.v);
}

// Wraps an angle to (-pi, pi]: angle - 2 pi k with the integer k chosen on
// the value, so the derivative is exactly 1.  (atan2(sin, cos) gives the
// same value, but costs three transcendental functions of a Jet per call,
// ~5% of a TEB planning call, and returns -pi at -pi.)  NaN stays NaN.
template <typename T>
T NormalizeAngle(const T& angle) {
  const double a = geometry_internal::Value(angle);
  if (a > -M_PI && a <= M_PI) return angle;
  const double k = std::ceil((a - M_PI) / (2.0 * M_PI));
  return angle - T(2.0 * M_PI * k);
}

// Distance from point p to the segment [a, b]; a == b is allowed.
template <typename T>
T PointSegmentDistance(const T& px, const T& py, const T& ax, const T& ay,
                       const T& bx, const T& by) {
  const T dx = bx - ax;
  const T dy = by - ay;
  const T length_squared = dx * dx + dy * dy;
  T s(0.0);
  if (length_squared > T(1e-18)) {
    s = ((px - ax) * dx + (py - ay) * dy) / length_squared;
    if (s < T(0.0)) s = T(0.0);
    if (s > T(1.0)) s = T(1.0);
  }
  return SafeNorm(px - (ax + s * dx), py - (ay + s * dy));
}

// Closest point on segment [a, b] to p (doubles only; for association).
inline void ClosestPointOnSegment(double px, double py, double ax, double ay,
                                  double bx, double by, double* cx,
                                  double* cy) {
  const double dx = bx - ax;
  const double dy = by - ay;
  const double length_squared = dx * dx + dy * dy;
  double s = 0.0;
  if (length_squared > 1e-18) {
    s = ((px - ax) * dx + (py - ay) * dy) / length_squared;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  }
  *cx = ax + s * dx;
  *cy = ay + s * dy;
}

// True when p lies inside the closed polygon with vertices v[0..n-1]
// (even-odd rule; either orientation).
template <typename T>
bool PointInPolygon(const T& px, const T& py, const Eigen::Vector2d* v,
                    int n) {
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const bool crosses = (T(v[i].y()) > py) != (T(v[j].y()) > py);
    if (crosses) {
      const T x_cross = T(v[j].x() - v[i].x()) * (py - T(v[i].y())) /
                            T(v[j].y() - v[i].y()) +
                        T(v[i].x());
      if (px < x_cross) inside = !inside;
    }
  }
  return inside;
}

// Distance from p to the boundary of the polygon with n >= 1 vertices; zero
// inside it.  A polygon with 1 or 2 vertices is a point or a segment.
template <typename T>
T PointPolygonDistance(const T& px, const T& py, const Eigen::Vector2d* v,
                       int n) {
  if (n == 1) return SafeNorm(px - T(v[0].x()), py - T(v[0].y()));
  if (n > 2 && PointInPolygon(px, py, v, n)) return T(0.0);
  const int edges = n == 2 ? 1 : n;
  T best = T(0.0);
  for (int i = 0; i < edges; ++i) {
    const int j = (i + 1) % n;
    const T d = PointSegmentDistance(px, py, T(v[i].x()), T(v[i].y()),
                                     T(v[j].x()), T(v[j].y()));
    if (i == 0 || d < best) best = d;
  }
  return best;
}

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_GEOMETRY_H_
