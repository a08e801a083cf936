#include "experiments/plan_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "opencv2/core.hpp"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"

namespace mpteb {
namespace {

// World-to-image transform with a margin, y up.
class View {
 public:
  View(double min_x, double min_y, double max_x, double max_y, int width)
      : min_x_(min_x), max_y_(max_y) {
    scale_ = width / std::max(max_x - min_x, 1e-3);
    height_ = static_cast<int>(std::ceil((max_y - min_y) * scale_));
    width_ = width;
  }
  cv::Point operator()(double x, double y) const {
    return cv::Point(static_cast<int>(std::lround((x - min_x_) * scale_)),
                     static_cast<int>(std::lround((max_y_ - y) * scale_)));
  }
  int Pixels(double metres) const {
    return std::max(1, static_cast<int>(std::lround(metres * scale_)));
  }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  double min_x_, max_y_, scale_;
  int width_, height_;
};

const cv::Scalar kBandColours[] = {
    {200, 90, 30}, {40, 160, 40}, {30, 30, 200}, {160, 40, 160},
    {20, 150, 190}, {120, 120, 0}};

void DrawFootprint(cv::Mat& image, const View& view,
                   const RobotFootprint& footprint, double x, double y,
                   double theta, const cv::Scalar& colour) {
  const double c = std::cos(theta), s = std::sin(theta);
  switch (footprint.type) {
    case RobotFootprint::Type::kPoint:
      break;
    case RobotFootprint::Type::kCircular:
      cv::circle(image, view(x, y), view.Pixels(footprint.radius), colour, 1,
                 cv::LINE_AA);
      break;
    case RobotFootprint::Type::kTwoCircles:
      cv::circle(image,
                 view(x + c * footprint.front_offset,
                      y + s * footprint.front_offset),
                 view.Pixels(footprint.front_radius), colour, 1, cv::LINE_AA);
      cv::circle(image,
                 view(x - c * footprint.rear_offset,
                      y - s * footprint.rear_offset),
                 view.Pixels(footprint.rear_radius), colour, 1, cv::LINE_AA);
      break;
    case RobotFootprint::Type::kPolygon: {
      std::vector<cv::Point> points;
      for (const Eigen::Vector2d& v : footprint.vertices) {
        points.push_back(
            view(x + c * v.x() - s * v.y(), y + s * v.x() + c * v.y()));
      }
      cv::polylines(image, points, true, colour, 1, cv::LINE_AA);
      break;
    }
  }
}

}  // namespace

bool RenderPlan(const PlanRequest& request, const RobotFootprint& footprint,
                const std::vector<RenderedBand>& bands,
                const std::string& path) {
  double min_x = std::min(request.start.x, request.goal.x);
  double max_x = std::max(request.start.x, request.goal.x);
  double min_y = std::min(request.start.y, request.goal.y);
  double max_y = std::max(request.start.y, request.goal.y);
  auto extend = [&](double x, double y) {
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  };
  for (const Obstacle& o : request.obstacles) {
    for (const Eigen::Vector2d& p : o.points) extend(p.x(), p.y());
  }
  for (const RenderedBand& band : bands) {
    for (const TrajectoryPoint& p : band.points) extend(p.x, p.y);
  }
  const double margin = 1.0;
  const View view(min_x - margin, min_y - margin, max_x + margin,
                  max_y + margin, 1200);
  cv::Mat image(view.height(), view.width(), CV_8UC3,
                cv::Scalar(255, 255, 255));

  // 1 m grid.
  for (double gx = std::floor(min_x - margin); gx <= max_x + margin; gx += 1) {
    cv::line(image, view(gx, min_y - margin), view(gx, max_y + margin),
             cv::Scalar(235, 235, 235), 1);
  }
  for (double gy = std::floor(min_y - margin); gy <= max_y + margin; gy += 1) {
    cv::line(image, view(min_x - margin, gy), view(max_x + margin, gy),
             cv::Scalar(235, 235, 235), 1);
  }

  const cv::Scalar obstacle_colour(60, 60, 60);
  for (const Obstacle& o : request.obstacles) {
    const cv::Scalar colour =
        o.IsDynamic() ? cv::Scalar(0, 120, 255) : obstacle_colour;
    switch (o.type) {
      case Obstacle::Type::kPoint:
        cv::circle(image, view(o.points[0].x(), o.points[0].y()), 4, colour,
                   cv::FILLED, cv::LINE_AA);
        break;
      case Obstacle::Type::kCircle:
        cv::circle(image, view(o.points[0].x(), o.points[0].y()),
                   view.Pixels(o.radius), colour, cv::FILLED, cv::LINE_AA);
        break;
      case Obstacle::Type::kSegment:
        cv::line(image, view(o.points[0].x(), o.points[0].y()),
                 view(o.points[1].x(), o.points[1].y()), colour, 3,
                 cv::LINE_AA);
        break;
      case Obstacle::Type::kPolygon: {
        std::vector<cv::Point> points;
        for (const Eigen::Vector2d& p : o.points) {
          points.push_back(view(p.x(), p.y()));
        }
        cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points},
                     colour, cv::LINE_AA);
        break;
      }
    }
    if (o.IsDynamic()) {
      const Eigen::Vector2d c = o.Centroid();
      cv::arrowedLine(image, view(c.x(), c.y()),
                      view(c.x() + o.velocity.x(), c.y() + o.velocity.y()),
                      colour, 2, cv::LINE_AA, 0, 0.2);
    }
  }

  // The chosen band last, so that the alternatives never hide it; colours
  // and label rows stay by index.
  std::vector<size_t> order;
  for (size_t b = 0; b < bands.size(); ++b) {
    if (!bands[b].chosen) order.push_back(b);
  }
  for (size_t b = 0; b < bands.size(); ++b) {
    if (bands[b].chosen) order.push_back(b);
  }
  for (size_t b : order) {
    const RenderedBand& band = bands[b];
    const cv::Scalar colour = kBandColours[b % 6];
    const int thickness = band.chosen ? 3 : 1;
    for (size_t i = 0; i < band.points.size(); ++i) {
      const TrajectoryPoint& p = band.points[i];
      if (band.chosen) {
        DrawFootprint(image, view, footprint, p.x, p.y, p.theta,
                      cv::Scalar(200, 200, 200));
      }
      if (i + 1 < band.points.size()) {
        cv::line(image, view(p.x, p.y),
                 view(band.points[i + 1].x, band.points[i + 1].y), colour,
                 thickness, cv::LINE_AA);
      }
      cv::circle(image, view(p.x, p.y), band.chosen ? 3 : 2, colour,
                 cv::FILLED, cv::LINE_AA);
    }
    if (!band.label.empty()) {
      cv::putText(image, band.label, cv::Point(10, 25 + 22 * static_cast<int>(b)),
                  cv::FONT_HERSHEY_SIMPLEX, 0.55, colour, band.chosen ? 2 : 1,
                  cv::LINE_AA);
    }
  }

  auto draw_pose = [&](const Pose2d& p, const cv::Scalar& colour) {
    cv::circle(image, view(p.x, p.y), 7, colour, 2, cv::LINE_AA);
    cv::arrowedLine(image, view(p.x, p.y),
                    view(p.x + 0.5 * std::cos(p.theta),
                         p.y + 0.5 * std::sin(p.theta)),
                    colour, 2, cv::LINE_AA, 0, 0.3);
  };
  draw_pose(request.start, cv::Scalar(0, 160, 0));
  draw_pose(request.goal, cv::Scalar(0, 0, 200));
  return cv::imwrite(path, image);
}

}  // namespace mpteb
