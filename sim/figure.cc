#include "sim/figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "glog/logging.h"
#include "opencv2/imgproc.hpp"

namespace mpteb {
namespace sim {

const cv::Scalar kRobotColour(200, 80, 20);
const cv::Scalar kGoalColour(0, 0, 200);
const cv::Scalar kCollisionColour(0, 0, 230);
const cv::Scalar kTextColour(0, 0, 0);

namespace {

const cv::Scalar kGrey(90, 90, 90);
const cv::Scalar kMoving(0, 120, 255);
const cv::Scalar kOpenDoor(190, 190, 190);
const cv::Scalar kWhite(255, 255, 255);

void HaloText(cv::Mat* image, const std::string& text, const cv::Point& at,
              const cv::Scalar& colour, double scale) {
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kWhite, 3,
              cv::LINE_AA);
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1,
              cv::LINE_AA);
}

int TextWidth(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 3, &baseline)
      .width;
}

std::string TickLabel(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g",
                std::abs(value) < 1e-9 ? 0.0 : value);
  return buffer;
}

void DrawMark(cv::Mat* image, const LegendEntry& e, const cv::Point& at) {
  const cv::Point mid = at + cv::Point(14, 0);
  const cv::Scalar& c = e.colour;
  switch (e.mark) {
    case LegendEntry::Mark::kRobotStart:
      cv::circle(*image, mid, 7, c, 2, cv::LINE_AA);
      cv::line(*image, mid, mid + cv::Point(7, 0), c, 2, cv::LINE_AA);
      break;
    case LegendEntry::Mark::kGoal:
      cv::drawMarker(*image, mid, c, cv::MARKER_TILTED_CROSS, 14, 2);
      cv::circle(*image, mid, 7, c, 1, cv::LINE_AA);
      break;
    case LegendEntry::Mark::kRobotPath:
      cv::line(*image, at, at + cv::Point(28, 0), c, 2, cv::LINE_AA);
      cv::circle(*image, mid, 3, c, cv::FILLED, cv::LINE_AA);
      break;
    case LegendEntry::Mark::kPersonPath:
      cv::line(*image, at, at + cv::Point(20, 0), c, 1, cv::LINE_AA);
      cv::circle(*image, at + cv::Point(8, 0), 2, c, cv::FILLED, cv::LINE_AA);
      cv::arrowedLine(*image, at + cv::Point(16, 0), at + cv::Point(28, 0), c,
                      2, cv::LINE_AA, 0, 0.5);
      break;
    case LegendEntry::Mark::kPerson:
      cv::circle(*image, mid, 6, c, cv::FILLED, cv::LINE_AA);
      break;
    case LegendEntry::Mark::kWaypoint:
      cv::drawMarker(*image, mid, c, cv::MARKER_SQUARE, 9, 2);
      break;
    case LegendEntry::Mark::kDashed:
      for (int d = 0; d < 28; d += 8) {
        cv::line(*image, at + cv::Point(d, 0), at + cv::Point(d + 4, 0), c, 2,
                 cv::LINE_AA);
      }
      break;
    case LegendEntry::Mark::kClosest:
      cv::line(*image, at, at + cv::Point(28, 0), c, 2, cv::LINE_AA);
      cv::circle(*image, at, 3, c, cv::FILLED, cv::LINE_AA);
      cv::circle(*image, at + cv::Point(28, 0), 3, c, cv::FILLED, cv::LINE_AA);
      break;
    case LegendEntry::Mark::kCollision:
      cv::drawMarker(*image, mid, c, cv::MARKER_TILTED_CROSS, 14, 2);
      break;
  }
}

}  // namespace

cv::Scalar PersonColour(int id) {
  static const cv::Scalar kPalette[] = {
      {40, 160, 40}, {30, 120, 230}, {160, 40, 160}, {20, 170, 200},
      {120, 90, 30}, {90, 30, 200},  {60, 200, 120}, {200, 140, 60},
  };
  const int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((id % n) + n) % n];
}

Canvas::Canvas(const Bounds& bounds, const RenderOptions& options)
    : bounds_(bounds), margin_(options.margin_px) {
  CHECK(!bounds.Empty());
  const Eigen::Vector2d size = bounds.max - bounds.min;
  scale_ = options.pixels_per_meter;
  const double largest = std::max(size.x(), size.y()) * scale_;
  if (largest > options.max_size_px) scale_ *= options.max_size_px / largest;
  width_ = static_cast<int>(std::ceil(size.x() * scale_)) + 2 * margin_;
  height_ = static_cast<int>(std::ceil(size.y() * scale_)) + 2 * margin_;
  image_ = cv::Mat(height_, width_, CV_8UC3, kWhite);
}

cv::Point Canvas::Px(const Eigen::Vector2d& p) const {
  return cv::Point(
      static_cast<int>(
          std::lround(margin_ + (p.x() - bounds_.min.x()) * scale_)),
      static_cast<int>(
          std::lround(height_ - margin_ - (p.y() - bounds_.min.y()) * scale_)));
}

