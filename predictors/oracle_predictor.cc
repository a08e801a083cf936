#include "predictors/oracle_predictor.h"

#include "framework/input_error.h"
#include "glog/logging.h"

namespace mpteb {

void OraclePredictor::SetFutures(
    const std::map<int, std::vector<Eigen::Vector2d>>& futures) {
  std::map<int, PredTrack> checked;
  for (const auto& [id, positions] : futures) {
    const std::string what = "oracle future of agent " + std::to_string(id);
    if (static_cast<int>(positions.size()) < kPredLen) {
      throw InputError(what + ": " + std::to_string(positions.size()) +
                       " positions, need " + std::to_string(kPredLen));
    }
    PredTrack track;
    for (int t = 0; t < kPredLen; ++t) {
      if (!positions[t].allFinite()) {
        throw InputError(what + ": position " + std::to_string(t) +
                         " is NaN or infinite");
      }
      track.col(t) = positions[t];
    }
    checked.emplace(id, track);
  }
  futures_ = std::move(checked);
}

SceneFutures OraclePredictor::PredictScene(const ObservedScene& scene,
                                           int num_samples,
                                           uint64_t seed) const {
  CHECK_GE(num_samples, 1);
  SceneFutures futures(scene.size());
  ObservedScene missing;
  std::vector<int> missing_index;
  for (int a = 0; a < scene.size(); ++a) {
    const auto it = futures_.find(scene.ids[a]);
    if (it != futures_.end()) {
      futures[a].assign(num_samples, it->second);
      continue;
    }
    if (!options_.missing_to_constant_velocity) {
      throw InputError("oracle predictor: no future was set for agent " +
                       std::to_string(scene.ids[a]));
    }
    missing.ids.push_back(scene.ids[a]);
    missing.tracks.push_back(scene.tracks[a]);
    missing.last_stamps.push_back(scene.last_stamps[a]);
    missing_index.push_back(a);
  }
  if (!missing_index.empty()) {
    SceneFutures fallback = fallback_.PredictScene(missing, num_samples, seed);
    for (size_t i = 0; i < missing_index.size(); ++i) {
      futures[missing_index[i]] = std::move(fallback[i]);
    }
  }
  return futures;
}

}  // namespace mpteb
