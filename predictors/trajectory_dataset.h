#ifndef MPTEB_PREDICTORS_TRAJECTORY_DATASET_H_
#define MPTEB_PREDICTORS_TRAJECTORY_DATASET_H_

#include <string>
#include <vector>

#include "predictors/predictor.h"

namespace mpteb {

// One sequence of Social GAN's TrajectoryDataset: kObsLen + kPredLen
// consecutive annotated frames of one recording and every person present in
// all of them.
struct TrajectoryWindow {
  int file_index = 0;   // into TrajectoryDataset::files()
  int first_frame = 0;  // index into the file's sorted list of frames
  std::vector<int> person_ids;
  std::vector<ObsTrack> observed;  // per person
  std::vector<PredTrack> future;   // per person, the ground truth
  int size() const { return static_cast<int>(person_ids.size()); }
};

// The ETH/UCY text files read by Social GAN's rule (sgan/data/
// trajectories.py, TrajectoryDataset with obs_len 8, pred_len 12, skip 1,
// min_ped 1):
//  - each line is "frame_id ped_id x y" (tab- or space-separated numbers);
//  - the distinct frame ids of a file, sorted, are the time steps (0.4 s
//    apart in ETH/UCY); a window starts at every frame (skip 1) and spans
//    kObsLen + kPredLen of them;
//  - a person is kept in a window only if present in every one of its
//    frames; persons are ordered by id;
//  - a window is kept only if it has more than min_persons (1), i.e. >= 2,
//    such persons;
//  - coordinates are rounded to 4 decimals, as sgan does.
// Files of a directory are read in name order.
class TrajectoryDataset {
 public:
  struct Options {
    int min_persons = 1;  // windows need more than this many persons
    int skip = 1;         // frames between window starts
    // Read at most this many windows (< 0: all); for quick runs and tests.
    int max_windows = -1;
  };

  // Reads every regular file of `directory`.  InputError for a missing or
  // empty directory, or a line that is not four finite numbers (naming the
  // file and line).
  static TrajectoryDataset LoadDirectory(const std::string& directory,
                                         const Options& options);
  static TrajectoryDataset LoadDirectory(const std::string& directory) {
    return LoadDirectory(directory, Options());
  }
  // Reads the given files.
  static TrajectoryDataset LoadFiles(const std::vector<std::string>& files,
                                     const Options& options);

  // A dataset made of windows directly (tests, other sources).
  explicit TrajectoryDataset(std::vector<TrajectoryWindow> windows = {},
                             std::vector<std::string> files = {});

  const std::vector<TrajectoryWindow>& windows() const { return windows_; }
  const std::vector<std::string>& files() const { return files_; }
  int num_windows() const { return static_cast<int>(windows_.size()); }
  // Person-windows (a person in two windows counts twice), sgan's
  // "total_traj".
  int num_persons() const { return num_persons_; }

 private:
  std::vector<TrajectoryWindow> windows_;
  std::vector<std::string> files_;
  int num_persons_ = 0;
};

// The window's observed part as a predictor input (ids = person ids, stamps
// from the frame index times kPredictionStep).
ObservedScene WindowScene(const TrajectoryWindow& window);

// data/eth_ucy/<scene>/<split> under `data_root`, checking that `scene` is
// one of eth, hotel, univ, zara1, zara2 and `split` one of train, val, test
// (InputError with a "did you mean" hint otherwise).
std::string EthUcyDirectory(const std::string& data_root,
                            const std::string& scene, const std::string& split);

// data/eth_ucy of the source tree this library was built from (a
// compile-time path; tools take a --data override for installed use).
std::string DefaultEthUcyRoot();

// The five leave-one-out scenes.
const std::vector<std::string>& EthUcyScenes();

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_TRAJECTORY_DATASET_H_
