#ifndef MPTEB_EDGES_EDGE_TIME_OPTIMAL_H_
#define MPTEB_EDGES_EDGE_TIME_OPTIMAL_H_

#include "framework/edge.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {

// Time optimality (the dT_i^2 term of the TEB objective, eq. 2 of the paper):
//
//   e = dT_i                      [s]
//
// so the solver minimises w/2 * dT_i^2 for each interval of the band.
// Vertices: VertexTimeDiff dT_i (1).  No parameters.  Registry name
// "time_optimal"; teb's weight_optimaltime.
struct TimeOptimalCost {
  template <typename T>
  bool operator()(const T* const dt, T* residual) const {
    residual[0] = dt[0];
    return true;
  }
};

class EdgeTimeOptimal final : public Edge<TimeOptimalCost, 1, VertexTimeDiff> {
 public:
  static constexpr char kName[] = "time_optimal";
  static constexpr char kGroup[] = "time";

  explicit EdgeTimeOptimal(VertexTimeDiff* dt)
      : Edge(TimeOptimalCost{}, dt) {}

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_TIME_OPTIMAL_H_