int Canvas::Len(double metres) const {
  return std::max(1, static_cast<int>(std::lround(metres * scale_)));
}

void Canvas::Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                  const cv::Scalar& c, int thickness) {
  cv::line(image_, Px(a), Px(b), c, thickness, cv::LINE_AA);
}

void Canvas::Dashed(const std::vector<Eigen::Vector2d>& points,
                    const cv::Scalar& c, double dash, int thickness) {
  bool on = true;
  double left = dash;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    Eigen::Vector2d a = points[i];
    const Eigen::Vector2d b = points[i + 1];
    double length = (b - a).norm();
    while (length > 1e-12) {
      const double piece = std::min(left, length);
      const Eigen::Vector2d next = a + (b - a) * (piece / length);
      if (on) Line(a, next, c, thickness);
      length -= piece;
      left -= piece;
      a = next;
      if (left <= 1e-12) {
        on = !on;
        left = dash;
      }
    }
  }
}

void Canvas::Path(const std::vector<Eigen::Vector2d>& points,
                  const cv::Scalar& c, int thickness) {
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    Line(points[i], points[i + 1], c, thickness);
  }
}

void Canvas::Arrow(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   const cv::Scalar& c, int thickness) {
  const cv::Point pa = Px(a);
  const cv::Point pb = Px(b);
  const double length = std::hypot(pb.x - pa.x, pb.y - pa.y);
  if (length < 1.0) return;
  // A head of about 9 px whatever the arrow's length.
  cv::arrowedLine(image_, pa, pb, c, thickness, cv::LINE_AA, 0,
                  std::min(0.9, 9.0 / length));
}

void Canvas::Dot(const Eigen::Vector2d& p, int radius_px, const cv::Scalar& c) {
  cv::circle(image_, Px(p), radius_px, c, cv::FILLED, cv::LINE_AA);
}

void Canvas::Obstacles(const World& world) {
  Obstacles(world.obstacles());
  for (const Door& door : world.doors()) {
    if (door.open) Line(door.a, door.b, kOpenDoor, 1);
  }
}

void Canvas::Obstacles(const std::vector<Obstacle>& obstacles) {
  for (const Obstacle& o : obstacles) {
    const cv::Scalar& colour = o.IsDynamic() ? kMoving : kGrey;
    switch (o.type) {
      case Obstacle::Type::kPoint:
        cv::circle(image_, Px(o.points[0]), 4, colour, cv::FILLED, cv::LINE_AA);
        break;
      case Obstacle::Type::kCircle:
        cv::circle(image_, Px(o.points[0]), Len(o.radius), colour, cv::FILLED,
                   cv::LINE_AA);
        break;
      case Obstacle::Type::kSegment:
        Line(o.points[0], o.points[1], colour, 3);
        break;
      case Obstacle::Type::kPolygon: {
        std::vector<cv::Point> poly;
        for (const Eigen::Vector2d& p : o.points) poly.push_back(Px(p));
        cv::fillPoly(image_, std::vector<std::vector<cv::Point>>{poly}, colour,
                     cv::LINE_AA);
        break;
      }
    }
  }
}

void Canvas::Footprint(const Eigen::Vector2d& p, double theta, double radius,
                       const cv::Scalar& c, int thickness) {
  cv::circle(image_, Px(p), Len(radius), c, thickness, cv::LINE_AA);
  Line(p, p + radius * Eigen::Vector2d(std::cos(theta), std::sin(theta)), c,
       thickness);
}

void Canvas::Text(const std::string& text, const cv::Point& at,
                  const cv::Scalar& c, double scale) {
  HaloText(&image_, text, at, c, scale);
}

