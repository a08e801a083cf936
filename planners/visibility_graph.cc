#include "planners/visibility_graph.h"

// The only file of the project that includes CGAL (see the header).
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <limits>
#include <numeric>
#include <utility>

#include "glog/logging.h"

namespace mpteb {
namespace {

// Hulls and simplicity tests construct nothing new: inexact constructions
// (with exact, filtered predicates) are enough.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
// The union needs exact constructions: with inexact ones the computed
// intersection points are off their segments, which breaks the arrangement
// (seen: CGAL's precondition failed in a debug build, and with NDEBUG the
// hole inside a ring of 12 obstacles silently vanished).  It only runs on
// groups of overlapping obstacles (~50 us for two octagons, ~0.8 ms for a
// ring of 12 decagons).
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = ExactKernel::Point_2;
using ExactPolygon = CGAL::Polygon_2<ExactKernel>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<ExactKernel>;

using Ring = std::vector<Eigen::Vector2d>;

// Every inflated shape grows by this much beyond its inflation, so that
// shapes that exactly touch overlap a little: their union is then one
// simple region instead of two pinched at a point (which would leave a
// zero-width "gap" in the graph).
constexpr double kMergeSlack = 1e-4;
// Nodes sit this far outside the boundary corner they stand for.
constexpr double kNodeOffset = 1e-5;
// Smallest inflation; obstacles nearer than 2x this to start or goal are
// left out (see the header).
constexpr double kMinInflation = 0.005;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// (b - a) x (c - a): > 0 when a -> b -> c turns left.
double Orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
              const Eigen::Vector2d& c) {
  return Cross(b - a, c - a);
}

bool OnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
               const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed test: touching and collinear overlap count.
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double o1 = Orient(a, b, c);
  const double o2 = Orient(a, b, d);
  const double o3 = Orient(c, d, a);
  const double o4 = Orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) &&
      ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return true;
  }
  return (o1 == 0 && OnSegment(a, b, c)) || (o2 == 0 && OnSegment(a, b, d)) ||
         (o3 == 0 && OnSegment(c, d, a)) || (o4 == 0 && OnSegment(c, d, b));
}

// Even-odd crossings of a rightward ray from p with a ring.
bool RingCrossingsOdd(const Ring& ring, const Eigen::Vector2d& p) {
  bool odd = false;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) +
                       a.x();
      if (p.x() < x) odd = !odd;
    }
  }
  return odd;
}

bool RegionContains(const InflatedRegion& region, const Eigen::Vector2d& p) {
  if (p.x() < region.min.x() || p.x() > region.max.x() ||
      p.y() < region.min.y() || p.y() > region.max.y()) {
    return false;
  }
  bool inside = RingCrossingsOdd(region.outer, p);
  for (const Ring& hole : region.holes) {
    if (RingCrossingsOdd(hole, p)) inside = !inside;
  }
  return inside;
}

double SignedArea(const Ring& ring) {
  double area = 0.0;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    area += Cross(ring[j], ring[i]);
  }
  return 0.5 * area;
}

Ring ConvexHull(const std::vector<Eigen::Vector2d>& points) {
  std::vector<CgalPoint> in;
  in.reserve(points.size());
  for (const Eigen::Vector2d& p : points) in.emplace_back(p.x(), p.y());
  std::vector<CgalPoint> out;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  Ring hull;
  hull.reserve(out.size());
  for (const CgalPoint& p : out) hull.emplace_back(p.x(), p.y());
  return hull;  // counter-clockwise
}

// Regular polygon circumscribing the disc of `radius` around c.
void AppendRegularPolygon(const Eigen::Vector2d& c, double radius, int sides,
                          std::vector<Eigen::Vector2d>* out) {
  const double r = radius / std::cos(M_PI / sides);
  for (int k = 0; k < sides; ++k) {
    // Half-step phase: flat sides face the axes, as obstacles on a grid
    // usually do.
    const double a = (k + 0.5) * 2.0 * M_PI / sides;
    out->emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
}

// Enough sides that the polygon reaches at most kCircleTolerance beyond a
// large disc (r (1 / cos(pi / n) - 1) ~ r (pi / n)^2 / 2), at least `sides`.
constexpr double kCircleTolerance = 0.05;  // m
int CircleSides(double radius, int sides) {
  const int needed = static_cast<int>(
      std::ceil(M_PI / std::sqrt(2.0 * kCircleTolerance / radius)));
  return std::max(sides, std::min(needed, 32));
}

bool IsConvex(const Ring& ring) {
  const size_t n = ring.size();
  if (n < 3) return false;
  double sign = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double o = Orient(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]);
    if (o == 0.0) continue;
    if (sign == 0.0) sign = o;
    if ((o > 0) != (sign > 0)) return false;
  }
  return sign != 0.0;
}

