#include "sim/recording.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "framework/input_error.h"
#include "glog/logging.h"

#ifndef MPTEB_SIM_SOURCE_DIR
#error "MPTEB_SIM_SOURCE_DIR must be defined by the build"
#endif

namespace mpteb {
namespace sim {
namespace {

// Times within this of a person's first or last annotation count as
// present: the simulator's clock (steps * dt) and the annotations' (steps *
// 0.4 s - start) differ by rounding only.
constexpr double kTimeEpsilon = 1e-6;
// Frame and person ids are whole numbers stored as floats; larger ones are
// not ids.
constexpr double kMaxId = 2147483647.0;

[[noreturn]] void FailLine(const std::string& source, int line,
                           const std::string& what) {
  throw InputError(source + ":" + std::to_string(line) + ": " + what);
}

bool WholeNumber(double v) {
  return std::isfinite(v) && v >= 0.0 && v <= kMaxId && std::floor(v) == v;
}

}  // namespace

Recording ParseRecording(std::istream& in, const std::string& source) {
  struct Row {
    long frame;
    Eigen::Vector2d position;
  };
  std::map<int, std::vector<Row>> by_person;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    double v[4];
    const char* p = text.c_str();
    for (int k = 0; k < 4; ++k) {
      char* end = nullptr;
      errno = 0;
      v[k] = std::strtod(p, &end);
      if (end == p || errno == ERANGE || !std::isfinite(v[k])) {
        FailLine(source, line,
                 "expected 4 finite numbers 'frame_id ped_id x y' (tab "
                 "separated), got '" +
                     text + "'");
      }
      p = end;
    }
    if (std::string(p).find_first_not_of(" \t\r") != std::string::npos) {
      FailLine(
          source, line,
          "expected 4 numbers 'frame_id ped_id x y', got more: '" + text + "'");
    }
    if (!WholeNumber(v[0]) || !WholeNumber(v[1])) {
      FailLine(source, line,
               "frame_id and ped_id must be whole numbers in [0, 2147483647], "
               "got '" +
                   text + "'");
    }
    by_person[static_cast<int>(v[1])].push_back(
        {static_cast<long>(v[0]), Eigen::Vector2d(v[2], v[3])});
  }
  if (in.bad()) throw InputError(source + ": cannot read the file");
  std::vector<long> frames;
  for (const auto& [id, rows] : by_person) {
    for (const Row& r : rows) frames.push_back(r.frame);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  if (frames.size() < 2) {
    throw InputError(source +
                     ": a recording needs at least two annotated frames, has " +
                     std::to_string(frames.size()));
  }
  Recording r;
  r.source = source;
  r.first_frame = frames.front();
  r.frame_step = std::numeric_limits<long>::max();
  for (size_t i = 1; i < frames.size(); ++i) {
    r.frame_step = std::min(r.frame_step, frames[i] - frames[i - 1]);
  }
  for (long f : frames) {
    if ((f - r.first_frame) % r.frame_step != 0) {
      throw InputError(source + ": frame " + std::to_string(f) +
                       " is not on the frame step " +
                       std::to_string(r.frame_step) + " from the first frame " +
                       std::to_string(r.first_frame) +
                       " (the annotations must be evenly spaced)");
    }
  }
  auto time_of = [&r](long frame) {
    return static_cast<double>((frame - r.first_frame) / r.frame_step) *
           kAnnotationPeriod;
  };
  r.length = time_of(frames.back());
  for (auto& [id, rows] : by_person) {
    std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
      return a.frame < b.frame;
    });
    RecordedPerson person;
    person.id = id;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && rows[i].frame == rows[i - 1].frame) {
        throw InputError(source + ": person " + std::to_string(id) +
                         " is annotated twice in frame " +
                         std::to_string(rows[i].frame));
      }
      person.times.push_back(time_of(rows[i].frame));
      person.positions.push_back(rows[i].position);
    }
    r.people.push_back(std::move(person));
  }
  return r;
}

Recording LoadRecording(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path +
                     ": cannot open the recording (the data folder is "
                     "MPTEB_DATA_DIR when set, else the source tree's data/)");
  }
  return ParseRecording(in, path);
}

