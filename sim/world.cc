#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/geometry.h"
#include "framework/input_error.h"
#include "glog/logging.h"
#include "sim/occupancy_map.h"
#include "sim/yaml_helpers.h"

namespace mpteb {
namespace sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// A box of `thickness` around the segment [a, b].
Obstacle ThickSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      double thickness) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  const Eigen::Vector2d u =
      length > 1e-12 ? Eigen::Vector2d(d / length) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d n(-u.y(), u.x());
  const double h = 0.5 * thickness;
  // Extend along the segment too so that consecutive wall pieces overlap at
  // corners instead of leaving a notch.
  return Obstacle::Polygon({a - h * u - h * n, b + h * u - h * n,
                            b + h * u + h * n, a - h * u + h * n});
}

}  // namespace

double RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                  const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double denom = Cross(dir, e);
  if (std::abs(denom) < 1e-14) return kInf;  // parallel: grazing only
  const Eigen::Vector2d w = a - origin;
  const double t = Cross(w, e) / denom;
  const double s = Cross(w, dir) / denom;
  if (t < 0.0 || s < 0.0 || s > 1.0) return kInf;
  return t;
}

double RayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                 const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d w = centre - origin;
  const double along = w.dot(dir);
  const double c = w.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  if (along <= 0.0) return kInf;
  const double disc = along * along - c;
  if (disc < 0.0) return kInf;
  return along - std::sqrt(disc);
}

void World::AddObstacle(const Obstacle& obstacle) {
  CHECK(obstacle.type != Obstacle::Type::kPoint)
      << "a point obstacle has no extent for the sensors";
  Obstacle copy = obstacle;
  copy.velocity.setZero();
  static_.push_back(std::move(copy));
  Rebuild();
}

void World::AddObstacles(const Obstacles& obstacles) {
  for (const Obstacle& obstacle : obstacles) {
    CHECK(obstacle.type != Obstacle::Type::kPoint)
        << "a point obstacle has no extent for the sensors";
    static_.push_back(obstacle);
    static_.back().velocity.setZero();
  }
  Rebuild();
}

void World::AddDoor(const Door& door) {
  doors_.push_back(door);
  Rebuild();
}

bool World::SetDoorOpen(const std::string& name, bool open) {
  bool found = false;
  for (Door& door : doors_) {
    if (door.name == name) {
      door.open = open;
      found = true;
    }
  }
  if (found) Rebuild();
  return found;
}

void World::Rebuild() {
  active_ = static_;
  for (const Door& door : doors_) {
    if (door.open) continue;
    Obstacle o = door.thickness > 0.0
                     ? ThickSegment(door.a, door.b, door.thickness)
                     : Obstacle::Segment(door.a.x(), door.a.y(), door.b.x(),
                                         door.b.y());
    active_.push_back(std::move(o));
  }
  edges_.clear();
  discs_.clear();
  bounding_.clear();
  for (const Obstacle& o : active_) {
    switch (o.type) {
      case Obstacle::Type::kPoint:
        break;
      case Obstacle::Type::kCircle:
        discs_.push_back({o.points[0], o.radius});
        break;
      case Obstacle::Type::kSegment:
        edges_.push_back({o.points[0], o.points[1]});
        break;
      case Obstacle::Type::kPolygon:
        for (size_t i = 0; i < o.points.size(); ++i) {
          edges_.push_back({o.points[i], o.points[(i + 1) % o.points.size()]});
        }
        break;
    }
    const Eigen::Vector2d c = o.Centroid();
    double r = o.radius;
    for (const Eigen::Vector2d& p : o.points) r = std::max(r, (p - c).norm());
    bounding_.push_back({c, r});
  }
}

double World::RayCast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                      double max_range) const {
  double best = kInf;
  for (const Edge& e : edges_) best = std::min(best, RaySegment(origin, dir, e.a, e.b));
  for (const Disc& d : discs_) {
    best = std::min(best, RayCircle(origin, dir, d.centre, d.radius));
  }
  return best <= max_range ? best : kInf;
}

int World::NearestObstacle(const Eigen::Vector2d& p, double* distance) const {
  int best_index = -1;
  double best = kInf;
  for (size_t i = 0; i < active_.size(); ++i) {
    // The bounding circle gives a lower bound: skip what cannot be nearer.
    const double lower = (p - bounding_[i].centre).norm() - bounding_[i].radius;
    if (lower >= best) continue;
    const double d = active_[i].Distance(p);
    if (d < best) {
      best = d;
      best_index = static_cast<int>(i);
    }
  }
  if (distance != nullptr) *distance = best;
  return best_index;
}

double World::Distance(const Eigen::Vector2d& p) const {
  double d = kInf;
  NearestObstacle(p, &d);
  return d;
}

void World::ClosestPoints(const Eigen::Vector2d& p, double cutoff,
                          std::vector<Eigen::Vector2d>* points) const {
  points->clear();
  for (size_t i = 0; i < active_.size(); ++i) {
    const double lower = (p - bounding_[i].centre).norm() - bounding_[i].radius;
    if (lower >= cutoff) continue;
    const Eigen::Vector2d c = active_[i].ClosestPoint(p);
    if ((c - p).squaredNorm() < cutoff * cutoff) points->push_back(c);
  }
}

bool World::LineOfSight(const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) const {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (length < 1e-12) return Distance(a) > 0.0;
  const Eigen::Vector2d dir = d / length;
  return !(RayCast(a, dir, length) <= length);
}

