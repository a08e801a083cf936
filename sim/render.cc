#include "sim/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "framework/input_error.h"
#include "glog/logging.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "opencv2/videoio.hpp"

namespace mpteb {
namespace sim {
namespace {

const cv::Scalar kObstacle(90, 90, 90);
const cv::Scalar kOpenDoor(190, 190, 190);
const cv::Scalar kRobot(200, 80, 20);  // BGR: blue
const cv::Scalar kCollision(0, 0, 230);

cv::Scalar PersonColour(int id) {
  static const cv::Scalar kPalette[] = {
      {40, 160, 40},  {30, 120, 230}, {160, 40, 160}, {20, 170, 200},
      {120, 90, 30},  {90, 30, 200},  {60, 200, 120}, {200, 140, 60},
  };
  const int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((id % n) + n) % n];
}

// World <-> pixel mapping for a canvas over `bounds`.
class Canvas {
 public:
  Canvas(const Bounds& bounds, const RenderOptions& options)
      : bounds_(bounds), margin_(options.margin_px) {
    CHECK(!bounds.Empty());
    const Eigen::Vector2d size = bounds.max - bounds.min;
    scale_ = options.pixels_per_meter;
    const double largest = std::max(size.x(), size.y()) * scale_;
    if (largest > options.max_size_px) scale_ *= options.max_size_px / largest;
    width_ = static_cast<int>(std::ceil(size.x() * scale_)) + 2 * margin_;
    height_ = static_cast<int>(std::ceil(size.y() * scale_)) + 2 * margin_;
    image_ = cv::Mat(height_, width_, CV_8UC3, cv::Scalar(255, 255, 255));
  }
  cv::Point Px(const Eigen::Vector2d& p) const {
    return cv::Point(
        static_cast<int>(std::lround(margin_ + (p.x() - bounds_.min.x()) * scale_)),
        static_cast<int>(std::lround(height_ - margin_ - (p.y() - bounds_.min.y()) * scale_)));
  }
  int Len(double metres) const {
    return std::max(1, static_cast<int>(std::lround(metres * scale_)));
  }
  cv::Mat& image() { return image_; }

