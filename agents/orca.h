#ifndef MPTEB_AGENTS_ORCA_H_
#define MPTEB_AGENTS_ORCA_H_

// Optimal reciprocal collision avoidance: J. van den Berg, S. J. Guy, M. Lin
// and D. Manocha, "Reciprocal n-body collision avoidance", Robotics
// Research, STAR 70, Springer 2011, pp. 3-19.  It is the human policy of
// CrowdNav (Chen et al. 2019) and a baseline planner; it lives below sim/
// and planners/ so that both can use it.  The obstacle half-planes follow
// the RVO2 library (van den Berg, Guy, Snape, Lin, Manocha), the paper's
// reference implementation.
//
// Agent half-plane.  For the agent A and a neighbour B, with
//   p = p_B - p_A,  v = v_A - v_B,  R = r_A + r_B,  tau = time_horizon,
// the truncated velocity obstacle
//   VO = { v : |v t - p| < R for some t in [0, tau] }
// is the cone from the origin tangent to the disc D(p, R), cut off by the
// disc D(p / tau, R / tau).  With w = v - p / tau:
//   cut-off:  w . p < 0 and (w . p)^2 > R^2 |w|^2:
//             u = (R / tau - |w|) w / |w|,  n = w / |w|
//   leg:      otherwise, l = the leg on the side of w (left when
//             det(p, w) > 0), the unit tangent from the origin to D(p, R):
//             u = (v . l) l - v,  n = the leg's outward normal
// u is the smallest change that brings the relative velocity to the
// boundary of VO (out of it when inside, to it when outside), n the
// outward normal there.  The ORCA half-plane is
//   ORCA_A|B = { v' : (v' - (v_A + lambda u)) . n >= 0 },
// lambda = 1/2 when B is reciprocal (each takes half), 1 when it is not.
// Overlap (|p| <= R): the half-plane is built as the cut-off case with tau
// replaced by the time step dt, so that the overlap is resolved within one
// step (as RVO2 does):  w = v - p / dt,  u = (R / dt - |w|) w / |w|.
//
// Obstacle half-planes (lambda = 1, horizon tau_o = time_horizon_obst,
// kept hard).  A polygon edge or a segment [a, b] seen from the outside
// gives the cone from the origin tangent to the discs D(a, r_A) and
// D(b, r_A), cut off by the capsule between D(a / tau_o, r_A / tau_o) and
// D(b / tau_o, r_A / tau_o).  The half-plane is tangent to that VO at the
// point closest to the current velocity v_A: on a cut-off disc
// (direction perpendicular to v_A - a / tau_o), on the cut-off line
// (direction -(b - a) / |b - a|, offset r_A / tau_o), or on a leg (the leg
// itself, which passes through the origin).  At a non-convex vertex the leg
// is the neighbouring edge's cut-off line; a leg that would point into the
// neighbouring edge is replaced by that edge's direction and contributes no
// half-plane (it is "foreign": the neighbour edge's own half-plane covers
// it, so unlike RVO2 no edge is skipped as already covered by another
// obstacle's).  Overlap with an edge or a convex vertex: the half-plane
// through the origin that forbids moving closer.  A circle is a
// non-moving disc: the agent half-plane above with v_B = 0, lambda = 1 and
// tau = tau_o.
//
// Velocity.  v_new = argmin |v' - v_pref| over the intersection of every
// half-plane and the disc |v'| <= max_speed: the incremental 2-D linear
// program (each half-plane in order, obstacles first, then agents by
// distance; the paper's randomised order is not needed for these sizes and
// the fixed order keeps results deterministic).  When it is infeasible,
// the 3-D linear program of the paper: minimise d such that every agent
// half-plane shifted outwards by d holds, with the obstacle half-planes
// and the speed disc kept hard.  When the obstacle half-planes alone leave
// no velocity (they meet only at v = 0, which rounding loses, or the agent
// overlaps several edges) they are first relaxed by their least largest
// violation, found by the same 3-D program over them alone; RVO2 goes on
// with a velocity that breaks one of them.  Non-overlapping discs are
// among the hard lines; overlapping discs (whose 1/dt half-plane may need
// more than max_speed) among the soft ones.

#include <cmath>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "framework/obstacles.h"

