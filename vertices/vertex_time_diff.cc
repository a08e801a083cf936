#include "vertices/vertex_time_diff.h"

#include <algorithm>
#include <cmath>

#include "glog/logging.h"

namespace mpteb {
namespace {

// Distances to the bound below this count as this, so that Minus stays
// finite for a value that underflowed onto the bound.
constexpr double kMinGap = 1e-12;

}  // namespace

bool LowerBoundManifold::Plus(const double* x, const double* delta,
                              double* x_plus_delta) const {
  if (delta[0] >= 0.0) {
    x_plus_delta[0] = x[0] + delta[0];
  } else {
    const double gap = std::max(x[0] - lower_, kMinGap);
    x_plus_delta[0] = lower_ + gap * std::exp(delta[0] / gap);
  }
  return true;
}

bool LowerBoundManifold::Minus(const double* y, const double* x,
                               double* y_minus_x) const {
  if (y[0] >= x[0]) {
    y_minus_x[0] = y[0] - x[0];
  } else {
    const double gap_x = std::max(x[0] - lower_, kMinGap);
    const double gap_y = std::max(y[0] - lower_, kMinGap);
    y_minus_x[0] = gap_x * std::log(gap_y / gap_x);
  }
  return true;
}

bool LowerBoundManifold::MinusJacobian(const double* /*x*/,
                                       double* jacobian) const {
  jacobian[0] = 1.0;
  return true;
}

VertexTimeDiff::VertexTimeDiff(double dt, double min_dt) : manifold_(min_dt) {
  CHECK(std::isfinite(min_dt) && min_dt > 0.0) << "min_dt " << min_dt;
  set_dt(dt);
}

ceres::Manifold* VertexTimeDiff::manifold() const { return &manifold_; }

void VertexTimeDiff::set_dt(double dt) {
  CHECK(std::isfinite(dt) && dt >= min_dt())
      << "dt " << dt << " below its bound " << min_dt();
  estimate_[0] = dt;
}

}  // namespace mpteb
