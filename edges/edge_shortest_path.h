#ifndef MPTEB_EDGES_EDGE_SHORTEST_PATH_H_
#define MPTEB_EDGES_EDGE_SHORTEST_PATH_H_

#include "framework/edge.h"
#include "framework/geometry.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// Path length between two consecutive band poses:
//
//   e = || (x_{i+1}, y_{i+1}) - (x_i, y_i) ||          [m]
//
// with the safe norm (finite derivative for coincident poses).  Summed over
// the band, w/2 * e^2 is smallest for a straight, evenly spaced band.
// Vertices: VertexPose s_i (3), VertexPose s_{i+1} (3).  No parameters.
// Registry name "shortest_path"; teb's weight_shortest_path.
struct ShortestPathCost {
  template <typename T>
  bool operator()(const T* const pose1, const T* const pose2,
                  T* residual) const {
    residual[0] = SafeNorm(pose2[0] - pose1[0], pose2[1] - pose1[1]);
    return true;
  }
};

class EdgeShortestPath final
    : public Edge<ShortestPathCost, 1, VertexPose, VertexPose> {
 public:
  static constexpr char kName[] = "shortest_path";
  static constexpr char kGroup[] = "path";

  EdgeShortestPath(VertexPose* pose1, VertexPose* pose2)
      : Edge(ShortestPathCost{}, pose1, pose2) {}

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_SHORTEST_PATH_H_
