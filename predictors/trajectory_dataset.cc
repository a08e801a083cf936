#include "predictors/trajectory_dataset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

struct Row {
  double frame;
  double person;
  double x;
  double y;
};

std::vector<Row> ReadRows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::vector<Row> rows;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    double values[4];
    int count = 0;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    while (true) {
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p >= end) break;
      if (count == 4) {
        count = 5;
        break;
      }
      const auto result = std::from_chars(p, end, values[count]);
      if (result.ec != std::errc() || !std::isfinite(values[count])) {
        throw InputError(path + ": line " + std::to_string(line_number) +
                         ": expected 4 numbers 'frame_id ped_id x y', got '" +
                         line + "'");
      }
      p = result.ptr;
      ++count;
    }
    if (count == 0) continue;  // blank line
    if (count != 4) {
      throw InputError(path + ": line " + std::to_string(line_number) +
                       ": expected 4 numbers 'frame_id ped_id x y', got '" +
                       line + "'");
    }
    rows.push_back({values[0], values[1], values[2], values[3]});
  }
  return rows;
}

// numpy.around(x, 4): round half to even of x * 1e4.
double Round4(double x) { return std::nearbyint(x * 1e4) / 1e4; }

void AddFileWindows(const std::vector<Row>& rows, int file_index,
                    const TrajectoryDataset::Options& options,
                    std::vector<TrajectoryWindow>* windows) {
  constexpr int kSeqLen = kObsLen + kPredLen;
  std::vector<double> frames;
  frames.reserve(rows.size());
  for (const Row& row : rows) frames.push_back(row.frame);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  const int num_frames = static_cast<int>(frames.size());
  auto frame_index = [&](double frame) {
    return static_cast<int>(
        std::lower_bound(frames.begin(), frames.end(), frame) - frames.begin());
  };
  // Per person: (frame index, position), sorted by frame index; and per
  // frame: the persons present.
  std::map<double, std::vector<std::pair<int, Eigen::Vector2d>>> by_person;
  std::vector<std::vector<double>> persons_in_frame(num_frames);
  for (const Row& row : rows) {
    const int f = frame_index(row.frame);
    by_person[row.person].emplace_back(
        f, Eigen::Vector2d(Round4(row.x), Round4(row.y)));
    persons_in_frame[f].push_back(row.person);
  }
  for (auto& [person, track] : by_person) {
    std::stable_sort(
        track.begin(), track.end(),
        [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  for (auto& persons : persons_in_frame) {
    std::sort(persons.begin(), persons.end());
    persons.erase(std::unique(persons.begin(), persons.end()), persons.end());
  }
  for (int start = 0; start + kSeqLen <= num_frames; start += options.skip) {
    if (options.max_windows >= 0 &&
        static_cast<int>(windows->size()) >= options.max_windows) {
      return;
    }
    TrajectoryWindow window;
    window.file_index = file_index;
    window.first_frame = start;
    for (double person : persons_in_frame[start]) {
      const auto& track = by_person.at(person);
      const auto it = std::lower_bound(
          track.begin(), track.end(), start,
          [](const auto& entry, int f) { return entry.first < f; });
      const size_t first = static_cast<size_t>(it - track.begin());
      // Present in all kSeqLen frames: the kSeqLen entries from `first`
      // have frame indices start, start + 1, ...  (A duplicated frame breaks
      // this, and such a person is left out.)
      if (first + kSeqLen > track.size()) continue;
      bool complete = true;
      for (int t = 0; t < kSeqLen; ++t) {
        if (track[first + t].first != start + t) {
          complete = false;
          break;
        }
      }
      if (!complete) continue;
      ObsTrack observed;
      PredTrack future;
      for (int t = 0; t < kObsLen; ++t) {
        observed.col(t) = track[first + t].second;
      }
      for (int t = 0; t < kPredLen; ++t) {
        future.col(t) = track[first + kObsLen + t].second;
      }
      window.person_ids.push_back(static_cast<int>(person));
      window.observed.push_back(observed);
      window.future.push_back(future);
    }
    if (window.size() > options.min_persons) {
      windows->push_back(std::move(window));
    }
  }
}

}  // namespace

TrajectoryDataset::TrajectoryDataset(std::vector<TrajectoryWindow> windows,
                                     std::vector<std::string> files)
    : windows_(std::move(windows)), files_(std::move(files)) {
  for (const TrajectoryWindow& window : windows_) {
    CHECK_EQ(window.observed.size(), window.person_ids.size());
    CHECK_EQ(window.future.size(), window.person_ids.size());
    num_persons_ += window.size();
  }
}

TrajectoryDataset TrajectoryDataset::LoadFiles(
    const std::vector<std::string>& files, const Options& options) {
  if (options.skip < 1) {
    throw InputError("trajectory dataset: skip must be >= 1, got " +
                     std::to_string(options.skip));
  }
  std::vector<TrajectoryWindow> windows;
  for (size_t i = 0; i < files.size(); ++i) {
    AddFileWindows(ReadRows(files[i]), static_cast<int>(i), options, &windows);
  }
  return TrajectoryDataset(std::move(windows), files);
}

TrajectoryDataset TrajectoryDataset::LoadDirectory(const std::string& directory,
                                                   const Options& options) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    throw InputError(directory + ": not a directory of trajectory files");
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  if (error) throw InputError(directory + ": cannot list: " + error.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw InputError(directory + ": no trajectory files in the directory");
  }
  return LoadFiles(files, options);
}

ObservedScene WindowScene(const TrajectoryWindow& window) {
  ObservedScene scene;
  scene.ids = window.person_ids;
  scene.tracks = window.observed;
  scene.last_stamps.assign(
      window.size(), (window.first_frame + kObsLen - 1) * kPredictionStep);
  return scene;
}

std::string DefaultEthUcyRoot() {
  return std::string(MPTEB_PREDICTORS_SOURCE_DIR) + "/data/eth_ucy";
}

const std::vector<std::string>& EthUcyScenes() {
  static const std::vector<std::string> kScenes = {"eth", "hotel", "univ",
                                                   "zara1", "zara2"};
  return kScenes;
}

std::string EthUcyDirectory(const std::string& data_root,
                            const std::string& scene,
                            const std::string& split) {
  auto check = [](const std::string& what, const std::string& value,
                  const std::vector<std::string>& allowed) {
    if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) {
      return;
    }
    std::string message = "unknown " + what + " '" + value + "' (one of";
    for (const std::string& name : allowed) message += " " + name;
    message += ")";
    const std::string hint = NearestName(value, allowed);
    if (!hint.empty()) message += "; did you mean '" + hint + "'?";
    throw InputError(message);
  };
  check("scene", scene, EthUcyScenes());
  check("split", split, {"train", "val", "test"});
  return (std::filesystem::path(data_root) / scene / split).string();
}

}  // namespace mpteb
