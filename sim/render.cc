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

constexpr double kDotPeriod = 1.0;  // s between time dots
constexpr int kLabelEvery = 5;      // robot dots between time labels
const cv::Scalar kShadow(150, 150, 150);
const cv::Scalar kPlanColour(240, 170, 80);  // light blue

void DrawPredicted(Canvas* canvas, const World& world, const Bounds& bounds,
                   const std::vector<PredictedPath>& predicted, double dash) {
  for (const PredictedPath& path : predicted) {
    const cv::Scalar colour = path.id == -1 ? kPlanColour
                              : path.id < 0 ? kShadow
                                            : PersonColour(path.id);
    canvas->Dashed(ClipToWorld(world, bounds, path.points), colour, dash);
  }
}

std::string Format(const char* format, double a, double b = 0.0,
                   double c = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c);
  return buffer;
}

// The world the figure may draw in: the world's own bounds when it has
// obstacles, else what the episode visited.
Bounds DrawableBounds(const World& world, const Bounds& figure_bounds) {
  const Bounds w = world.bounds();
  return w.Empty() ? figure_bounds : w;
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

ClosestApproach FindClosestApproach(const EpisodeLog& log) {
  ClosestApproach best;
  const int steps =
      std::min(log.num_steps(), static_cast<int>(log.robot.size()));
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < log.num_people(); ++i) {
      if (!log.PersonActive(k, i)) continue;
      const double d =
          (log.PersonPosition(k, i) - log.robot[k].position()).norm() -
          log.person_radii[i] - log.robot_radius;
      if (best.step < 0 || d < best.surface_distance) {
        best = {k, i, d};
      }
    }
  }
  return best;
}

