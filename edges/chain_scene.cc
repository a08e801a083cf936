#include "edges/chain_scene.h"

#include <cmath>

#include "edges/edge_shortest_path.h"
#include "edges/edge_time_optimal.h"
#include "glog/logging.h"

namespace mpteb {

void BuildChainScene(const ChainSceneOptions& options, ChainScene* scene) {
  CHECK(scene != nullptr);
  CHECK_GE(options.num_poses, 2);
  scene->graph.Clear();
  scene->poses.clear();
  scene->time_diffs.clear();

  const double dx = options.goal_x - options.start_x;
  const double dy = options.goal_y - options.start_y;
  const double heading = std::atan2(dy, dx);
  const double length = std::hypot(dx, dy);
  // Unit normal to the start-goal line, for the zig-zag.
  const double nx = length > 0.0 ? -dy / length : 0.0;
  const double ny = length > 0.0 ? dx / length : 1.0;
  const int n = options.num_poses;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    const bool end = i == 0 || i == n - 1;
    const double offset = end ? 0.0 : (i % 2 == 0 ? 1.0 : -1.0) *
                                          options.lateral_noise;
    VertexPose* pose = scene->graph.AddVertex<VertexPose>(
        options.start_x + s * dx + offset * nx,
        options.start_y + s * dy + offset * ny, heading);
    pose->set_fixed(end);
    scene->poses.push_back(pose);
  }
  for (int i = 0; i + 1 < n; ++i) {
    scene->time_diffs.push_back(scene->graph.AddVertex<VertexTimeDiff>(
        options.initial_dt, options.min_dt));
  }
  for (int i = 0; i + 1 < n; ++i) {
    scene->graph.AddEdge<EdgeTimeOptimal>(scene->time_diffs[i])
        ->SetWeight(options.weight_time);
    scene->graph.AddEdge<EdgeShortestPath>(scene->poses[i], scene->poses[i + 1])
        ->SetWeight(options.weight_path);
  }
}

}  // namespace mpteb
