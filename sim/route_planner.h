#ifndef MPTEB_SIM_ROUTE_PLANNER_H_
#define MPTEB_SIM_ROUTE_PLANNER_H_

// Global routes for simulated people: A* on a grid whose cell values are the
// distance to the nearest obstacle (OpenCV distance transform), then
// shortcut into a few straight legs.  The social force model alone gets
// stuck behind obstacles (a local minimum); real pedestrians plan around
// them.

#include <vector>

#include "Eigen/Core"
#include "opencv2/core.hpp"
#include "sim/world.h"

namespace mpteb {
namespace sim {

class RoutePlanner {
 public:
  // Rasterises `world` over `bounds` (which should contain every point to be
  // planned between) at `resolution` metres per cell.
  RoutePlanner(const World& world, const Bounds& bounds, double resolution);

  // Path from `from` to `to` (both included) whose cells keep at least
  // `radius` from obstacles, preferring `clearance` (>= radius) where there
  // is room.  Returns false (path = {from, to}) when there is none.
  bool Plan(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
            double radius, double clearance,
            std::vector<Eigen::Vector2d>* path) const;

  // Distance to the nearest obstacle at p from the grid (metres, accurate to
  // about a cell); large outside the grid.
  double GridDistance(const Eigen::Vector2d& p) const;

 private:
  bool Cell(const Eigen::Vector2d& p, int* row, int* col) const;
  Eigen::Vector2d Centre(int row, int col) const;

  Eigen::Vector2d origin_;
  double resolution_;
  cv::Mat distance_;  // CV_32F, metres
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_ROUTE_PLANNER_H_
