#ifndef MPTEB_SIM_OCCUPANCY_MAP_H_
#define MPTEB_SIM_OCCUPANCY_MAP_H_

// ROS map_server occupancy maps (a YAML file naming a PGM/PNG image) turned
// into the planners' obstacle types.

#include <string>

#include "Eigen/Core"
#include "framework/obstacles.h"
#include "opencv2/core.hpp"

namespace mpteb {
namespace sim {

enum class MapConversion {
  // Occupied cells merged into axis-aligned boxes (runs of a row, stacked
  // over rows with the same extent): exact cell edges, many boxes on
  // diagonal walls.
  kBoxes,
  // OpenCV contours simplified with approxPolyDP: blobs become polygons,
  // blobs with holes (e.g. a room's walls) become the segments of their
  // outer and inner boundaries.  Edges within about half a cell of the
  // cells' edges, far fewer obstacles on diagonal walls.
  kContours,
};

struct OccupancyGrid {
  // CV_8U, 255 where occupied; row 0 is the top of the image (largest y).
  cv::Mat occupied;
  double resolution = 0.05;  // metres per cell
  // World pose of the lower-left corner of the lower-left cell.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

// Reads a map_server YAML (image, resolution, origin, occupied_thresh,
// free_thresh, negate, optional mode) and its image.  Cells with occupancy
// probability > occupied_thresh are occupied, where p = (255 - v) / 255
// (p = v / 255 with negate).  Throws InputError naming the file and key.
OccupancyGrid LoadOccupancyGrid(const std::string& yaml_path);

// `simplify_cells`: approxPolyDP tolerance for kContours, in cells.
Obstacles OccupancyGridToObstacles(const OccupancyGrid& grid,
                                   MapConversion conversion,
                                   double simplify_cells = 0.5);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_OCCUPANCY_MAP_H_
