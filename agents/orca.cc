#include "agents/orca.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glog/logging.h"

namespace mpteb {
namespace agents {
namespace {

using Eigen::Vector2d;

// Lines closer to parallel than this (sine of the angle) are treated as
// parallel; vectors shorter than this are treated as zero.
constexpr double kEpsilon = 1e-9;
// Consecutive polygon vertices closer than this (m) are one vertex.
constexpr double kDuplicateVertex = 1e-9;

double Det(const Vector2d& a, const Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// a rotated by +90 degrees.
Vector2d Perp(const Vector2d& a) { return Vector2d(-a.y(), a.x()); }

// a / |a|, or `fallback` when a is (nearly) zero.
Vector2d Normalized(const Vector2d& a, const Vector2d& fallback) {
  const double norm = a.norm();
  return norm > kEpsilon ? Vector2d(a / norm) : fallback;
}

double SegmentDistanceSquared(const Vector2d& a, const Vector2d& b,
                              const Vector2d& p) {
  const Vector2d ab = b - a;
  const double length_squared = ab.squaredNorm();
  double s = 0.0;
  if (length_squared > 0.0) {
    s = std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0);
  }
  return (p - (a + s * ab)).squaredNorm();
}

// The unit tangent from the origin to the disc D(rel, radius), on the left
// (side = +1) or the right (side = -1) of rel: rel rotated by
// +-asin(radius / |rel|).  leg = sqrt(|rel|^2 - radius^2) > 0.
Vector2d Leg(const Vector2d& rel, double dist_sq, double leg, double radius,
             double side) {
  return Vector2d(rel.x() * leg - side * rel.y() * radius,
                  side * rel.x() * radius + rel.y() * leg) /
         dist_sq;
}

// The ORCA line of a disc B as seen by A (the paper's agent half-plane):
// rel_position = p_B - p_A, rel_velocity = v_A - v_B, combined radius R,
// horizon tau, A's share of the avoidance lambda.
OrcaLine DiscLine(const Vector2d& velocity, const Vector2d& rel_position,
                  const Vector2d& rel_velocity, double combined_radius,
                  double tau, double dt, double lambda) {
  const double dist_sq = rel_position.squaredNorm();
  const double radius_sq = combined_radius * combined_radius;
  OrcaLine line;
  Vector2d u;
  if (dist_sq > radius_sq) {
    const Vector2d w = rel_velocity - rel_position / tau;
    const double w_length_sq = w.squaredNorm();
    const double dot = w.dot(rel_position);
    if (dot < 0.0 && dot * dot > radius_sq * w_length_sq) {
      // Closest to the cut-off disc (w is non-zero here: dot < 0).
      const double w_length = std::sqrt(w_length_sq);
      const Vector2d unit_w = w / w_length;
      line.direction = Vector2d(unit_w.y(), -unit_w.x());
      u = (combined_radius / tau - w_length) * unit_w;
    } else {
      // Closest to a leg.
      const double leg = std::sqrt(dist_sq - radius_sq);
      if (Det(rel_position, w) > 0.0) {
        line.direction = Leg(rel_position, dist_sq, leg, combined_radius, 1.0);
      } else {
        line.direction =
            -Leg(rel_position, dist_sq, leg, combined_radius, -1.0);
      }
      u = rel_velocity.dot(line.direction) * line.direction - rel_velocity;
    }
  } else {
    // Overlap: leave the cut-off disc of horizon dt, i.e. separate within
    // one step.  With w = 0 (coincident and at rest relative to each
    // other) no direction is preferred; push away from B, or along +x when
    // the centres coincide too.
    const Vector2d w = rel_velocity - rel_position / dt;
    const double w_length = w.norm();
    const Vector2d unit_w = w_length > kEpsilon
                                ? Vector2d(w / w_length)
                                : Normalized(-rel_position, Vector2d::UnitX());
    line.direction = Vector2d(unit_w.y(), -unit_w.x());
    u = (combined_radius / dt - w_length) * unit_w;
  }
  line.point = velocity + lambda * u;
  return line;
}

// Adds the half-plane of obstacle edge `first` (from its vertex to the
// next), if any, for an agent at `position` with velocity `velocity`
// (RVO2's construction; see the header comment).
void AddEdgeLine(const std::vector<OrcaObstacles::Vertex>& vertices, int first,
                 const Vector2d& position, const Vector2d& velocity,
                 double radius, double inv_tau, std::vector<OrcaLine>* lines) {
  const OrcaObstacles::Vertex* v1 = &vertices[first];
  const OrcaObstacles::Vertex* v2 = &vertices[v1->next];
  const Vector2d rel1 = v1->point - position;
  const Vector2d rel2 = v2->point - position;

  // RVO2 skips an edge whose cut-off discs are both on the forbidden side
  // of an earlier line (its velocity obstacle is excluded already).  Not
  // here: a neighbouring edge whose velocity projects on its foreign leg
  // relies on this edge's own line, and an earlier line from another
  // obstacle need not cover that part (agents then entered boxes within
  // the horizon in random scenes; tests/agents/orca_test.cc).  The extra
  // lines are redundant or slightly conservative.
  const double dist_sq1 = rel1.squaredNorm();
  const double dist_sq2 = rel2.squaredNorm();
  const double radius_sq = radius * radius;
  const Vector2d edge = v2->point - v1->point;
  const double s = -rel1.dot(edge) / edge.squaredNorm();
  const double dist_sq_line = (-rel1 - s * edge).squaredNorm();

  // Overlap: forbid moving closer (a line through the origin).  A
  // non-convex vertex is covered by its two edges.
  if (s < 0.0 && dist_sq1 <= radius_sq) {
    if (v1->convex) {
      lines->push_back(
          {Vector2d::Zero(), Normalized(Perp(rel1), -v1->unit_dir)});
    }
    return;
  }
  if (s > 1.0 && dist_sq2 <= radius_sq) {
    // The next edge handles v2 unless it faces away from the agent.
    if (v2->convex && Det(rel2, v2->unit_dir) >= 0.0) {
      lines->push_back(
          {Vector2d::Zero(), Normalized(Perp(rel2), -v1->unit_dir)});
    }
    return;
  }
  if (s >= 0.0 && s <= 1.0 && dist_sq_line <= radius_sq) {
    lines->push_back({Vector2d::Zero(), -v1->unit_dir});
    return;
  }

  // No overlap, so |rel1|, |rel2| > radius below.  Seen obliquely, both
  // legs come from one vertex; at a non-convex vertex the leg is the edge's
  // own line.
  Vector2d left_leg;
  Vector2d right_leg;
  if (s < 0.0 && dist_sq_line <= radius_sq) {
    if (!v1->convex) return;
    v2 = v1;
    const double leg1 = std::sqrt(dist_sq1 - radius_sq);
    left_leg = Leg(rel1, dist_sq1, leg1, radius, 1.0);
    right_leg = Leg(rel1, dist_sq1, leg1, radius, -1.0);
  } else if (s > 1.0 && dist_sq_line <= radius_sq) {
    if (!v2->convex) return;
    v1 = v2;
    const double leg2 = std::sqrt(dist_sq2 - radius_sq);
    left_leg = Leg(rel2, dist_sq2, leg2, radius, 1.0);
    right_leg = Leg(rel2, dist_sq2, leg2, radius, -1.0);
  } else {
    if (v1->convex) {
      left_leg =
          Leg(rel1, dist_sq1, std::sqrt(dist_sq1 - radius_sq), radius, 1.0);
    } else {
      left_leg = -v1->unit_dir;
    }
    if (v2->convex) {
      right_leg =
          Leg(rel2, dist_sq2, std::sqrt(dist_sq2 - radius_sq), radius, -1.0);
    } else {
      right_leg = v1->unit_dir;
    }
  }

  // A leg at a convex vertex never points into the neighbouring edge: take
  // that edge's direction, and add no line if the velocity projects on it
  // (the neighbouring edge gives that line).
  const OrcaObstacles::Vertex& left_neighbour = vertices[v1->previous];
  bool left_foreign = false;
  bool right_foreign = false;
  if (v1->convex && Det(left_leg, -left_neighbour.unit_dir) >= 0.0) {
    left_leg = -left_neighbour.unit_dir;
    left_foreign = true;
  }
  if (v2->convex && Det(right_leg, v2->unit_dir) <= 0.0) {
    right_leg = v2->unit_dir;
    right_foreign = true;
  }

  const Vector2d left_cutoff = inv_tau * (v1->point - position);
  const Vector2d right_cutoff = inv_tau * (v2->point - position);
  const Vector2d cutoff_vec = right_cutoff - left_cutoff;
  const bool one_vertex = v1 == v2;
  const double t = one_vertex ? 0.5
                              : (velocity - left_cutoff).dot(cutoff_vec) /
                                    cutoff_vec.squaredNorm();
  const double t_left = (velocity - left_cutoff).dot(left_leg);
  const double t_right = (velocity - right_cutoff).dot(right_leg);

  // Closest to a cut-off disc.  (velocity - cutoff is non-zero here: the
  // conditions need t_left or t_right < 0.)
  if ((t < 0.0 && t_left < 0.0) ||
      (one_vertex && t_left < 0.0 && t_right < 0.0)) {
    const Vector2d unit_w =
        Normalized(velocity - left_cutoff, -Perp(v1->unit_dir));
    lines->push_back({left_cutoff + radius * inv_tau * unit_w,
                      Vector2d(unit_w.y(), -unit_w.x())});
    return;
  }
  if (t > 1.0 && t_right < 0.0) {
    const Vector2d unit_w =
        Normalized(velocity - right_cutoff, -Perp(v1->unit_dir));
    lines->push_back({right_cutoff + radius * inv_tau * unit_w,
                      Vector2d(unit_w.y(), -unit_w.x())});
    return;
  }

  // Closest to the cut-off line or a leg.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dist_sq_cutoff =
      (t < 0.0 || t > 1.0 || one_vertex)
          ? kInf
          : (velocity - (left_cutoff + t * cutoff_vec)).squaredNorm();
  const double dist_sq_left =
      t_left < 0.0
          ? kInf
          : (velocity - (left_cutoff + t_left * left_leg)).squaredNorm();
  const double dist_sq_right =
      t_right < 0.0
          ? kInf
          : (velocity - (right_cutoff + t_right * right_leg)).squaredNorm();
  OrcaLine line;
  if (dist_sq_cutoff <= dist_sq_left && dist_sq_cutoff <= dist_sq_right) {
    line.direction = -v1->unit_dir;
    line.point = left_cutoff + radius * inv_tau * Perp(line.direction);
  } else if (dist_sq_left <= dist_sq_right) {
    if (left_foreign) return;
    line.direction = left_leg;
    line.point = left_cutoff + radius * inv_tau * Perp(line.direction);
  } else {
    if (right_foreign) return;
    line.direction = -right_leg;
    line.point = right_cutoff + radius * inv_tau * Perp(line.direction);
  }
  lines->push_back(line);
}

// The 1-D program on line `line_no`: the point of the line within the
// disc |x| <= radius and the half-planes of lines[0, line_no) closest to
// `optimum` (or furthest along it when `direction_opt`).  False when that
// part of the line is empty.
bool LinearProgram1(const std::vector<OrcaLine>& lines, int line_no,
                    double radius, const Vector2d& optimum, bool direction_opt,
                    Vector2d* result) {
  const OrcaLine& line = lines[line_no];
  const double dot = line.point.dot(line.direction);
  const double discriminant =
      dot * dot + radius * radius - line.point.squaredNorm();
  if (discriminant < 0.0) return false;  // the disc misses the line
  const double sqrt_discriminant = std::sqrt(discriminant);
  double t_left = -dot - sqrt_discriminant;
  double t_right = -dot + sqrt_discriminant;
  for (int i = 0; i < line_no; ++i) {
    const double denominator = Det(line.direction, lines[i].direction);
    const double numerator =
        Det(lines[i].direction, line.point - lines[i].point);
    if (std::abs(denominator) <= kEpsilon) {
      // Parallel: all of the line is on one side of line i.
      if (numerator < 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return false;
  }
  double t;
  if (direction_opt) {
    t = optimum.dot(line.direction) > 0.0 ? t_right : t_left;
  } else {
    t = std::clamp(line.direction.dot(optimum - line.point), t_left, t_right);
  }
  *result = line.point + t * line.direction;
  return true;
}

// The incremental 2-D program over all of `lines` in order (Seidel's
// algorithm without the shuffle).  Returns lines.size() on success, else
// the index of the line that made it infeasible, with *result the optimum
// of the lines before it.
int LinearProgram2(const std::vector<OrcaLine>& lines, double radius,
                   const Vector2d& optimum, bool direction_opt,
                   Vector2d* result) {
  if (direction_opt) {
    *result = optimum * radius;  // optimum is a unit vector here
  } else if (optimum.squaredNorm() > radius * radius) {
    *result = optimum * (radius / optimum.norm());
  } else {
    *result = optimum;
  }
  const int n = static_cast<int>(lines.size());
  for (int i = 0; i < n; ++i) {
    if (Det(lines[i].direction, lines[i].point - *result) > 0.0) {
      const Vector2d before = *result;
      if (!LinearProgram1(lines, i, radius, optimum, direction_opt, result)) {
        *result = before;
        return i;
      }
    }
  }
  return n;
}

// The paper's 3-D program for an infeasible 2-D one: the velocity that
// minimises the largest distance d by which it violates lines[num_hard,
// end), keeping lines[0, num_hard) and the disc.  For each line i still
// violated by more than the current d, the optimum lies where line i's
// violation equals another's: the bisectors with lines [num_hard, i) form a 2-D
// program solved for the direction away from line i.
void LinearProgram3(const std::vector<OrcaLine>& lines, int num_hard, int begin,
                    int end, double radius, std::vector<OrcaLine>* projected,
                    Vector2d* result) {
  double distance = 0.0;
  for (int i = begin; i < end; ++i) {
    if (Det(lines[i].direction, lines[i].point - *result) <= distance) {
      continue;
    }
    projected->assign(lines.begin(), lines.begin() + num_hard);
    for (int j = num_hard; j < i; ++j) {
      OrcaLine line;
      const double determinant = Det(lines[i].direction, lines[j].direction);
      if (std::abs(determinant) <= kEpsilon) {
        // Parallel lines pointing the same way: j is implied by i.
        if (lines[i].direction.dot(lines[j].direction) > 0.0) continue;
        line.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        line.point = lines[i].point +
                     (Det(lines[j].direction, lines[i].point - lines[j].point) /
                      determinant) *
                         lines[i].direction;
      }
      // Not parallel-same-way, so the difference is not zero.
      line.direction = (lines[j].direction - lines[i].direction).normalized();
      projected->push_back(line);
    }
    const Vector2d before = *result;
    if (LinearProgram2(*projected, radius, Perp(lines[i].direction), true,
                       result) < static_cast<int>(projected->size())) {
      // The previous result is feasible for this program by construction;
      // failing is rounding, so keep it.
      *result = before;
    }
    distance = Det(lines[i].direction, lines[i].point - *result);
  }
}

}  // namespace

OrcaObstacles::OrcaObstacles(const Obstacles& obstacles) {
  for (const Obstacle& obstacle : obstacles) {
    for (const Vector2d& p : obstacle.points) CHECK(p.allFinite());
    switch (obstacle.type) {
      case Obstacle::Type::kPoint:
        break;
      case Obstacle::Type::kCircle:
        CHECK_EQ(obstacle.points.size(), 1u);
        CHECK_GE(obstacle.radius, 0.0);
        discs_.push_back({obstacle.points[0], obstacle.radius});
        break;
      case Obstacle::Type::kSegment:
        CHECK_EQ(obstacle.points.size(), 2u);
        AddPolyline(obstacle.points, false);
        break;
      case Obstacle::Type::kPolygon:
        CHECK_GE(obstacle.points.size(), 3u);
        AddPolyline(obstacle.points, true);
        break;
    }
  }
}

void OrcaObstacles::AddPolyline(const std::vector<Vector2d>& points,
                                bool closed) {
  std::vector<Vector2d> distinct;
  for (const Vector2d& p : points) {
    if (distinct.empty() || (p - distinct.back()).norm() > kDuplicateVertex) {
      distinct.push_back(p);
    }
  }
  while (distinct.size() > 1 &&
         (distinct.back() - distinct.front()).norm() <= kDuplicateVertex) {
    distinct.pop_back();
  }
  if (distinct.size() == 1) {
    discs_.push_back({distinct[0], 0.0});
    return;
  }
  if (distinct.size() > 2) {
    CHECK(closed);
    // Counter-clockwise (positive shoelace area), so that the outside of
    // every edge is on its right, as the half-plane construction expects.
    double twice_area = 0.0;
    for (size_t i = 0; i < distinct.size(); ++i) {
      twice_area += Det(distinct[i], distinct[(i + 1) % distinct.size()]);
    }
    if (twice_area < 0.0) std::reverse(distinct.begin(), distinct.end());
  }
  const int first = static_cast<int>(vertices_.size());
  const int n = static_cast<int>(distinct.size());
  for (int i = 0; i < n; ++i) {
    Vertex v;
    v.point = distinct[i];
    v.next = first + (i + 1) % n;
    v.previous = first + (i + n - 1) % n;
    v.unit_dir = (distinct[(i + 1) % n] - distinct[i]).normalized();
    // A segment's two ends are convex; a polygon's vertex is convex when
    // the boundary turns left (or goes straight) there.
    v.convex = n == 2 || Det(distinct[i] - distinct[(i + n - 1) % n],
                             distinct[(i + 1) % n] - distinct[i]) >= 0.0;
    vertices_.push_back(v);
  }
}

Eigen::Vector2d OrcaVelocity(const OrcaAgent& self,
                             const Eigen::Vector2d& preferred_velocity,
                             double max_speed,
                             const std::vector<OrcaAgent>& neighbours,
                             const OrcaObstacles& obstacles,
                             const OrcaParams& params, double dt,
                             OrcaScratch* scratch) {
  CHECK_GE(self.radius, 0.0);
  CHECK(std::isfinite(max_speed));
  CHECK_GE(max_speed, 0.0);
  CHECK_GT(dt, 0.0);
  CHECK_GT(params.time_horizon, 0.0);
  CHECK_GT(params.time_horizon_obst, 0.0);
  CHECK_GE(params.max_neighbors, 0);
  CHECK_GE(params.neighbor_dist, 0.0);
  CHECK(self.position.allFinite() && self.velocity.allFinite());
  CHECK(preferred_velocity.allFinite());

  OrcaScratch local;
  OrcaScratch& s = scratch != nullptr ? *scratch : local;
  s.agents.clear();
  s.edges.clear();
  s.discs.clear();
  s.lines.clear();

  // Obstacles within reach, seen from outside (or on the edge's line).  A
  // linear scan: scenes have tens to a few hundred edges, where a k-d tree
  // (RVO2's) would not pay for itself.
  const Vector2d& position = self.position;
  const double reach = params.time_horizon_obst * max_speed + self.radius;
  const std::vector<OrcaObstacles::Vertex>& vertices = obstacles.vertices();
  for (int i = 0; i < static_cast<int>(vertices.size()); ++i) {
    const Vector2d& a = vertices[i].point;
    const Vector2d& b = vertices[vertices[i].next].point;
    if (Det(b - a, position - a) > 0.0) continue;  // inside this edge
    const double dist_sq = SegmentDistanceSquared(a, b, position);
    if (dist_sq < reach * reach) s.edges.emplace_back(dist_sq, i);
  }
  const std::vector<OrcaObstacles::Disc>& discs = obstacles.discs();
  for (int i = 0; i < static_cast<int>(discs.size()); ++i) {
    const double distance = (discs[i].centre - position).norm();
    if (distance < reach + discs[i].radius) {
      s.discs.emplace_back(distance * distance, i);
    }
  }
  const double neighbor_dist_sq = params.neighbor_dist * params.neighbor_dist;
  for (int i = 0; i < static_cast<int>(neighbours.size()); ++i) {
    const OrcaAgent& other = neighbours[i];
    CHECK_GE(other.radius, 0.0);
    CHECK(other.position.allFinite() && other.velocity.allFinite());
    const double dist_sq = (other.position - position).squaredNorm();
    if (dist_sq < neighbor_dist_sq) s.agents.emplace_back(dist_sq, i);
  }
  // Nearest first, ties by index: (distance, index) pairs compare so.
  std::sort(s.edges.begin(), s.edges.end());
  std::sort(s.discs.begin(), s.discs.end());
  if (static_cast<int>(s.agents.size()) > params.max_neighbors) {
    std::partial_sort(s.agents.begin(), s.agents.begin() + params.max_neighbors,
                      s.agents.end());
    s.agents.resize(params.max_neighbors);
  } else {
    std::sort(s.agents.begin(), s.agents.end());
  }

  // Hard lines: edges, then discs that do not overlap (v = 0 satisfies all
  // of them, so they are feasible together).  Soft lines: overlapping
  // discs (their 1/dt line may need more than max_speed), then agents.
  const double inv_tau_obst = 1.0 / params.time_horizon_obst;
  int num_hard = 0;
  for (const auto& [dist_sq, i] : s.edges) {
    AddEdgeLine(vertices, i, position, self.velocity, self.radius, inv_tau_obst,
                &s.lines);
  }
  for (const bool overlapping : {false, true}) {
    if (overlapping) num_hard = static_cast<int>(s.lines.size());
    for (const auto& [dist_sq, i] : s.discs) {
      const double combined_radius = self.radius + discs[i].radius;
      if ((dist_sq <= combined_radius * combined_radius) != overlapping) {
        continue;
      }
      s.lines.push_back(DiscLine(self.velocity, discs[i].centre - position,
                                 self.velocity, combined_radius,
                                 params.time_horizon_obst, dt, 1.0));
    }
  }
  for (const auto& [dist_sq, i] : s.agents) {
    const OrcaAgent& other = neighbours[i];
    s.lines.push_back(DiscLine(self.velocity, other.position - position,
                               self.velocity - other.velocity,
                               self.radius + other.radius, params.time_horizon,
                               dt, other.reciprocal ? 0.5 : 1.0));
  }

  const int num_lines = static_cast<int>(s.lines.size());
  Vector2d result;
  int failed =
      LinearProgram2(s.lines, max_speed, preferred_velocity, false, &result);
  if (failed < num_hard) {
    // The obstacle lines alone leave no velocity: a pocket whose lines meet
    // only at v = 0 (lost to rounding), or overlap with several edges.  RVO2
    // goes on with a velocity that breaks them; instead relax every
    // obstacle line by the least largest violation (the 3-D program over
    // them alone), then solve as usual.  LinearProgram2 stopped at the same
    // line and result as it would on the obstacle lines alone.
    LinearProgram3(s.lines, 0, failed, num_hard, max_speed, &s.projected,
                   &result);
    double violation = 0.0;
    for (int i = 0; i < num_hard; ++i) {
      violation = std::max(
          violation, Det(s.lines[i].direction, s.lines[i].point - result));
    }
    const double shift = violation + kEpsilon;
    for (int i = 0; i < num_hard; ++i) {
      OrcaLine& line = s.lines[i];
      line.point += shift * Vector2d(line.direction.y(), -line.direction.x());
    }
    failed =
        LinearProgram2(s.lines, max_speed, preferred_velocity, false, &result);
  }
  if (failed < num_lines) {
    LinearProgram3(s.lines, num_hard, failed, num_lines, max_speed,
                   &s.projected, &result);
  }
  CHECK(result.allFinite());
  return result;
}

}  // namespace agents
}  // namespace mpteb
