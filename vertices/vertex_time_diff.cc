#include "vertices/vertex_time_diff.h"

#include <cmath>

#include "glog/logging.h"

namespace mpteb {

VertexTimeDiff::VertexTimeDiff(double dt, double min_dt) {
  CHECK(std::isfinite(min_dt) && min_dt > 0.0) << "min_dt " << min_dt;
  SetLowerBound(0, min_dt);
  set_dt(dt);
}

void VertexTimeDiff::set_dt(double dt) {
  CHECK(std::isfinite(dt) && dt >= min_dt())
      << "dt " << dt << " below its bound " << min_dt();
  estimate_[0] = dt;
}

}  // namespace mpteb
