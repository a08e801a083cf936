#ifndef MPTEB_EDGES_BAND_KINEMATICS_H_
#define MPTEB_EDGES_BAND_KINEMATICS_H_

// Velocities between consecutive band poses, shared by the velocity and
// acceleration edges so that both read the band the same way (teb repeats
// these lines in each edge).  Templated for ceres::Jet.

#include <cmath>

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

}  // namespace mpteb

#endif  // MPTEB_EDGES_BAND_KINEMATICS_H_
