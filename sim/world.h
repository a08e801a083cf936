#ifndef MPTEB_SIM_WORLD_H_
#define MPTEB_SIM_WORLD_H_

// The simulator's static world: obstacles in the planners' own type
// (mpteb::Obstacle) plus doors that can be opened and closed, with the
// queries the simulator needs (ray casting, distance, closest points).

#include <limits>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "framework/obstacles.h"
#include "framework/yaml_util.h"

namespace mpteb {
namespace sim {

struct Door {
  std::string name;
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  // 0: the door is a segment; > 0: a box of that thickness around [a, b].
  double thickness = 0.0;
  bool open = false;
};

// Axis-aligned bounds of the world, metres.
struct Bounds {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(
      std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = Eigen::Vector2d::Constant(
      -std::numeric_limits<double>::infinity());
  bool Empty() const { return !(max.x() >= min.x() && max.y() >= min.y()); }
  void Extend(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

class World {
 public:
  World() = default;

  // Adds a static obstacle (any type but kPoint, which a ray cannot hit:
  // CHECKed).  Static obstacles have zero velocity.
  void AddObstacle(const Obstacle& obstacle);
  // Many at once (an occupancy map): one rebuild of the caches.
  void AddObstacles(const Obstacles& obstacles);
  void AddDoor(const Door& door);
  // Returns false when no door has that name.
  bool SetDoorOpen(const std::string& name, bool open);
  const std::vector<Door>& doors() const { return doors_; }

  // Static obstacles plus closed doors, as the planners take them.
  const Obstacles& obstacles() const { return active_; }

  // Height of walls and obstacles for the depth camera, metres.
  double wall_height() const { return wall_height_; }
  void set_wall_height(double height) { wall_height_ = height; }

  // Distance along the unit direction `dir` from `origin` to the first
  // obstacle surface, or +infinity when nothing is hit within max_range.
  double RayCast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                 double max_range) const;
  // Distance from p to the nearest obstacle (0 inside one); +infinity for an
  // empty world.
  double Distance(const Eigen::Vector2d& p) const;
  // Index into obstacles() of the nearest obstacle to p, -1 for none.
  int NearestObstacle(const Eigen::Vector2d& p, double* distance) const;
  // For every obstacle closer than `cutoff` to p, its closest point to p
  // (appended to *points, which is cleared first).  Used for wall forces.
  void ClosestPoints(const Eigen::Vector2d& p, double cutoff,
                     std::vector<Eigen::Vector2d>* points) const;
  // True when the segment [a, b] crosses no obstacle.
  bool LineOfSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // Bounds of all obstacles and doors (open or closed) and of the area set
  // by ExtendBounds.
  Bounds bounds() const;
  // Makes bounds() cover `area` too: an open world has no obstacles to span
  // it (a replay's world spans the recording window's extent).
  void ExtendBounds(const Bounds& area);

  // A ray-castable edge and a circle, the primitives every obstacle is
  // reduced to; exposed for the sensors' inner loops.
  struct Edge {
    Eigen::Vector2d a;
    Eigen::Vector2d b;
  };
  struct Disc {
    Eigen::Vector2d centre;
    double radius;
  };
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<Disc>& discs() const { return discs_; }

 private:
  void Rebuild();

  Obstacles static_;
  std::vector<Door> doors_;
  Obstacles active_;
  std::vector<Edge> edges_;
  std::vector<Disc> discs_;
  // Per active obstacle: bounding circle, to skip far obstacles quickly.
  std::vector<Disc> bounding_;
  Bounds area_;  // ExtendBounds
  double wall_height_ = 2.5;
};

// Distance from `origin` along unit `dir` to segment [a, b], or +infinity.
double RaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                  const Eigen::Vector2d& a, const Eigen::Vector2d& b);
// Distance from `origin` along unit `dir` to the circle's boundary (entering
// it), or +infinity; an origin inside the circle gives 0.
double RayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                 const Eigen::Vector2d& centre, double radius);

// Reads a world map (see sim/README.md for the keys): segments, walls,
// boxes, polygons, circles, doors, an optional ROS map_server occupancy map.
// `base_dir` resolves relative file names.  Throws InputError.
World ParseWorld(const YamlMap& map, const std::string& base_dir);
// Loads a world YAML file.
World LoadWorld(const std::string& path);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_WORLD_H_