cv::Mat FrameFigure(const Canvas& canvas,
                    const std::vector<std::string>& caption,
                    const std::vector<LegendEntry>& legend, int min_width) {
  const cv::Mat& image = canvas.image();
  const double scale = canvas.scale();
  const Bounds& bounds = canvas.bounds();
  const int margin = canvas.margin();

  // Axes along the left and bottom edges.
  const int left = 46;
  const int top = 16;  // room for the y axis' label
  const int bottom = 34;
  double step = 50.0;
  for (double candidate : {20.0, 10.0, 5.0, 2.0, 1.0}) {
    if (candidate * scale >= 40.0) step = candidate;
  }
  cv::Mat plot;
  cv::copyMakeBorder(image, plot, top, bottom, left, 0, cv::BORDER_CONSTANT,
                     kWhite);
  const int axis_y = top + image.rows - 1;
  cv::line(plot, cv::Point(left, top), cv::Point(left, axis_y), kTextColour, 1);
  cv::line(plot, cv::Point(left, axis_y), cv::Point(plot.cols - 1, axis_y),
           kTextColour, 1);
  // The visible world: the bounds plus the canvas margin.
  const double pad = margin / scale;
  const double x_lo = bounds.min.x() - pad;
  const double x_hi = bounds.min.x() + (image.cols - margin) / scale;
  const double y_lo = bounds.min.y() - pad;
  const double y_hi = bounds.min.y() + (image.rows - margin) / scale;
  for (double x = std::ceil(x_lo / step) * step; x <= x_hi; x += step) {
    const int u = canvas.Px(Eigen::Vector2d(x, bounds.min.y())).x + left;
    cv::line(plot, cv::Point(u, axis_y), cv::Point(u, axis_y + 5), kTextColour,
             1);
    const std::string label = TickLabel(x);
    int baseline = 0;
    const int w =
        cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.35, 1, &baseline)
            .width;
    cv::putText(plot, label, cv::Point(u - w / 2, axis_y + 17),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, kTextColour, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(y_lo / step) * step; y <= y_hi; y += step) {
    const int v = top + canvas.Px(Eigen::Vector2d(bounds.min.x(), y)).y;
    cv::line(plot, cv::Point(left - 5, v), cv::Point(left, v), kTextColour, 1);
    const std::string label = TickLabel(y);
    int baseline = 0;
    const int w =
        cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.35, 1, &baseline)
            .width;
    cv::putText(plot, label, cv::Point(left - 8 - w, v + 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, kTextColour, 1, cv::LINE_AA);
  }
  cv::putText(plot, "x [m]", cv::Point(plot.cols - 44, axis_y + 30),
              cv::FONT_HERSHEY_SIMPLEX, 0.4, kTextColour, 1, cv::LINE_AA);
  cv::putText(plot, "y [m]", cv::Point(2, 12), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              kTextColour, 1, cv::LINE_AA);

  // Caption above, legend below.
  const int legend_row = 18;
  const int per_row = 2;
  const int legend_rows =
      (static_cast<int>(legend.size()) + per_row - 1) / per_row;
  const int legend_height = legend.empty() ? 0 : 8 + legend_rows * legend_row;
  int column = 0;
  for (const LegendEntry& e : legend) {
    column = std::max(column, 48 + TextWidth(e.text, 0.38));
  }
  int text_width = per_row * column;
  for (size_t i = 0; i < caption.size(); ++i) {
    text_width =
        std::max(text_width, TextWidth(caption[i], i == 0 ? 0.45 : 0.38));
  }
  text_width += 16;
  const int extra = std::max(0, std::max(text_width, min_width) - plot.cols);
  const int band =
      caption.empty() ? 0 : 8 + 17 * static_cast<int>(caption.size());
  cv::Mat framed;
  cv::copyMakeBorder(plot, framed, band, legend_height, extra / 2,
                     extra - extra / 2, cv::BORDER_CONSTANT, kWhite);
  for (size_t i = 0; i < caption.size(); ++i) {
    HaloText(&framed, caption[i], cv::Point(8, 16 + 17 * static_cast<int>(i)),
             kTextColour, i == 0 ? 0.45 : 0.38);
  }
  for (size_t e = 0; e < legend.size(); ++e) {
    const int row = static_cast<int>(e) / per_row;
    const int col = static_cast<int>(e) % per_row;
    const cv::Point at(12 + col * column,
                       band + plot.rows + 8 + row * legend_row + 6);
    DrawMark(&framed, legend[e], at);
    HaloText(&framed, legend[e].text, at + cv::Point(36, 4), kTextColour, 0.38);
  }
  return framed;
}

std::vector<Eigen::Vector2d> ClipToWorld(
    const World& world, const Bounds& bounds,
    const std::vector<Eigen::Vector2d>& path) {
  std::vector<Eigen::Vector2d> kept;
  auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= bounds.min.x() && p.x() <= bounds.max.x() &&
           p.y() >= bounds.min.y() && p.y() <= bounds.max.y();
  };
  if (path.empty() || !inside(path[0]) || world.Distance(path[0]) <= 0.0) {
    return kept;
  }
  kept.push_back(path[0]);
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1];
    const Eigen::Vector2d b = path[i];
    const double length = (b - a).norm();
    if (length < 1e-12) continue;
    if (inside(b) && world.LineOfSight(a, b)) {
      kept.push_back(b);
      continue;
    }
    // Cut at the first obstacle or at the bounds, whichever comes first.
    const Eigen::Vector2d dir = (b - a) / length;
    double cut = std::min(length, world.RayCast(a, dir, length));
    for (int axis = 0; axis < 2; ++axis) {
      if (std::abs(dir[axis]) < 1e-12) continue;
      for (double edge : {bounds.min[axis], bounds.max[axis]}) {
        const double s = (edge - a[axis]) / dir[axis];
        if (s > 0.0) cut = std::min(cut, s);
      }
    }
    if (cut > 1e-9) kept.push_back(a + dir * cut);
    break;
  }
  return kept;
}

}  // namespace sim
}  // namespace mpteb