cv::Mat RenderEpisode(const World& world, const EpisodeLog& log,
                      const std::vector<PredictedPath>& predicted,
                      const EpisodeNotes& notes, const RenderOptions& options) {
  Bounds bounds = EpisodeBounds(world, log);
  if (notes.goal.has_value()) {
    bounds.Extend(*notes.goal - Eigen::Vector2d::Constant(0.5));
    bounds.Extend(*notes.goal + Eigen::Vector2d::Constant(0.5));
  }
  Canvas canvas(bounds, options);
  canvas.Obstacles(world);
  const int steps =
      std::min(log.num_steps(), static_cast<int>(log.robot.size()));
  const double dt = steps >= 2 ? log.times[1] - log.times[0] : 0.1;
  const int every = std::max(1, static_cast<int>(std::lround(kDotPeriod / dt)));
  const int dot =
      std::max(2, static_cast<int>(std::lround(0.04 * canvas.scale())));
  const bool few = log.num_people() <= 30;

  // People: path while present, a dot every second, the id where the
  // person first appears, an arrow over its last second.
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i < log.num_people(); ++i) {
    const cv::Scalar c = PersonColour(log.person_ids[i]);
    int first = -1;
    int last = -1;
    path.clear();
    for (int k = 0; k <= steps; ++k) {
      if (k < steps && log.PersonActive(k, i)) {
        if (first < 0) first = k;
        path.push_back(log.PersonPosition(k, i));
        last = k;
        if (k > 0 && k % every == 0)
          canvas.Dot(log.PersonPosition(k, i), dot, c);
        continue;
      }
      canvas.Path(path, c, 1);
      path.clear();
    }
    if (last < 0) continue;
    const Eigen::Vector2d end = log.PersonPosition(last, i);
    cv::circle(canvas.image(), canvas.Px(end), canvas.Len(log.person_radii[i]),
               c, 1, cv::LINE_AA);
    int from = last;
    while (from > first && last - from < every && log.PersonActive(from - 1, i))
      --from;
    if ((end - log.PersonPosition(from, i)).norm() > 0.05) {
      canvas.Arrow(log.PersonPosition(from, i), end, c, 2);
    }
    if (few) {
      const Eigen::Vector2d start = log.PersonPosition(first, i);
      canvas.Text(
          std::to_string(log.person_ids[i]),
          canvas.Px(start) + cv::Point(canvas.Len(log.person_radii[i]) + 2, -4),
          c, 0.45);
    }
  }

  // The robot: path, a dot every second, labels every 5 s, start and end
  // footprints.
  path.clear();
  for (int k = 0; k < steps; ++k) path.push_back(log.robot[k].position());
  canvas.Path(path, kRobotColour, 2);
  for (int k = every; k < steps; k += every) {
    canvas.Dot(log.robot[k].position(), dot + 1, kRobotColour);
    if ((k / every) % kLabelEvery == 0) {
      canvas.Text(Format("%.0fs", log.times[k]),
                  canvas.Px(log.robot[k].position()) + cv::Point(4, -7),
                  kRobotColour, 0.35);
    }
  }
  if (steps > 0) {
    const RobotState& a = log.robot.front();
    const RobotState& b = log.robot[steps - 1];
    canvas.Footprint(a.position(), a.theta, log.robot_radius, kRobotColour);
    canvas.Footprint(b.position(), b.theta, log.robot_radius, kRobotColour, 1);
    canvas.Text("start",
                canvas.Px(a.position()) +
                    cv::Point(-20, canvas.Len(log.robot_radius) + 14),
                kRobotColour);
  }
  if (notes.goal.has_value()) {
    const cv::Point g = canvas.Px(*notes.goal);
    cv::drawMarker(canvas.image(), g, kGoalColour, cv::MARKER_TILTED_CROSS, 14,
                   2);
    cv::circle(canvas.image(), g, std::max(2, canvas.Len(notes.goal_tolerance)),
               kGoalColour, 1, cv::LINE_AA);
    canvas.Text("goal", g + cv::Point(8, -8), kGoalColour);
  }
  DrawPredicted(&canvas, world, DrawableBounds(world, bounds), predicted,
                options.dash_length);

  // The closest approach.
  const ClosestApproach closest = FindClosestApproach(log);
  if (closest.step >= 0) {
    const RobotState& r = log.robot[closest.step];
    const Eigen::Vector2d p = log.PersonPosition(closest.step, closest.person);
    canvas.Footprint(r.position(), r.theta, log.robot_radius, kShadow, 1);
    cv::circle(canvas.image(), canvas.Px(p),
               canvas.Len(log.person_radii[closest.person]),
               PersonColour(log.person_ids[closest.person]), 2, cv::LINE_AA);
    canvas.Line(r.position(), p, kCollisionColour, 2);
    // Beside the person, on the side away from the robot.
    const int away = p.y() >= r.position().y() ? -1 : 1;
    const int reach = canvas.Len(log.person_radii[closest.person]) + 4;
    canvas.Text(
        Format("%.2f m at %.1f s", closest.surface_distance,
               log.times[closest.step]),
        canvas.Px(p) + cv::Point(reach, away * reach + (away > 0 ? 8 : 0)),
        kCollisionColour, 0.4);
  }
  for (const Collision& c : log.collisions) {
    // The robot's position at the collision's time.
    const auto it =
        std::lower_bound(log.times.begin(), log.times.end(), c.time - 1e-9);
    const size_t k = std::min(static_cast<size_t>(it - log.times.begin()),
                              log.robot.size() - 1);
    cv::drawMarker(canvas.image(), canvas.Px(log.robot[k].position()),
                   kCollisionColour, cv::MARKER_TILTED_CROSS, 14, 2);
  }

  std::vector<LegendEntry> legend = {
      {LegendEntry::Mark::kRobotStart, kRobotColour,
       "robot start and end (footprint)"},
      {LegendEntry::Mark::kRobotPath, kRobotColour,
       "robot path, dots every 1 s, labels every 5 s"},
  };
  if (notes.goal.has_value()) {
    legend.push_back(
        {LegendEntry::Mark::kGoal, kGoalColour, "goal (tolerance circle)"});
  }
  if (log.num_people() > 0) {
    legend.push_back({LegendEntry::Mark::kPersonPath, PersonColour(1),
                      "person (id): path, dots every 1 s, arrow: last second"});
  }
  if (closest.step >= 0) {
    legend.push_back({LegendEntry::Mark::kClosest, kCollisionColour,
                      "closest approach (surface distance, time)"});
  }
  if (!predicted.empty()) {
    const std::string when =
        notes.shown_time >= 0.0 ? Format(" at %.1f s", notes.shown_time) : "";
    legend.push_back(
        {LegendEntry::Mark::kDashed, kPlanColour, "planned band" + when});
    legend.push_back(
        {LegendEntry::Mark::kDashed, PersonColour(1),
         "prediction" + when + " (first sample; grey: no person matched)"});
  }
  if (!log.collisions.empty()) {
    legend.push_back(
        {LegendEntry::Mark::kCollision, kCollisionColour, "collision"});
  }
  return FrameFigure(canvas, notes.caption, legend);
}

