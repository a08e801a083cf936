#ifndef MPTEB_PLANNERS_H_SIGNATURE_H_
#define MPTEB_PLANNERS_H_SIGNATURE_H_

// Homotopy classes of paths among obstacles, and the search for the
// shortest path of each class on a visibility graph.
//
// The H-signature of Bhattacharya et al. (2012), which teb_local_planner
// uses, integrates F(z) = f0(z) / prod_l (z - z_l) along the path, one pole
// ("charge") z_l per obstacle; by the residue theorem it is
// sum_l A_l (ln|..| + i theta_l), where theta_l is the angle the path winds
// around z_l.  Two paths with the same ends are in the same class exactly
// when every theta_l agrees, and then the theta_l differ by whole turns
// otherwise.  So instead of the weighted complex sum (whose comparison needs
// teb's h_signature_threshold) we keep the per-obstacle components as
// integers: the winding number around z_l of the closed curve "path, then
// straight back from its end to its start".  The straight line is class 0
// (all zeros); passing one obstacle on the other side changes its entry by
// +-1.  Comparison is exact integer equality, so no threshold is needed
// (TebConfig::h_signature_threshold is not used).  Like the complex
// H-signature this is a homology invariant (which side of each obstacle),
// which for obstacles in the plane is what tells the bands apart.

#include <string>
#include <vector>

#include "Eigen/Core"
#include "planners/visibility_graph.h"

namespace mpteb {

// Winding number per charge (see above).
using HSignature = std::vector<int>;

// The segment a -> b's contribution to the winding number around c of a
// closed polyline (Sunday's crossing rule with a rightward ray from c).
// Exactly antisymmetric, Crossing(a, b, c) == -Crossing(b, a, c), even for c
// on the segment, so sums over a path and its closing line are consistent
// between all paths with the same ends.
int WindingCrossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c);

// H-signature of the polyline `path` (>= 1 point) among `charges`.
HSignature ComputeHSignature(const std::vector<Eigen::Vector2d>& path,
                             const std::vector<Eigen::Vector2d>& charges);

// Angle (rad, signed, counter-clockwise positive) that the open polyline
// winds around each charge.
std::vector<double> WindingAngles(const std::vector<Eigen::Vector2d>& path,
                                  const std::vector<Eigen::Vector2d>& charges);

// "0 +1 0 -1" style, for printing; "-" for no charges.
std::string HSignatureString(const HSignature& signature);

struct ClassPath {
  std::vector<Eigen::Vector2d> points;  // start ... goal
  HSignature signature;
  double length = 0.0;
};

struct ClassSearchStats {
  int expansions = 0;
  // The search stopped at max_expansions before finding max_classes.
  bool truncated = false;
};

// The shortest start-to-goal path of each of up to `max_classes` homotopy
// classes, shortest first: A* (Euclidean heuristic) over states (graph node,
// H-signature so far), a class counted when its first path reaches the goal
// (Bhattacharya's H-augmented graph search).  Only arcs that do not go
// backwards (against goal - start) are used, as in teb's graphs: this keeps
// out classes that double back through a gap and wind around obstacles on
// both sides, but also leaves no class for a start that has to back out of
// a pocket (the planner then falls back to the straight line).  Pruned too:
// paths that visit a node twice, and classes that wind around an obstacle by
// a full turn or more.  Stops after `max_expansions` state expansions.
std::vector<ClassPath> FindClassPaths(const VisibilityGraph& graph,
                                      int max_classes,
                                      int max_expansions = 20000,
                                      ClassSearchStats* stats = nullptr);

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_H_SIGNATURE_H_
