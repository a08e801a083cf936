#include "sim/route_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "glog/logging.h"
#include "opencv2/imgproc.hpp"

namespace mpteb {
namespace sim {
namespace {

constexpr float kFar = 1e6f;

}  // namespace

RoutePlanner::RoutePlanner(const World& world, const Bounds& bounds,
                           double resolution)
    : origin_(bounds.min), resolution_(resolution) {
  CHECK_GT(resolution, 0.0);
  CHECK(!bounds.Empty());
  const Eigen::Vector2d size = bounds.max - bounds.min;
  const int cols = std::max(1, static_cast<int>(std::ceil(size.x() / resolution)));
  const int rows = std::max(1, static_cast<int>(std::ceil(size.y() / resolution)));
  CHECK_LT(static_cast<double>(rows) * cols, 5e7)
      << "route grid too large; raise the resolution";
  // 0 marks obstacle cells: distanceTransform measures to the nearest zero.
  cv::Mat free(rows, cols, CV_8U, cv::Scalar(255));
  auto pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::floor((p.x() - origin_.x()) / resolution)),
                     static_cast<int>(std::floor((p.y() - origin_.y()) / resolution)));
  };
  for (const Obstacle& o : world.obstacles()) {
    switch (o.type) {
      case Obstacle::Type::kPoint:
        break;
      case Obstacle::Type::kCircle:
        cv::circle(free, pixel(o.points[0]),
                   std::max(0, static_cast<int>(o.radius / resolution)),
                   cv::Scalar(0), cv::FILLED);
        break;
      case Obstacle::Type::kSegment:
        cv::line(free, pixel(o.points[0]), pixel(o.points[1]), cv::Scalar(0));
        break;
      case Obstacle::Type::kPolygon: {
        std::vector<cv::Point> poly;
        for (const Eigen::Vector2d& p : o.points) poly.push_back(pixel(p));
        cv::fillPoly(free, std::vector<std::vector<cv::Point>>{poly},
                     cv::Scalar(0));
        cv::polylines(free, poly, true, cv::Scalar(0));
        break;
      }
    }
  }
  cv::Mat cells;
  cv::distanceTransform(free, cells, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  // The rasterised obstacle covers its cell; its true edge may be half a
  // cell further away.
  distance_ = cells * resolution;
  if (cv::countNonZero(free == 0) == 0) distance_.setTo(cv::Scalar(kFar));
}

bool RoutePlanner::Cell(const Eigen::Vector2d& p, int* row, int* col) const {
  *col = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
  *row = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
  return *row >= 0 && *col >= 0 && *row < distance_.rows && *col < distance_.cols;
}

Eigen::Vector2d RoutePlanner::Centre(int row, int col) const {
  return origin_ + Eigen::Vector2d((col + 0.5) * resolution_,
                                   (row + 0.5) * resolution_);
}

double RoutePlanner::GridDistance(const Eigen::Vector2d& p) const {
  int row = 0;
  int col = 0;
  if (!Cell(p, &row, &col)) return kFar;
  return distance_.at<float>(row, col);
}

bool RoutePlanner::Plan(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                        double radius, double clearance,
                        std::vector<Eigen::Vector2d>* path) const {
  path->assign({from, to});
  int r0 = 0, c0 = 0, r1 = 0, c1 = 0;
  if (!Cell(from, &r0, &c0) || !Cell(to, &r1, &c1)) return false;
  const int rows = distance_.rows;
  const int cols = distance_.cols;
  const int start = r0 * cols + c0;
  const int goal = r1 * cols + c1;
  if (start == goal) return true;
  const float* dist = distance_.ptr<float>(0);
  // Half a cell of slack: the raster is conservative by about that much.
  const double blocked_below = radius - 0.5 * resolution_;
  auto step_cost = [&](int cell) {
    const double d = dist[cell];
    if (d < blocked_below && cell != start && cell != goal) return -1.0;
    // Squeeze through narrow places only when there is no roomier way.
    return d >= clearance ? 1.0 : 1.0 + 10.0 * (clearance - d) / clearance;
  };
  std::vector<double> g(static_cast<size_t>(rows) * cols,
                        std::numeric_limits<double>::infinity());
  std::vector<int> parent(g.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  auto heuristic = [&](int cell) {
    const int r = cell / cols;
    const int c = cell % cols;
    return std::hypot(r - r1, c - c1);
  };
  g[start] = 0.0;
  open.push({heuristic(start), start});
  static const int kDr[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
  static const int kDc[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
  bool found = false;
  while (!open.empty()) {
    const auto [f, cell] = open.top();
    open.pop();
    if (cell == goal) {
      found = true;
      break;
    }
    if (f - heuristic(cell) > g[cell] + 1e-9) continue;  // stale entry
    const int r = cell / cols;
    const int c = cell % cols;
    for (int k = 0; k < 8; ++k) {
      const int rr = r + kDr[k];
      const int cc = c + kDc[k];
      if (rr < 0 || cc < 0 || rr >= rows || cc >= cols) continue;
      const int next = rr * cols + cc;
      const double cost = step_cost(next);
      if (cost < 0.0) continue;
      const double length = (kDr[k] != 0 && kDc[k] != 0) ? M_SQRT2 : 1.0;
      const double candidate = g[cell] + cost * length;
      if (candidate < g[next]) {
        g[next] = candidate;
        parent[next] = cell;
        open.push({candidate + heuristic(next), next});
      }
    }
  }
  if (!found) return false;
  std::vector<int> cells;
  for (int cell = goal; cell != -1; cell = parent[cell]) cells.push_back(cell);
  std::reverse(cells.begin(), cells.end());

  // Shortcut: from each kept cell jump to the farthest later cell reachable
  // in a straight line that keeps the clearance the grid path had there.
  auto line_clear = [&](int a, int b, double needed) {
    const Eigen::Vector2d pa = Centre(a / cols, a % cols);
    const Eigen::Vector2d pb = Centre(b / cols, b % cols);
    const int steps = std::max(
        1, static_cast<int>(std::ceil((pb - pa).norm() / (0.5 * resolution_))));
    for (int s = 1; s < steps; ++s) {
      const Eigen::Vector2d p = pa + (pb - pa) * (static_cast<double>(s) / steps);
      if (GridDistance(p) + 1e-6 < needed) return false;
    }
    return true;
  };
  std::vector<Eigen::Vector2d> result = {from};
  size_t i = 0;
  while (i + 1 < cells.size()) {
    size_t best = i + 1;
    double min_along = std::min<double>(dist[cells[i]], dist[cells[i + 1]]);
    for (size_t j = i + 2; j < cells.size(); ++j) {
      min_along = std::min<double>(min_along, dist[cells[j]]);
      const double needed = std::min(min_along, clearance);
      if (!line_clear(cells[i], cells[j], needed)) break;
      best = j;
    }
    if (best + 1 < cells.size()) {
      result.push_back(Centre(cells[best] / cols, cells[best] % cols));
    }
    i = best;
  }
  result.push_back(to);
  *path = std::move(result);
  return true;
}

}  // namespace sim
}  // namespace mpteb