void DrawFrame(Canvas* canvas, const World& world, const EpisodeLog& log,
               int step, const std::vector<Track>& tracks,
               const std::vector<PredictedPath>& predicted,
               const RenderOptions& options) {
  CHECK_GE(step, 0);
  CHECK_LT(step, log.num_steps());
  canvas->Obstacles(world);
  for (int i = 0; i < log.num_people(); ++i) {
    if (!log.PersonActive(step, i)) continue;
    const cv::Scalar c = PersonColour(log.person_ids[i]);
    const Eigen::Vector2d& p = log.PersonPosition(step, i);
    canvas->Dot(p, canvas->Len(log.person_radii[i]), c);
    if (!options.label_people) continue;
    canvas->Text(
        std::to_string(log.person_ids[i]),
        canvas->Px(p) + cv::Point(canvas->Len(log.person_radii[i]) + 2, -4), c,
        0.4);
  }
  for (const Track& t : tracks) {
    canvas->Path(t.history, kTextColour, 1);
    for (const Eigen::Vector2d& p : t.history) canvas->Dot(p, 2, kTextColour);
    cv::drawMarker(canvas->image(), canvas->Px(t.position), kTextColour,
                   cv::MARKER_CROSS, 10, 1);
  }
  std::vector<Eigen::Vector2d> path;
  for (int k = 0; k <= step; ++k) path.push_back(log.robot[k].position());
  canvas->Path(path, kRobotColour, 2);
  const RobotState& r = log.robot[step];
  canvas->Footprint(r.position(), r.theta, log.robot_radius, kRobotColour);
  DrawPredicted(canvas, world, DrawableBounds(world, canvas->bounds()),
                predicted, options.dash_length);
}

cv::Mat RenderFrame(const World& world, const Bounds& bounds,
                    const EpisodeLog& log, int step,
                    const std::vector<Track>& tracks,
                    const std::vector<PredictedPath>& predicted,
                    const RenderOptions& options,
                    const std::vector<std::string>& caption) {
  Canvas canvas(bounds, options);
  DrawFrame(&canvas, world, log, step, tracks, predicted, options);
  std::vector<std::string> lines = {Format("t = %.1f s", log.times[step])};
  lines.insert(lines.end(), caption.begin(), caption.end());
  return FrameFigure(canvas, lines, {});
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
    : bounds_(bounds),
      options_(options),
      writer_(std::make_unique<cv::VideoWriter>()) {
  CHECK_GT(fps, 0.0);
  // The frame size follows from the bounds: a frame with a one-line caption
  // and no legend, as AddFrame draws it.
  const cv::Mat probe =
      FrameFigure(Canvas(bounds_, options_), {"t = 0.0 s"}, {});
  // MJPG and MPEG-4 want even sizes on some back ends.
  size_ =
      cv::Size(probe.cols + (probe.cols % 2), probe.rows + (probe.rows % 2));
  const bool mp4 =
      path.size() >= 4 && path.compare(path.size() - 4, 4, ".mp4") == 0;
  const int fourcc = mp4 ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                         : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  try {
    writer_->open(path, fourcc, fps, size_, true);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot open video for writing: " + e.what());
  }
  if (!writer_->isOpened()) {
    throw InputError(
        path + ": cannot open video for writing" +
        (mp4 ? " (this OpenCV has no MPEG-4 writer; use .avi)" : ""));
  }
}

VideoRecorder::~VideoRecorder() {
  if (writer_ != nullptr) writer_->release();
}

void VideoRecorder::AddFrame(const World& world, const EpisodeLog& log,
                             int step, const std::vector<Track>& tracks,
                             const std::vector<PredictedPath>& predicted,
                             const std::string& status) {
  Canvas canvas(bounds_, options_);
  DrawFrame(&canvas, world, log, step, tracks, predicted, options_);
  std::string line = Format("t = %.1f s", log.times[step]);
  if (!status.empty()) line += "   " + status;
  // One width for every frame: the clock line is cut to the frame.
  const size_t max_chars =
      static_cast<size_t>(std::max(12, (size_.width - 16) / 8));
  if (line.size() > max_chars) line = line.substr(0, max_chars - 3) + "...";
  cv::Mat frame = FrameFigure(canvas, {line}, {}, size_.width);
  if (frame.size() != size_) {
    cv::Mat fitted(size_, CV_8UC3, cv::Scalar(255, 255, 255));
    const cv::Rect common(0, 0, std::min(frame.cols, size_.width),
                          std::min(frame.rows, size_.height));
    frame(common).copyTo(fitted(common));
    frame = fitted;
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
