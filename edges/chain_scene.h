#ifndef MPTEB_EDGES_CHAIN_SCENE_H_
#define MPTEB_EDGES_CHAIN_SCENE_H_

#include <vector>

#include "framework/graph.h"
#include "framework/optimizer.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {

// The framework's end-to-end example: a chain of poses between a fixed start
// and goal with a time interval between each pair, optimised for time
// (EdgeTimeOptimal) and path length (EdgeShortestPath).  The optimum is a
// straight, evenly spaced chain with every dT at its lower bound.
struct ChainScene {
  Graph graph;
  std::vector<VertexPose*> poses;       // poses.front() and .back() are fixed
  std::vector<VertexTimeDiff*> time_diffs;  // poses.size() - 1 of them
};

struct ChainSceneOptions {
  double start_x = 0.0, start_y = 0.0;
  double goal_x = 10.0, goal_y = 0.0;
  int num_poses = 30;            // including start and goal
  double initial_dt = 0.3;       // seconds
  double min_dt = 0.05;          // dT lower bound, seconds
  double lateral_noise = 0.5;    // initial zig-zag amplitude, metres
  double weight_time = 1.0;
  double weight_path = 1.0;
};

// Builds the graph: intermediate poses start on a zig-zag of the given
// amplitude around the straight line (deterministic: no random numbers).
void BuildChainScene(const ChainSceneOptions& options, ChainScene* scene);

}  // namespace mpteb

#endif  // MPTEB_EDGES_CHAIN_SCENE_H_