Bounds World::bounds() const {
  Bounds b;
  for (const Obstacle& o : static_) {
    for (const Eigen::Vector2d& p : o.points) {
      b.Extend(p - Eigen::Vector2d::Constant(o.radius));
      b.Extend(p + Eigen::Vector2d::Constant(o.radius));
    }
  }
  for (const Door& door : doors_) {
    b.Extend(door.a);
    b.Extend(door.b);
  }
  if (!area_.Empty()) {
    b.Extend(area_.min);
    b.Extend(area_.max);
  }
  return b;
}

void World::ExtendBounds(const Bounds& area) {
  if (area.Empty()) return;
  area_.Extend(area.min);
  area_.Extend(area.max);
}

World ParseWorld(const YamlMap& map, const std::string& base_dir) {
  map.CheckKeys({"wall_height", "segments", "walls", "boxes", "polygons",
                 "circles", "doors", "map", "map_conversion",
                 "map_simplify_cells"});
  World world;
  world.set_wall_height(map.GetDouble("wall_height", 2.5, 0.01, 100.0));
  if (map.Has("segments")) {
    for (const YamlMap& s : map.GetMapSequence("segments")) {
      s.CheckKeys({"a", "b"});
      const Eigen::Vector2d a = GetPoint(s, "a");
      const Eigen::Vector2d b = GetPoint(s, "b");
      world.AddObstacle(Obstacle::Segment(a.x(), a.y(), b.x(), b.y()));
    }
  }
  if (map.Has("walls")) {
    for (const YamlMap& w : map.GetMapSequence("walls")) {
      w.CheckKeys({"points", "thickness", "closed"});
      std::vector<Eigen::Vector2d> points = GetPoints(w, "points", 2);
      const double thickness = w.GetDouble("thickness", 0.0, 0.0, 10.0);
      if (w.GetBool("closed", false)) points.push_back(points.front());
      for (size_t i = 0; i + 1 < points.size(); ++i) {
        if ((points[i + 1] - points[i]).norm() < 1e-9) {
          w.Fail("points", "two consecutive points coincide (item " +
                               std::to_string(i) + ")");
        }
        world.AddObstacle(thickness > 0.0
                              ? ThickSegment(points[i], points[i + 1], thickness)
                              : Obstacle::Segment(points[i].x(), points[i].y(),
                                                  points[i + 1].x(),
                                                  points[i + 1].y()));
      }
    }
  }
  if (map.Has("boxes")) {
    for (const YamlMap& b : map.GetMapSequence("boxes")) {
      b.CheckKeys({"min", "max"});
      const Eigen::Vector2d lo = GetPoint(b, "min");
      const Eigen::Vector2d hi = GetPoint(b, "max");
      if (!(hi.x() > lo.x() && hi.y() > lo.y())) {
        b.Fail("max", "must be greater than 'min' in x and y");
      }
      world.AddObstacle(Obstacle::Polygon({lo, Eigen::Vector2d(hi.x(), lo.y()),
                                           hi, Eigen::Vector2d(lo.x(), hi.y())}));
    }
  }
  if (map.Has("polygons")) {
    for (const YamlMap& p : map.GetMapSequence("polygons")) {
      p.CheckKeys({"points"});
      std::vector<Eigen::Vector2d> points = GetPoints(p, "points", 3);
      double area = 0.0;
      for (size_t i = 0; i < points.size(); ++i) {
        area += Cross(points[i], points[(i + 1) % points.size()]);
      }
      if (std::abs(area) < 1e-12) p.Fail("points", "polygon has zero area");
      world.AddObstacle(Obstacle::Polygon(std::move(points)));
    }
  }
  if (map.Has("circles")) {
    for (const YamlMap& c : map.GetMapSequence("circles")) {
      c.CheckKeys({"center", "radius"});
      const Eigen::Vector2d centre = GetPoint(c, "center");
      const double radius = c.GetDouble("radius", 1e-3, 1e3);
      world.AddObstacle(Obstacle::Circle(centre.x(), centre.y(), radius));
    }
  }
  if (map.Has("doors")) {
    std::vector<std::string> names;
    for (const YamlMap& d : map.GetMapSequence("doors")) {
      d.CheckKeys({"name", "a", "b", "open", "thickness"});
      Door door;
      door.name = d.GetString("name");
      if (std::find(names.begin(), names.end(), door.name) != names.end()) {
        d.Fail("name", "duplicate door name '" + door.name + "'");
      }
      names.push_back(door.name);
      door.a = GetPoint(d, "a");
      door.b = GetPoint(d, "b");
      if ((door.b - door.a).norm() < 1e-9) d.Fail("b", "equals 'a'");
      door.open = d.GetBool("open", false);
      door.thickness = d.GetDouble("thickness", 0.0, 0.0, 10.0);
      world.AddDoor(door);
    }
  }
  if (map.Has("map")) {
    const std::string conversion =
        map.GetEnum("map_conversion", {"boxes", "contours"}, "boxes");
    const double simplify = map.GetDouble("map_simplify_cells", 0.5, 0.0, 100.0);
    const OccupancyGrid grid =
        LoadOccupancyGrid(ResolvePath(base_dir, map.GetString("map")));
    const Obstacles obstacles = OccupancyGridToObstacles(
        grid,
        conversion == "boxes" ? MapConversion::kBoxes : MapConversion::kContours,
        simplify);
    world.AddObstacles(obstacles);
  }
  return world;
}

World LoadWorld(const std::string& path) {
  return ParseWorld(YamlMap(LoadYamlFile(path), path), DirectoryOf(path));
}

}  // namespace sim
}  // namespace mpteb