bool IsSimple(const Ring& ring) {
  std::vector<CgalPoint> points;
  for (const Eigen::Vector2d& p : ring) points.emplace_back(p.x(), p.y());
  const CgalPolygon polygon(points.begin(), points.end());
  return polygon.is_simple();
}

// An obstacle grown by `inflation`: one or more counter-clockwise rings whose
// union is the shape (one convex ring except for non-convex polygons).
struct InflatedShape {
  std::vector<Ring> pieces;
  bool convex = true;
  Eigen::Vector2d min, max;
};

InflatedShape Inflate(const Obstacle& o, double inflation, int sides) {
  InflatedShape shape;
  const double r = inflation + kMergeSlack;
  std::vector<Eigen::Vector2d> points;
  switch (o.type) {
    case Obstacle::Type::kPoint:
      AppendRegularPolygon(o.points[0], r, sides, &points);
      shape.pieces.push_back(points);
      break;
    case Obstacle::Type::kCircle:
      AppendRegularPolygon(o.points[0], o.radius + r,
                           CircleSides(o.radius + r, sides), &points);
      shape.pieces.push_back(points);
      break;
    case Obstacle::Type::kSegment:
      AppendRegularPolygon(o.points[0], r, sides, &points);
      AppendRegularPolygon(o.points[1], r, sides, &points);
      shape.pieces.push_back(ConvexHull(points));
      break;
    case Obstacle::Type::kPolygon: {
      Ring ring = o.points;
      if (IsConvex(ring) || !IsSimple(ring)) {
        // A self-intersecting polygon (bad input that the edges tolerate)
        // is replaced by its hull: conservative.
        for (const Eigen::Vector2d& v : o.points) {
          AppendRegularPolygon(v, r, sides, &points);
        }
        shape.pieces.push_back(ConvexHull(points));
      } else {
        // Minkowski sum with the regular polygon: the polygon itself plus
        // one capsule per edge, merged later by the union.
        shape.convex = false;
        if (SignedArea(ring) < 0) std::reverse(ring.begin(), ring.end());
        shape.pieces.push_back(ring);
        const size_t n = ring.size();
        for (size_t i = 0; i < n; ++i) {
          points.clear();
          AppendRegularPolygon(ring[i], r, sides, &points);
          AppendRegularPolygon(ring[(i + 1) % n], r, sides, &points);
          shape.pieces.push_back(ConvexHull(points));
        }
      }
      break;
    }
  }
  shape.min = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  shape.max = -shape.min;
  for (const Ring& ring : shape.pieces) {
    for (const Eigen::Vector2d& p : ring) {
      shape.min = shape.min.cwiseMin(p);
      shape.max = shape.max.cwiseMax(p);
    }
  }
  return shape;
}

bool ShapeContains(const InflatedShape& shape, const Eigen::Vector2d& p) {
  if (p.x() < shape.min.x() || p.x() > shape.max.x() ||
      p.y() < shape.min.y() || p.y() > shape.max.y()) {
    return false;
  }
  for (const Ring& ring : shape.pieces) {
    if (RingCrossingsOdd(ring, p)) return true;
  }
  return false;
}

bool RingsOverlap(const Ring& a, const Ring& b) {
  for (size_t i = 0, j = a.size() - 1; i < a.size(); j = i++) {
    for (size_t k = 0, l = b.size() - 1; k < b.size(); l = k++) {
      if (SegmentsIntersect(a[j], a[i], b[l], b[k])) return true;
    }
  }
  return RingCrossingsOdd(a, b[0]) || RingCrossingsOdd(b, a[0]);
}

