#ifndef MPTEB_PLANNERS_VISIBILITY_GRAPH_H_
#define MPTEB_PLANNERS_VISIBILITY_GRAPH_H_

// The reduced visibility graph of inflated obstacles, from which the hteb
// planner takes its homotopy-class candidates.  A plain Eigen/std interface:
// CGAL (used for the union of overlapping inflated obstacles) stays inside
// visibility_graph.cc, because every file that includes it costs ~30 s and
// 1 GB to compile.

#include <vector>

#include "Eigen/Core"
#include "framework/obstacles.h"

namespace mpteb {

struct VisibilityGraphOptions {
  // Added around every obstacle, m (the hteb planner passes the footprint's
  // circumscribed radius + min_obstacle_dist).
  double inflation = 0.5;
  // >= 0: added around people (obstacles with an id or a velocity) instead
  // of `inflation`; negative: `inflation` for every obstacle.
  double person_inflation = -1.0;
  // Sides of the regular polygon that circumscribes an inflated point or
  // circle (and the rounded ends of inflated segments and polygons).
  int circle_sides = 8;
};

// One connected part of the inflated obstacles (a single obstacle, or the
// union of obstacles whose inflations overlap or touch).
struct InflatedRegion {
  // Outer boundary, counter-clockwise, closing edge implied.
  std::vector<Eigen::Vector2d> outer;
  // Free space enclosed by the region (e.g. inside a ring of obstacles),
  // clockwise.
  std::vector<std::vector<Eigen::Vector2d>> holes;
  // Indices of the input obstacles merged into it.
  std::vector<int> obstacles;
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // bounding box
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

// Built once per planning cycle.  Obstacles count at their current positions
// (dynamic ones too).
//
// Start/goal rule: an obstacle whose inflated polygon would reach the start
// or the goal is inflated less, so that the polygon reaches only half way
// to the nearer of the two (halved again while it still holds one, which
// only happens for large circles); an obstacle closer than 1 cm to either
// (or holding it) is left out of the graph altogether, with its charge (see
// charges()).  The planner still keeps every obstacle in the band's
// optimisation and collision check; the rule only shapes the candidate
// paths, so that a robot starting too close to an obstacle still gets
// classes to choose from.
//
// Inflated shapes: a point or circle becomes a regular polygon
// circumscribing the inflated disc (circle_sides sides, more for large
// circles so that it overshoots the disc by at most 5 cm); a segment or a
// polygon the convex hull of such polygons around its vertices (non-convex
// polygons: their exact Minkowski sum with one, by union).  Shapes that
// overlap or touch are merged by CGAL's exact Boolean union into one region
// (with holes where they enclose free space), so no path goes through a
// closed gap.
//
// Nodes: 0 is the start, 1 the goal, then the convex corners of the regions'
// boundaries (seen from free space), each moved 1e-5 m outwards so that
// paths along the boundary do not touch it.  Arcs join mutually visible
// nodes along lines tangent to the boundary at both ends (a shortest path
// only ever bends there), start and goal to every node they see.
class VisibilityGraph {
 public:
  static constexpr int kStart = 0;
  static constexpr int kGoal = 1;

  struct Arc {
    int to = 0;
    double length = 0.0;
  };

  VisibilityGraph(const Obstacles& obstacles, const Eigen::Vector2d& start,
                  const Eigen::Vector2d& goal,
                  const VisibilityGraphOptions& options =
                      VisibilityGraphOptions());

  int NumNodes() const { return static_cast<int>(nodes_.size()); }
  const Eigen::Vector2d& node(int i) const { return nodes_.at(i); }
  const std::vector<Arc>& arcs(int i) const { return arcs_.at(i); }
  int NumArcs() const;  // each undirected arc once

  const std::vector<InflatedRegion>& regions() const { return regions_; }
  // Inflation used per input obstacle (< options.inflation where the
  // start/goal rule shrank it); negative for obstacles left out.
  const std::vector<double>& inflation() const { return inflation_; }

  // One point inside each obstacle that takes part (the H-signature's
  // "charges"; see h_signature.h), and the input index of each.
  const std::vector<Eigen::Vector2d>& charges() const { return charges_; }
  const std::vector<int>& charge_obstacles() const { return charge_obstacles_; }

  // True when the segment a-b enters no region (touching the boundary counts
  // as entering).
  bool SegmentIsFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // True when p is outside every region.
  bool PointIsFree(const Eigen::Vector2d& p) const;

  // Start and goal lie in free space (false e.g. when the obstacles hold
  // one of them in spite of the start/goal rule; the graph then has no arcs
  // from that node).
  bool start_free() const { return start_free_; }
  bool goal_free() const { return goal_free_; }
  // True when some overlapping obstacles had to be merged with CGAL.
  bool used_union() const { return used_union_; }

 private:
  void BuildRegions(const Obstacles& obstacles,
                    const VisibilityGraphOptions& options,
                    const Eigen::Vector2d& start, const Eigen::Vector2d& goal);
  void BuildNodesAndArcs();

  std::vector<InflatedRegion> regions_;
  std::vector<double> inflation_;
  std::vector<Eigen::Vector2d> charges_;
  std::vector<int> charge_obstacles_;
  std::vector<Eigen::Vector2d> nodes_;
  // Per node: the boundary corner it was made from and that corner's
  // neighbours on the boundary (for the tangency test); unused for start and
  // goal.
  struct Corner {
    Eigen::Vector2d vertex = Eigen::Vector2d::Zero();
    Eigen::Vector2d prev = Eigen::Vector2d::Zero();
    Eigen::Vector2d next = Eigen::Vector2d::Zero();
  };
  std::vector<Corner> corners_;
  std::vector<std::vector<Arc>> arcs_;
  bool start_free_ = true;
  bool goal_free_ = true;
  bool used_union_ = false;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_VISIBILITY_GRAPH_H_