  void Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
            const cv::Scalar& c, int thickness = 2) {
    cv::line(image_, Px(a), Px(b), c, thickness, cv::LINE_AA);
  }
  void Dashed(const std::vector<Eigen::Vector2d>& points, const cv::Scalar& c,
              double dash) {
    bool on = true;
    double left = dash;
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      Eigen::Vector2d a = points[i];
      const Eigen::Vector2d b = points[i + 1];
      double length = (b - a).norm();
      while (length > 1e-12) {
        const double piece = std::min(left, length);
        const Eigen::Vector2d next = a + (b - a) * (piece / length);
        if (on) Line(a, next, c, 2);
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
  void Path(const std::vector<Eigen::Vector2d>& points, const cv::Scalar& c,
            int thickness) {
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      Line(points[i], points[i + 1], c, thickness);
    }
  }
  void Obstacles(const World& world) {
    for (const Obstacle& o : world.obstacles()) {
      switch (o.type) {
        case Obstacle::Type::kPoint:
          cv::circle(image_, Px(o.points[0]), 2, kObstacle, cv::FILLED);
          break;
        case Obstacle::Type::kCircle:
          cv::circle(image_, Px(o.points[0]), Len(o.radius), kObstacle,
                     cv::FILLED, cv::LINE_AA);
          break;
        case Obstacle::Type::kSegment:
          Line(o.points[0], o.points[1], kObstacle, 3);
          break;
        case Obstacle::Type::kPolygon: {
          std::vector<cv::Point> poly;
          for (const Eigen::Vector2d& p : o.points) poly.push_back(Px(p));
          cv::fillPoly(image_, std::vector<std::vector<cv::Point>>{poly},
                       kObstacle, cv::LINE_AA);
          break;
        }
      }
    }
    for (const Door& door : world.doors()) {
      if (door.open) Line(door.a, door.b, kOpenDoor, 1);
    }
  }
  void Footprint(const Eigen::Vector2d& p, double theta, double radius,
                 const cv::Scalar& c) {
    cv::circle(image_, Px(p), Len(radius), c, 2, cv::LINE_AA);
    Line(p, p + radius * Eigen::Vector2d(std::cos(theta), std::sin(theta)), c, 2);
  }

 private:
  Bounds bounds_;
  int margin_;
  double scale_ = 1.0;
  int width_ = 0;
  int height_ = 0;
  cv::Mat image_;
};

void DrawPredicted(Canvas* canvas, const std::vector<PredictedPath>& predicted,
                   double dash) {
  for (const PredictedPath& path : predicted) {
    canvas->Dashed(path.points, path.id < 0 ? kRobot : PersonColour(path.id),
                   dash);
  }
}

}  // namespace

Bounds EpisodeBounds(const World& world, const EpisodeLog& log) {
  Bounds b = world.bounds();
  const double rr = log.robot_radius;
  for (const RobotState& r : log.robot) {
    b.Extend(r.position() - Eigen::Vector2d::Constant(rr));
    b.Extend(r.position() + Eigen::Vector2d::Constant(rr));
  }
  for (int k = 0; k < log.num_steps(); ++k) {
    for (int i = 0; i < log.num_people(); ++i) {
      if (!log.PersonActive(k, i)) continue;
      const Eigen::Vector2d& p = log.PersonPosition(k, i);
      b.Extend(p - Eigen::Vector2d::Constant(0.5));
      b.Extend(p + Eigen::Vector2d::Constant(0.5));
    }
  }
  if (b.Empty()) {
    b.Extend(Eigen::Vector2d(-1.0, -1.0));
    b.Extend(Eigen::Vector2d(1.0, 1.0));
  }
  return b;
}

cv::Mat RenderEpisode(const World& world, const EpisodeLog& log,
                      const std::vector<PredictedPath>& predicted,
                      const RenderOptions& options) {
  Canvas canvas(EpisodeBounds(world, log), options);
  canvas.Obstacles(world);
  const int steps = log.num_steps();
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i < log.num_people(); ++i) {
    const cv::Scalar c = PersonColour(log.person_ids[i]);
    // Drawn only while present; the circle at the last present position.
    path.clear();
    int last = -1;
    for (int k = 0; k <= steps; ++k) {
      if (k < steps && log.PersonActive(k, i)) {
        path.push_back(log.PersonPosition(k, i));
        last = k;
        continue;
      }
      canvas.Path(path, c, 1);
      path.clear();
    }
    if (last >= 0) {
      cv::circle(canvas.image(), canvas.Px(log.PersonPosition(last, i)),
                 canvas.Len(log.person_radii[i]), c, 1, cv::LINE_AA);
    }
  }
  path.clear();
  for (const RobotState& r : log.robot) path.push_back(r.position());
  canvas.Path(path, kRobot, 2);
  if (!log.robot.empty()) {
    const RobotState& a = log.robot.front();
    const RobotState& b = log.robot.back();
    canvas.Footprint(a.position(), a.theta, log.robot_radius, kRobot);
    canvas.Footprint(b.position(), b.theta, log.robot_radius, kRobot);
  }
  DrawPredicted(&canvas, predicted, options.dash_length);
  for (const Collision& c : log.collisions) {
    // The robot's position at the collision's time.
    const auto it = std::lower_bound(log.times.begin(), log.times.end(), c.time - 1e-9);
    const size_t k = std::min(static_cast<size_t>(it - log.times.begin()),
                              log.robot.size() - 1);
    cv::drawMarker(canvas.image(), canvas.Px(log.robot[k].position()),
                   kCollision, cv::MARKER_TILTED_CROSS, 14, 2);
  }
  return canvas.image();
}