bool ShapesOverlap(const InflatedShape& a, const InflatedShape& b) {
  if (a.max.x() < b.min.x() || b.max.x() < a.min.x() ||
      a.max.y() < b.min.y() || b.max.y() < a.min.y()) {
    return false;
  }
  for (const Ring& ra : a.pieces) {
    for (const Ring& rb : b.pieces) {
      if (RingsOverlap(ra, rb)) return true;
    }
  }
  return false;
}

int Find(std::vector<int>* parent, int i) {
  while ((*parent)[i] != i) {
    (*parent)[i] = (*parent)[(*parent)[i]];
    i = (*parent)[i];
  }
  return i;
}

// A point strictly inside the obstacle's own (not inflated) shape: the
// centre, or for a polygon its vertex mean when that is inside, else the
// middle of the widest inside interval of the horizontal line through it.
Eigen::Vector2d InteriorPoint(const Obstacle& o) {
  const Eigen::Vector2d c = o.Centroid();
  if (o.type != Obstacle::Type::kPolygon || RingCrossingsOdd(o.points, c)) {
    return c;
  }
  // Off any vertex's height, so that the crossings are proper.
  double y = c.y();
  for (int attempt = 0; attempt < 8; ++attempt) {
    bool on_vertex = false;
    for (const Eigen::Vector2d& v : o.points) on_vertex |= v.y() == y;
    if (!on_vertex) break;
    y += 1e-7 * (attempt + 1);
  }
  std::vector<double> xs;
  const Ring& ring = o.points;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[j];
    if ((a.y() > y) != (b.y() > y)) {
      xs.push_back((b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x());
    }
  }
  std::sort(xs.begin(), xs.end());
  double best_width = -1.0;
  Eigen::Vector2d best = c;
  for (size_t i = 0; i + 1 < xs.size(); i += 2) {
    if (xs[i + 1] - xs[i] > best_width) {
      best_width = xs[i + 1] - xs[i];
      best = Eigen::Vector2d(0.5 * (xs[i] + xs[i + 1]), y);
    }
  }
  return best;
}

ExactPolygon ToExact(const Ring& ring) {
  std::vector<ExactPoint> points;
  points.reserve(ring.size());
  for (const Eigen::Vector2d& p : ring) points.emplace_back(p.x(), p.y());
  ExactPolygon polygon(points.begin(), points.end());
  if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
  return polygon;
}

Ring FromExact(const ExactPolygon& polygon) {
  Ring ring;
  ring.reserve(polygon.size());
  for (auto it = polygon.vertices_begin(); it != polygon.vertices_end(); ++it) {
    ring.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
  }
  return ring;
}

void SetBoundingBox(InflatedRegion* region) {
  region->min = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  region->max = -region->min;
  for (const Eigen::Vector2d& p : region->outer) {
    region->min = region->min.cwiseMin(p);
    region->max = region->max.cwiseMax(p);
  }
}

// Direction tests for the reduced graph: a line from corner v towards w is
// tangent to the boundary at v when v's two boundary neighbours are not on
// strictly opposite sides of it.
bool Tangent(const Eigen::Vector2d& v, const Eigen::Vector2d& prev,
             const Eigen::Vector2d& next, const Eigen::Vector2d& w) {
  const double o1 = Orient(v, w, prev);
  const double o2 = Orient(v, w, next);
  return !((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0));
}

}  // namespace

VisibilityGraph::VisibilityGraph(const Obstacles& obstacles,
                                 const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal,
                                 const VisibilityGraphOptions& options) {
  CHECK_GE(options.circle_sides, 3);
  CHECK_GE(options.inflation, 0.0);
  nodes_ = {start, goal};
  corners_.resize(2);
  BuildRegions(obstacles, options, start, goal);
  start_free_ = PointIsFree(start);
  goal_free_ = PointIsFree(goal);
  BuildNodesAndArcs();
}

int VisibilityGraph::NumArcs() const {
  size_t n = 0;
  for (const std::vector<Arc>& a : arcs_) n += a.size();
  return static_cast<int>(n / 2);
}

