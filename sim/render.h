#ifndef MPTEB_SIM_RENDER_H_
#define MPTEB_SIM_RENDER_H_

// Top-down pictures of an episode (PNG) and videos (cv::VideoWriter).

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "opencv2/core.hpp"
#include "sim/metrics.h"
#include "sim/tracker.h"
#include "sim/world.h"

namespace cv {
class VideoWriter;
}  // namespace cv

namespace mpteb {
namespace sim {

struct RenderOptions {
  double pixels_per_meter = 50.0;
  int margin_px = 20;
  // The scale is reduced so that neither side exceeds this.
  int max_size_px = 2000;
  double dash_length = 0.15;  // m, for predicted paths
};

// A predicted future path (e.g. a predictor's output), drawn dashed.  id:
// a person or track id for the colour (-1: the robot's colour).
struct PredictedPath {
  int id = -1;
  std::vector<Eigen::Vector2d> points;
};

// World bounds extended by everything the log visited (people while
// present).
Bounds EpisodeBounds(const World& world, const EpisodeLog& log);

// The whole episode: obstacles (grey; open doors thin), the robot's path
// (solid blue, footprint at start and end), each person's path while
// present (solid, own colour), predicted paths dashed, collisions as red
// crosses.
cv::Mat RenderEpisode(const World& world, const EpisodeLog& log,
                      const std::vector<PredictedPath>& predicted,
                      const RenderOptions& options = RenderOptions());

// One instant (log row `step`): obstacles, the robot's footprint and
// heading, the people present, tracks with their histories, predicted
// paths dashed.
cv::Mat RenderFrame(const World& world, const Bounds& bounds,
                    const EpisodeLog& log, int step,
                    const std::vector<Track>& tracks,
                    const std::vector<PredictedPath>& predicted,
                    const RenderOptions& options = RenderOptions());

// Writes a PNG; InputError when the file cannot be written.
void WritePng(const std::string& path, const cv::Mat& image);

// Frames of fixed size over fixed bounds into an MJPG .avi.
class VideoRecorder {
 public:
  // InputError when the file cannot be opened.
  VideoRecorder(const std::string& path, const Bounds& bounds, double fps,
                const RenderOptions& options = RenderOptions());
  ~VideoRecorder();

  const Bounds& bounds() const { return bounds_; }
  void AddFrame(const World& world, const EpisodeLog& log, int step,
                const std::vector<Track>& tracks,
                const std::vector<PredictedPath>& predicted);
  int frames() const { return frames_; }

 private:
  Bounds bounds_;
  RenderOptions options_;
  std::unique_ptr<cv::VideoWriter> writer_;
  cv::Size size_;
  int frames_ = 0;
};

// A whole logged episode as a video, one frame every `every` log rows.
void WriteEpisodeVideo(const std::string& path, const World& world,
                       const EpisodeLog& log, int every, double fps,
                       const RenderOptions& options = RenderOptions());

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_RENDER_H_