namespace mpteb {
namespace agents {

// CrowdNav's human policy defaults.
struct OrcaParams {
  double neighbor_dist = 10.0;     // m, centre distance, >= 0
  int max_neighbors = 10;          // >= 0
  double time_horizon = 5.0;       // s, against other agents, > 0
  double time_horizon_obst = 5.0;  // s, against static obstacles, > 0
};

struct OrcaAgent {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s, the current one
  double radius = 0.3;                                 // m, >= 0
  // false: this agent does not avoid (a person who ignores others, the
  // robot seen by people): the agent computing its velocity takes all of
  // the avoidance instead of half.  Not read for `self` in OrcaVelocity.
  bool reciprocal = true;
};

// A directed line: the permitted half-plane is on its left,
// { x : det(direction, x - point) >= 0 }; direction is a unit vector.
struct OrcaLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

// Static obstacles (the framework's mpteb::Obstacle list) prepared once:
// polygons (closed) and segments (open polylines of one edge) become the
// obstacle edges of the paper / RVO2 with their convexity; circles become
// non-moving discs avoided with time_horizon_obst; points are ignored.
// Polygons of either orientation are stored counter-clockwise (agents stay
// outside them); repeated consecutive vertices are dropped, a polygon left
// with two distinct vertices is a segment, and a zero-length segment (or
// polygon of one distinct point) is a disc of radius 0.  Obstacles'
// velocities are not read: everything is static.
class OrcaObstacles {
 public:
  // One end of an obstacle edge: the edge runs from `point` to the next
  // vertex's point.  A segment is two vertices, each the other's next and
  // previous, so each side of it is one edge.
  struct Vertex {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Eigen::Vector2d unit_dir = Eigen::Vector2d::UnitX();  // to next vertex
    int next = -1;
    int previous = -1;
    bool convex = true;
  };
  struct Disc {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0.0;
  };

  OrcaObstacles() = default;
  explicit OrcaObstacles(const Obstacles& obstacles);

  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<Disc>& discs() const { return discs_; }

 private:
  void AddPolyline(const std::vector<Eigen::Vector2d>& points, bool closed);

  std::vector<Vertex> vertices_;
  std::vector<Disc> discs_;
};

// Reusable buffers: pass the same one to many calls (one per thread) so that
// a call allocates nothing once the buffers have grown.
struct OrcaScratch {
  // (squared distance, index) of the candidate neighbours, edges and discs.
  std::vector<std::pair<double, int>> agents;
  std::vector<std::pair<double, int>> edges;
  std::vector<std::pair<double, int>> discs;
  std::vector<OrcaLine> lines;
  std::vector<OrcaLine> projected;
};

// The new velocity of `self` given its preferred velocity and speed limit.
// `neighbours` are candidate agents (self excluded by the caller); the
// nearest params.max_neighbors within params.neighbor_dist are used (ties in
// distance broken by index, so the result does not depend on their order
// beyond rounding).  Obstacles are considered within
// time_horizon_obst * max_speed + self.radius of self.  `scratch` may be
// null; pass one to avoid allocations per call.  The result is finite and
// within max_speed.  CHECK-fails on negative radii or max_speed, dt <= 0,
// non-positive horizons or non-finite inputs.
Eigen::Vector2d OrcaVelocity(const OrcaAgent& self,
                             const Eigen::Vector2d& preferred_velocity,
                             double max_speed,
                             const std::vector<OrcaAgent>& neighbours,
                             const OrcaObstacles& obstacles,
                             const OrcaParams& params, double dt,
                             OrcaScratch* scratch);

// ORCA cannot choose a side for two agents exactly in line (both brake and
// stay, as the tests show); turning the preferred velocity this much to the
// right settles it the way people tend to (CrowdNav jitters its scenarios'
// starts instead).
constexpr double kKeepRightAngle = 1e-3;  // rad
inline Eigen::Vector2d KeepRight(const Eigen::Vector2d& preferred) {
  const double c = std::cos(kKeepRightAngle);
  const double s = std::sin(kKeepRightAngle);
  return {c * preferred.x() + s * preferred.y(),
          -s * preferred.x() + c * preferred.y()};
}

}  // namespace agents
}  // namespace mpteb

#endif  // MPTEB_AGENTS_ORCA_H_
