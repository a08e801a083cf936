#ifndef MPTEB_VERTICES_VERTEX_TIME_DIFF_H_
#define MPTEB_VERTICES_VERTEX_TIME_DIFF_H_

#include "framework/vertex.h"

namespace mpteb {

// The time interval dT (seconds) between two consecutive band poses: teb's
// VertexTimeDiff.  dT has a positive lower bound so that velocities
// (distance / dT) stay finite during the solve.
class VertexTimeDiff : public Vertex<1> {
 public:
  static constexpr char kTypeName[] = "time_diff";
  // Default lower bound on dT, seconds.
  static constexpr double kDefaultMinDt = 0.01;

  explicit VertexTimeDiff(double dt = 0.1, double min_dt = kDefaultMinDt);

  const char* TypeName() const override { return kTypeName; }

  double dt() const { return estimate_[0]; }
  // CHECKs dt >= min_dt.
  void set_dt(double dt);
  double min_dt() const { return lower_bound(0); }
};

}  // namespace mpteb

#endif  // MPTEB_VERTICES_VERTEX_TIME_DIFF_H_
