#ifndef MPTEB_FRAMEWORK_PENALTIES_H_
#define MPTEB_FRAMEWORK_PENALTIES_H_

// teb_local_planner's piecewise-linear hinge penalties (penalties.h there),
// templated on the scalar for Ceres autodiff.  Each is zero inside the
// feasible set shrunk by epsilon and grows with slope 1 outside it, so the
// solver keeps a margin epsilon from the bound.

namespace mpteb {

// Penalty for |var| <= a:  max(0, |var| - (a - epsilon)).
template <typename T>
T PenaltyBoundToInterval(const T& var, double a, double epsilon) {
  if (var < T(-a + epsilon)) return -var - T(a - epsilon);
  if (var <= T(a - epsilon)) return T(0.0);
  return var - T(a - epsilon);
}

// Penalty for a <= var <= b.
template <typename T>
T PenaltyBoundToInterval(const T& var, double a, double b, double epsilon) {
  if (var < T(a + epsilon)) return -var + T(a + epsilon);
  if (var <= T(b - epsilon)) return T(0.0);
  return var - T(b - epsilon);
}

// Penalty for var >= a:  max(0, a + epsilon - var).
template <typename T>
T PenaltyBoundFromBelow(const T& var, double a, double epsilon) {
  if (var >= T(a + epsilon)) return T(0.0);
  return -var + T(a + epsilon);
}

// Penalty for var <= a:  max(0, var - (a - epsilon)).
template <typename T>
T PenaltyBoundFromAbove(const T& var, double a, double epsilon) {
  if (var <= T(a - epsilon)) return T(0.0);
  return var - T(a - epsilon);
}

// The slope (-1, 0 or 1) of each penalty above at var, branch for branch,
// for hand-written Jacobians (kAnalyticJacobian in framework/edge.h).
inline double PenaltyBoundToIntervalSlope(double var, double a,
                                          double epsilon) {
  if (var < -a + epsilon) return -1.0;
  if (var <= a - epsilon) return 0.0;
  return 1.0;
}

inline double PenaltyBoundToIntervalSlope(double var, double a, double b,
                                          double epsilon) {
  if (var < a + epsilon) return -1.0;
  if (var <= b - epsilon) return 0.0;
  return 1.0;
}

inline double PenaltyBoundFromBelowSlope(double var, double a, double epsilon) {
  if (var >= a + epsilon) return 0.0;
  return -1.0;
}

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_PENALTIES_H_
