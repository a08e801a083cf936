#ifndef MPTEB_SIM_RECORDING_H_
#define MPTEB_SIM_RECORDING_H_

// Recorded pedestrian trajectories (the ETH/UCY recordings in Social GAN's
// text format, data/eth_ucy/README.md) and their replay in the simulator:
// reading a recording, grouping it by person, and a person's state at any
// time by linear interpolation between the annotations.

#include <istream>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "sim/world.h"

namespace mpteb {
namespace sim {

// Seconds between two annotated frames of the ETH/UCY recordings (every 10th
// frame of 25 fps video, data/eth_ucy/README.md).
constexpr double kAnnotationPeriod = 0.4;

// One person of a recording, oldest annotation first.
struct RecordedPerson {
  int id = 0;
  // s from the recording's first frame, strictly increasing.  Consecutive
  // entries may be more than one annotation step apart (missing frames).
  std::vector<double> times;
  std::vector<Eigen::Vector2d> positions;  // m, the recording's frame
};

struct Recording {
  std::string source;    // file name, for messages
  long first_frame = 0;  // frame id of the first annotated frame
  long frame_step = 10;  // frame ids between annotations (from the file)
  double length = 0.0;   // s, time of the last annotated frame
  std::vector<RecordedPerson> people;  // ascending id
};

// Reads "frame_id ped_id x y" lines (tab or space separated; ids stored as
// whole floats).  The frame step is the smallest difference of two frame ids
// and every frame id must lie on that step from the first (frames without
// anybody are allowed); time = (frame - first_frame) / frame_step *
// kAnnotationPeriod.  Throws InputError naming the source and line.
Recording ParseRecording(std::istream& in, const std::string& source);
Recording LoadRecording(const std::string& path);

// The folder that holds `eth_ucy/`: $MPTEB_DATA_DIR when set and not empty,
// else the source tree's data/ (the tree this library was built from).
std::string DataDirectory();

// The replayable data sets (each one's test recordings, data/eth_ucy/<set>/
// test/): {eth, hotel, univ, zara1, zara2}.
const std::vector<std::string>& ReplayDatasets();
// The recordings of a data set, the default first (univ: students001,
// students003; the others have one).  Empty for an unknown data set.
std::vector<std::string> ReplayRecordings(const std::string& dataset);
// DataDirectory()/eth_ucy/<dataset>/test/<recording>.txt
std::string ReplayRecordingPath(const std::string& dataset,
                                const std::string& recording);

// Position and velocity of a recorded path at time t (s, same clock as
// `times`): linear interpolation between the annotations around t, the
// velocity the difference quotient of that segment (the later one at an
// annotation, the last one at the end).  t outside [times.front(),
// times.back()] is clamped to the ends.  `times` must not be empty.
void InterpolatePath(const std::vector<double>& times,
                     const std::vector<Eigen::Vector2d>& positions, double t,
                     Eigen::Vector2d* position, Eigen::Vector2d* velocity);

// One person of a replay window, on the scenario's clock (0 = the window's
// start) and in its frame (the recording shifted by an offset).  Present
// from `appear()` to `leave()`: its first and last annotation, cut by the
// window [0, duration].
class ReplayTrack {
 public:
  // The annotations of `person` that the window [start, start + duration]
  // (recording time, s) needs; CHECKs that the person overlaps the window.
  ReplayTrack(const RecordedPerson& person, double start, double duration,
              const Eigen::Vector2d& offset);

  // Overlaps the window [start, start + duration] (closed).
  static bool Overlaps(const RecordedPerson& person, double start,
                       double duration);

  double appear() const { return appear_; }
  double leave() const { return leave_; }
  // Present at scenario time t (within 1e-6 s of the ends counts).
  bool ActiveAt(double t) const;
  // The state at scenario time t.  While absent the position is held at
  // the appearance (before) or departure (after) and the velocity is zero.
  void StateAt(double t, Eigen::Vector2d* position, Eigen::Vector2d* velocity,
               bool* active) const;
  // Annotation times (scenario clock) and positions (scenario frame).
  const std::vector<double>& times() const { return times_; }
  const std::vector<Eigen::Vector2d>& positions() const { return positions_; }
  // Extends *bounds by every position while present (the annotations
  // between appear() and leave() and the positions at both).
  void ExtendBounds(Bounds* bounds) const;

 private:
  std::vector<double> times_;
  std::vector<Eigen::Vector2d> positions_;
  double appear_ = 0.0;
  double leave_ = 0.0;
};

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_RECORDING_H_
