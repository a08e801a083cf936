#ifndef MPTEB_SIM_RENDER_H_
#define MPTEB_SIM_RENDER_H_

// Top-down pictures of an episode (PNG) and videos (cv::VideoWriter).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "opencv2/core.hpp"
#include "sim/figure.h"
#include "sim/metrics.h"
#include "sim/tracker.h"
#include "sim/world.h"

namespace cv {
class VideoWriter;
}  // namespace cv

namespace mpteb {
namespace sim {

// A predicted future path (e.g. a predictor's output), drawn dashed.  id:
// the person whose colour it takes; -1: the robot's plan (light blue); any
// other negative id: grey (e.g. a track matched to nobody).
struct PredictedPath {
  int id = -1;
  std::vector<Eigen::Vector2d> points;
};

// World bounds extended by everything the log visited (people while
// present).
Bounds EpisodeBounds(const World& world, const EpisodeLog& log);

// What an episode's figure says that the log does not.
struct EpisodeNotes {
  std::vector<std::string> caption;  // lines above the picture
  std::optional<Eigen::Vector2d> goal;
  double goal_tolerance = 0.0;  // m
  // The time of the cycle whose plan and predictions are the `predicted`
  // paths (for the caption and the legend); < 0: none given.
  double shown_time = -1.0;
};

// The closest approach of the robot to a person present (surface to
// surface: centre distance minus both radii), over the whole log.
struct ClosestApproach {
  int step = -1;                  // log row; -1 when nobody was ever present
  int person = -1;                // index into log.person_ids
  double surface_distance = 0.0;  // m
};
ClosestApproach FindClosestApproach(const EpisodeLog& log);

// The whole episode as a figure (sim/figure.h FrameFigure: axes in metres,
// caption, legend): obstacles; the robot's path with a dot every second
// (labelled every 5 s), its footprint at the start and at the end, the
// start and the goal; each person's path while present with a dot every
// second, the id where it first appears and an arrow where it last is; the
// closest approach (both footprints then, a red line, the distance and the
// time); `predicted` dashed, cut where it leaves the world or meets an
// obstacle; collisions as red crosses.
cv::Mat RenderEpisode(const World& world, const EpisodeLog& log,
                      const std::vector<PredictedPath>& predicted,
                      const EpisodeNotes& notes,
                      const RenderOptions& options = RenderOptions());

// One instant (log row `step`) drawn into `canvas`: obstacles, the robot's
// path so far, footprint and heading, the people present with their ids,
// tracks with their histories, predicted paths dashed (cut at the world).
void DrawFrame(Canvas* canvas, const World& world, const EpisodeLog& log,
               int step, const std::vector<Track>& tracks,
               const std::vector<PredictedPath>& predicted,
               const RenderOptions& options = RenderOptions());

// DrawFrame framed with axes and the clock ("t = 12.3 s") as its caption,
// plus `caption` lines.
cv::Mat RenderFrame(const World& world, const Bounds& bounds,
                    const EpisodeLog& log, int step,
                    const std::vector<Track>& tracks,
                    const std::vector<PredictedPath>& predicted,
                    const RenderOptions& options = RenderOptions(),
                    const std::vector<std::string>& caption = {});

// Writes a PNG; InputError when the file cannot be written.
void WritePng(const std::string& path, const cv::Mat& image);

// Frames of fixed size over fixed bounds into a video: MJPG for .avi, MPEG-4
// for .mp4 (what the OpenCV build can write; InputError otherwise).
class VideoRecorder {
 public:
  // InputError when the file cannot be opened.
  VideoRecorder(const std::string& path, const Bounds& bounds, double fps,
                const RenderOptions& options = RenderOptions());
  ~VideoRecorder();

  const Bounds& bounds() const { return bounds_; }
  // The frame of log row `step` (DrawFrame) with the clock and `status`
  // (e.g. the planner's status and command) on one line above it.
  void AddFrame(const World& world, const EpisodeLog& log, int step,
                const std::vector<Track>& tracks,
                const std::vector<PredictedPath>& predicted,
                const std::string& status = "");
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