cv::Mat RenderFrame(const World& world, const Bounds& bounds,
                    const EpisodeLog& log, int step,
                    const std::vector<Track>& tracks,
                    const std::vector<PredictedPath>& predicted,
                    const RenderOptions& options) {
  CHECK_GE(step, 0);
  CHECK_LT(step, log.num_steps());
  Canvas canvas(bounds, options);
  canvas.Obstacles(world);
  for (int i = 0; i < log.num_people(); ++i) {
    if (!log.PersonActive(step, i)) continue;
    const cv::Scalar c = PersonColour(log.person_ids[i]);
    cv::circle(canvas.image(), canvas.Px(log.PersonPosition(step, i)),
               canvas.Len(log.person_radii[i]), c, cv::FILLED, cv::LINE_AA);
  }
  for (const Track& t : tracks) {
    canvas.Path(t.history, cv::Scalar(0, 0, 0), 1);
    for (const Eigen::Vector2d& p : t.history) {
      cv::circle(canvas.image(), canvas.Px(p), 2, cv::Scalar(0, 0, 0), cv::FILLED);
    }
    cv::drawMarker(canvas.image(), canvas.Px(t.position), cv::Scalar(0, 0, 0),
                   cv::MARKER_CROSS, 10, 1);
    cv::putText(canvas.image(), std::to_string(t.id),
                canvas.Px(t.position) + cv::Point(6, -6),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1);
  }
  std::vector<Eigen::Vector2d> path;
  for (int k = 0; k <= step; ++k) path.push_back(log.robot[k].position());
  canvas.Path(path, kRobot, 2);
  const RobotState& r = log.robot[step];
  canvas.Footprint(r.position(), r.theta, log.robot_radius, kRobot);
  DrawPredicted(&canvas, predicted, options.dash_length);
  char text[64];
  std::snprintf(text, sizeof(text), "t = %.1f s", log.times[step]);
  cv::putText(canvas.image(), text, cv::Point(8, 16), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(0, 0, 0), 1);
  return canvas.image();
}

void WritePng(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot write image: " + e.what());
  }
  if (!ok) throw InputError(path + ": cannot write image");
}

VideoRecorder::VideoRecorder(const std::string& path, const Bounds& bounds,
                             double fps, const RenderOptions& options)
    : bounds_(bounds), options_(options),
      writer_(std::make_unique<cv::VideoWriter>()) {
  CHECK_GT(fps, 0.0);
  // The frame size follows from the bounds; render an empty canvas once.
  const cv::Mat probe = Canvas(bounds_, options_).image();
  // MJPG wants even sizes on some back ends.
  size_ = cv::Size(probe.cols + (probe.cols % 2), probe.rows + (probe.rows % 2));
  writer_->open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size_, true);
  if (!writer_->isOpened()) throw InputError(path + ": cannot open video for writing");
}

VideoRecorder::~VideoRecorder() {
  if (writer_ != nullptr) writer_->release();
}

void VideoRecorder::AddFrame(const World& world, const EpisodeLog& log, int step,
                             const std::vector<Track>& tracks,
                             const std::vector<PredictedPath>& predicted) {
  cv::Mat frame = RenderFrame(world, bounds_, log, step, tracks, predicted, options_);
  if (frame.size() != size_) {
    cv::Mat padded(size_, CV_8UC3, cv::Scalar(255, 255, 255));
    frame.copyTo(padded(cv::Rect(0, 0, frame.cols, frame.rows)));
    frame = padded;
  }
  writer_->write(frame);
  ++frames_;
}

void WriteEpisodeVideo(const std::string& path, const World& world,
                       const EpisodeLog& log, int every, double fps,
                       const RenderOptions& options) {
  CHECK_GE(every, 1);
  VideoRecorder recorder(path, EpisodeBounds(world, log), fps, options);
  for (int k = 0; k < log.num_steps(); k += every) {
    recorder.AddFrame(world, log, k, {}, {});
  }
}

}  // namespace sim
}  // namespace mpteb