std::string DataDirectory() {
  const char* dir = std::getenv("MPTEB_DATA_DIR");
  if (dir != nullptr && dir[0] != '\0') return dir;
  return std::string(MPTEB_SIM_SOURCE_DIR) + "/data";
}

const std::vector<std::string>& ReplayDatasets() {
  static const std::vector<std::string> kDatasets = {"eth", "hotel", "univ",
                                                     "zara1", "zara2"};
  return kDatasets;
}

std::vector<std::string> ReplayRecordings(const std::string& dataset) {
  if (dataset == "eth") return {"biwi_eth"};
  if (dataset == "hotel") return {"biwi_hotel"};
  if (dataset == "univ") return {"students001", "students003"};
  if (dataset == "zara1") return {"crowds_zara01"};
  if (dataset == "zara2") return {"crowds_zara02"};
  return {};
}

std::string ReplayRecordingPath(const std::string& dataset,
                                const std::string& recording) {
  return DataDirectory() + "/eth_ucy/" + dataset + "/test/" + recording +
         ".txt";
}

void InterpolatePath(const std::vector<double>& times,
                     const std::vector<Eigen::Vector2d>& positions, double t,
                     Eigen::Vector2d* position, Eigen::Vector2d* velocity) {
  CHECK(!times.empty());
  CHECK_EQ(times.size(), positions.size());
  const size_t n = times.size();
  if (n == 1) {
    *position = positions[0];
    velocity->setZero();
    return;
  }
  size_t j = static_cast<size_t>(
      std::upper_bound(times.begin(), times.end(), t) - times.begin());
  j = std::clamp<size_t>(j, 1, n - 1);
  const double t0 = times[j - 1];
  const double t1 = times[j];
  const double a = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
  *position = (1.0 - a) * positions[j - 1] + a * positions[j];
  *velocity = (positions[j] - positions[j - 1]) / (t1 - t0);
}

bool ReplayTrack::Overlaps(const RecordedPerson& person, double start,
                           double duration) {
  return !person.times.empty() &&
         person.times.front() <= start + duration + kTimeEpsilon &&
         person.times.back() >= start - kTimeEpsilon;
}

ReplayTrack::ReplayTrack(const RecordedPerson& person, double start,
                         double duration, const Eigen::Vector2d& offset) {
  CHECK(Overlaps(person, start, duration)) << "person " << person.id;
  const std::vector<double>& t = person.times;
  const size_t n = t.size();
  // From the last annotation at or before the window's start to the first
  // at or after its end: what interpolation inside the window needs.
  size_t lo = 0;
  while (lo + 1 < n && t[lo + 1] <= start) ++lo;
  size_t hi = n - 1;
  while (hi > lo && t[hi - 1] >= start + duration) --hi;
  for (size_t k = lo; k <= hi; ++k) {
    times_.push_back(t[k] - start);
    positions_.push_back(person.positions[k] + offset);
  }
  appear_ = std::max(0.0, t.front() - start);
  leave_ = std::min(duration, t.back() - start);
  // A person touching the window only within the tolerance is present at
  // that one instant.
  if (leave_ < appear_) leave_ = appear_;
}

bool ReplayTrack::ActiveAt(double t) const {
  return t >= appear_ - kTimeEpsilon && t <= leave_ + kTimeEpsilon;
}

void ReplayTrack::StateAt(double t, Eigen::Vector2d* position,
                          Eigen::Vector2d* velocity, bool* active) const {
  *active = ActiveAt(t);
  InterpolatePath(times_, positions_, std::clamp(t, appear_, leave_), position,
                  velocity);
  if (!*active) velocity->setZero();
}

void ReplayTrack::ExtendBounds(Bounds* bounds) const {
  Eigen::Vector2d p;
  Eigen::Vector2d v;
  bool active = false;
  StateAt(appear_, &p, &v, &active);
  bounds->Extend(p);
  StateAt(leave_, &p, &v, &active);
  bounds->Extend(p);
  for (size_t k = 0; k < times_.size(); ++k) {
    if (times_[k] >= appear_ && times_[k] <= leave_) {
      bounds->Extend(positions_[k]);
    }
  }
}

}  // namespace sim
}  // namespace mpteb
