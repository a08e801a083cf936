#ifndef MPTEB_EDGES_EDGE_VIA_POINT_H_
#define MPTEB_EDGES_EDGE_VIA_POINT_H_

#include <cmath>

#include "Eigen/Core"
#include "framework/edge.h"
#include "glog/logging.h"
#include "vertices/vertex_pose.h"

namespace mpteb {

// Attraction of a band pose s_i to a via-point v (teb's EdgeViaPoint):
//
//   e = (x_i - v_x,  y_i - v_y)                                          [m]
//
// teb's error is the scalar distance |p_i - v|; the displacement vector has
// the same squared norm, so the cost w/2 * |e|^2 is teb's, but it is linear
// in the pose (Gauss-Newton models it exactly) and smooth when the pose sits
// on the via-point, where the norm's derivative is undefined (see
// edges/edge_shortest_path.h for the same choice, measured).  The heading is
// free.
// Vertices: VertexPose s_i (3).  Parameters: the via-point v, m.  Registry
// name "via_point"; teb's weight_viapoint.
struct ViaPointCost {
  Eigen::Vector2d via_point = Eigen::Vector2d::Zero();

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = pose[0] - T(via_point.x());
    residual[1] = pose[1] - T(via_point.y());
    return true;
  }
};

class EdgeViaPoint final : public Edge<ViaPointCost, 2, VertexPose> {
 public:
  static constexpr char kName[] = "via_point";
  static constexpr char kGroup[] = "path";

  EdgeViaPoint(VertexPose* pose, const Eigen::Vector2d& via_point)
      : Edge(ViaPointCost{via_point}, pose) {
    CHECK(via_point.allFinite()) << "via point " << via_point.transpose();
  }

  const char* Name() const override { return kName; }
  const char* Group() const override { return kGroup; }
};

}  // namespace mpteb

#endif  // MPTEB_EDGES_EDGE_VIA_POINT_H_