void VisibilityGraph::BuildRegions(const Obstacles& obstacles,
                                   const VisibilityGraphOptions& options,
                                   const Eigen::Vector2d& start,
                                   const Eigen::Vector2d& goal) {
  const int n = static_cast<int>(obstacles.size());
  inflation_.assign(n, -1.0);
  std::vector<InflatedShape> shapes(n);
  std::vector<int> used;
  for (int i = 0; i < n; ++i) {
    const Obstacle& o = obstacles[i];
    const double nearest = std::min(o.Distance(start), o.Distance(goal));
    if (!(nearest >= 2.0 * kMinInflation)) continue;  // also NaN
    // The polygons reach inflation / cos(pi / sides) beyond the shape, so
    // this keeps start and goal at about twice the polygon's reach.
    const double limit =
        0.5 * nearest * std::cos(M_PI / options.circle_sides) - kMergeSlack;
    const bool person = o.id >= 0 || o.IsDynamic();
    const double wanted = person && options.person_inflation >= 0.0
                              ? options.person_inflation
                              : options.inflation;
    double inflation = std::max(kMinInflation, std::min(wanted, limit));
    InflatedShape shape = Inflate(o, inflation, options.circle_sides);
    // Circles' polygons reach further (their error grows with the radius):
    // shrink until start and goal are outside.
    while (ShapeContains(shape, start) || ShapeContains(shape, goal)) {
      if (inflation <= kMinInflation) break;
      inflation = std::max(kMinInflation, 0.5 * inflation);
      shape = Inflate(o, inflation, options.circle_sides);
    }
    if (ShapeContains(shape, start) || ShapeContains(shape, goal)) continue;
    inflation_[i] = inflation;
    shapes[i] = std::move(shape);
    used.push_back(i);
    charges_.push_back(InteriorPoint(o));
    charge_obstacles_.push_back(i);
  }

  // Groups of overlapping shapes (union-find over pairs).
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t a = 0; a < used.size(); ++a) {
    for (size_t b = a + 1; b < used.size(); ++b) {
      const int i = used[a], j = used[b];
      if (Find(&parent, i) == Find(&parent, j)) continue;
      if (ShapesOverlap(shapes[i], shapes[j])) {
        parent[Find(&parent, i)] = Find(&parent, j);
      }
    }
  }
  std::vector<std::vector<int>> groups(n);
  for (int i : used) groups[Find(&parent, i)].push_back(i);

  for (const std::vector<int>& group : groups) {
    if (group.empty()) continue;
    if (group.size() == 1 && shapes[group[0]].convex) {
      InflatedRegion region;
      region.outer = shapes[group[0]].pieces[0];
      region.obstacles = group;
      SetBoundingBox(&region);
      regions_.push_back(std::move(region));
      continue;
    }
    used_union_ = true;
    std::vector<ExactPolygon> pieces;
    std::vector<Eigen::Vector2d> all_points;
    for (int i : group) {
      for (const Ring& ring : shapes[i].pieces) {
        pieces.push_back(ToExact(ring));
        all_points.insert(all_points.end(), ring.begin(), ring.end());
      }
    }
    std::vector<ExactPolygonWithHoles> merged;
    try {
      CGAL::join(pieces.begin(), pieces.end(), std::back_inserter(merged));
    } catch (const std::exception& e) {
      // Not expected with exact constructions; should it happen, the
      // group's hull is a conservative stand-in (it may close a real gap,
      // never open a false one).
      LOG(WARNING) << "CGAL union failed (" << e.what()
                   << "); using the convex hull of " << group.size()
                   << " obstacles";
      merged.clear();
    }
    if (merged.empty()) {
      InflatedRegion region;
      region.outer = ConvexHull(all_points);
      region.obstacles = group;
      SetBoundingBox(&region);
      regions_.push_back(std::move(region));
      continue;
    }
    for (const ExactPolygonWithHoles& polygon : merged) {
      if (polygon.is_unbounded()) continue;
      InflatedRegion region;
      region.outer = FromExact(polygon.outer_boundary());
      if (SignedArea(region.outer) < 0) {
        std::reverse(region.outer.begin(), region.outer.end());
      }
      for (auto hole = polygon.holes_begin(); hole != polygon.holes_end();
           ++hole) {
        Ring ring = FromExact(*hole);
        if (SignedArea(ring) > 0) std::reverse(ring.begin(), ring.end());
        region.holes.push_back(std::move(ring));
      }
      region.obstacles = group;
      SetBoundingBox(&region);
      regions_.push_back(std::move(region));
    }
  }
}

