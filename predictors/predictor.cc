#include "predictors/predictor.h"

#include <cmath>
#include <set>
#include <sstream>

#include "framework/input_error.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

// Tolerance on the spacing of history stamps, as a fraction of the step.
constexpr double kStepTolerance = 0.1;

void CheckValues(const AgentHistory& history, const std::string& what) {
  if (history.positions.empty()) {
    throw InputError(what + ": empty history (at least one position needed)");
  }
  if (history.stamps.size() != history.positions.size()) {
    throw InputError(what + ": " + std::to_string(history.positions.size()) +
                     " positions but " + std::to_string(history.stamps.size()) +
                     " stamps");
  }
  for (size_t i = 0; i < history.positions.size(); ++i) {
    if (!history.positions[i].allFinite()) {
      throw InputError(what + ": position " + std::to_string(i) +
                       " is NaN or infinite");
    }
    if (!std::isfinite(history.stamps[i])) {
      throw InputError(what + ": stamp " + std::to_string(i) +
                       " is NaN or infinite");
    }
    if (i > 0 && !(history.stamps[i] > history.stamps[i - 1])) {
      throw InputError(what + ": stamps do not increase at position " +
                       std::to_string(i));
    }
  }
}

}  // namespace

ObsTrack NormalizeHistory(const AgentHistory& history, const std::string& what,
                          double* last_stamp) {
  CheckValues(history, what);
  const int n = static_cast<int>(history.positions.size());
  const int used = std::min(n, kObsLen);
  const int first = n - used;
  for (int i = first + 1; i < n; ++i) {
    const double dt = history.stamps[i] - history.stamps[i - 1];
    if (std::abs(dt - kPredictionStep) > kStepTolerance * kPredictionStep) {
      std::ostringstream out;
      out << what << ": stamps " << i - 1 << " and " << i << " are " << dt
          << " s apart; the predictors need positions " << kPredictionStep
          << " s apart (resample the track, e.g. with ResampleHistory)";
      throw InputError(out.str());
    }
  }
  ObsTrack track;
  const int missing = kObsLen - used;
  for (int i = 0; i < used; ++i) {
    track.col(missing + i) = history.positions[first + i];
  }
  if (missing > 0) {
    // Constant-velocity backward extrapolation; zero velocity for a single
    // position.
    Eigen::Vector2d step_displacement = Eigen::Vector2d::Zero();
    if (used >= 2) {
      step_displacement = (track.col(kObsLen - 1) - track.col(missing)) /
                          static_cast<double>(used - 1);
    }
    for (int i = missing - 1; i >= 0; --i) {
      track.col(i) = track.col(i + 1) - step_displacement;
    }
  }
  if (last_stamp != nullptr) *last_stamp = history.stamps.back();
  return track;
}

ObservedScene MakeObservedScene(const PredictorInput& input) {
  ObservedScene scene;
  std::set<int> ids;
  const int count =
      static_cast<int>(input.people.size()) + (input.robot.has_value() ? 1 : 0);
  scene.ids.reserve(count);
  scene.tracks.reserve(count);
  scene.last_stamps.reserve(count);
  auto add = [&](const AgentHistory& history, const std::string& what) {
    if (!ids.insert(history.id).second) {
      throw InputError(what + ": id " + std::to_string(history.id) +
                       " is used by another agent of the scene");
    }
    double last_stamp = 0.0;
    scene.tracks.push_back(NormalizeHistory(history, what, &last_stamp));
    scene.ids.push_back(history.id);
    scene.last_stamps.push_back(last_stamp);
  };
  for (const AgentHistory& person : input.people) {
    add(person, "person " + std::to_string(person.id));
  }
  if (input.robot.has_value()) {
    scene.robot_index = scene.size();
    add(*input.robot, "robot (id " + std::to_string(input.robot->id) + ")");
  }
  return scene;
}

AgentHistory ResampleHistory(const AgentHistory& history, int count) {
  CHECK_GT(count, 0);
  CheckValues(history, "track " + std::to_string(history.id));
  AgentHistory out;
  out.id = history.id;
  const double t_last = history.stamps.back();
  const double t_first = history.stamps.front();
  std::vector<double> times;
  for (int k = 0; k < count; ++k) {
    const double t = t_last - k * kPredictionStep;
    // A small slack so that a track sampled exactly at the step keeps its
    // first position despite rounding.
    if (t < t_first - 1e-9) break;
    times.push_back(t);
  }
  for (auto it = times.rbegin(); it != times.rend(); ++it) {
    const double t = *it;
    // The segment [stamps[segment], stamps[segment + 1]] holding t.
    size_t segment = 0;
    while (segment + 1 < history.stamps.size() &&
           history.stamps[segment + 1] < t) {
      ++segment;
    }
    Eigen::Vector2d p;
    if (segment + 1 >= history.stamps.size() || t <= history.stamps[segment]) {
      p = history.positions[std::min(segment, history.positions.size() - 1)];
    } else {
      const double a = (t - history.stamps[segment]) /
                       (history.stamps[segment + 1] - history.stamps[segment]);
      p = (1.0 - a) * history.positions[segment] +
          a * history.positions[segment + 1];
    }
    out.positions.push_back(p);
    out.stamps.push_back(t);
  }
  return out;
}

PredictorOutput Predictor::Predict(const PredictorInput& input, int num_samples,
                                   uint64_t seed) const {
  if (num_samples < 1) {
    throw InputError("predictor " + Name() +
                     ": number of samples must be at least 1, got " +
                     std::to_string(num_samples));
  }
  const ObservedScene scene = MakeObservedScene(input);
  PredictorOutput output;
  if (scene.size() == 0) return output;
  SceneFutures futures = PredictScene(scene, num_samples, seed);
  CHECK_EQ(static_cast<int>(futures.size()), scene.size());
  for (int a = 0; a < scene.size(); ++a) {
    CHECK_EQ(static_cast<int>(futures[a].size()), num_samples);
    AgentForecast forecast;
    forecast.id = scene.ids[a];
    forecast.stamps.resize(kPredLen);
    for (int t = 0; t < kPredLen; ++t) {
      forecast.stamps[t] = scene.last_stamps[a] + (t + 1) * kPredictionStep;
    }
    forecast.samples = std::move(futures[a]);
    if (a == scene.robot_index) {
      output.robot = std::move(forecast);
    } else {
      output.people.push_back(std::move(forecast));
    }
  }
  return output;
}

uint64_t MixSeed(uint64_t seed, uint64_t index) {
  // SplitMix64 finaliser over the pair.
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace mpteb