void VisibilityGraph::BuildNodesAndArcs() {
  // Corners of every ring, walked with the obstacle on the left (outer
  // rings counter-clockwise, holes clockwise): convex where it turns left.
  auto add_ring = [this](const Ring& ring) {
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& prev = ring[(i + n - 1) % n];
      const Eigen::Vector2d& v = ring[i];
      const Eigen::Vector2d& next = ring[(i + 1) % n];
      if (!(Orient(prev, v, next) > 0.0)) continue;
      // Outward (free side, i.e. right) normals of the two edges.
      const Eigen::Vector2d d1 = (v - prev).normalized();
      const Eigen::Vector2d d2 = (next - v).normalized();
      Eigen::Vector2d out = Eigen::Vector2d(d1.y(), -d1.x()) +
                            Eigen::Vector2d(d2.y(), -d2.x());
      if (out.norm() < 1e-9) out = v - 0.5 * (prev + next);
      if (!(out.norm() > 0.0)) continue;
      const Eigen::Vector2d node = v + kNodeOffset * out.normalized();
      if (!PointIsFree(node)) continue;
      nodes_.push_back(node);
      corners_.push_back({v, prev, next});
    }
  };
  for (const InflatedRegion& region : regions_) {
    add_ring(region.outer);
    for (const Ring& hole : region.holes) add_ring(hole);
  }

  const int n = NumNodes();
  arcs_.assign(n, {});
  auto connect = [this](int i, int j) {
    const double length = (nodes_[i] - nodes_[j]).norm();
    arcs_[i].push_back({j, length});
    arcs_[j].push_back({i, length});
  };
  const bool ends_free[2] = {start_free_, goal_free_};
  if (start_free_ && goal_free_ && SegmentIsFree(nodes_[kStart], nodes_[kGoal])) {
    connect(kStart, kGoal);
  }
  for (int end = 0; end < 2; ++end) {
    if (!ends_free[end]) continue;
    for (int j = 2; j < n; ++j) {
      const Corner& c = corners_[j];
      if (Tangent(c.vertex, c.prev, c.next, nodes_[end]) &&
          SegmentIsFree(nodes_[end], nodes_[j])) {
        connect(end, j);
      }
    }
  }
  for (int i = 2; i < n; ++i) {
    const Corner& a = corners_[i];
    for (int j = i + 1; j < n; ++j) {
      const Corner& b = corners_[j];
      if (!Tangent(a.vertex, a.prev, a.next, b.vertex) ||
          !Tangent(b.vertex, b.prev, b.next, a.vertex)) {
        continue;
      }
      if (SegmentIsFree(nodes_[i], nodes_[j])) connect(i, j);
    }
  }
}

bool VisibilityGraph::SegmentIsFree(const Eigen::Vector2d& a,
                                    const Eigen::Vector2d& b) const {
  const Eigen::Vector2d lo = a.cwiseMin(b);
  const Eigen::Vector2d hi = a.cwiseMax(b);
  for (const InflatedRegion& region : regions_) {
    if (hi.x() < region.min.x() || lo.x() > region.max.x() ||
        hi.y() < region.min.y() || lo.y() > region.max.y()) {
      continue;
    }
    auto crosses = [&](const Ring& ring) {
      for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Eigen::Vector2d& c = ring[j];
        const Eigen::Vector2d& d = ring[i];
        if (std::max(c.x(), d.x()) < lo.x() || std::min(c.x(), d.x()) > hi.x() ||
            std::max(c.y(), d.y()) < lo.y() || std::min(c.y(), d.y()) > hi.y()) {
          continue;
        }
        if (SegmentsIntersect(a, b, c, d)) return true;
      }
      return false;
    };
    if (crosses(region.outer)) return false;
    for (const Ring& hole : region.holes) {
      if (crosses(hole)) return false;
    }
    // No boundary crossed: the segment is wholly inside or outside.
    if (RegionContains(region, a)) return false;
  }
  return true;
}

bool VisibilityGraph::PointIsFree(const Eigen::Vector2d& p) const {
  for (const InflatedRegion& region : regions_) {
    if (RegionContains(region, p)) return false;
  }
  return true;
}

}  // namespace mpteb
