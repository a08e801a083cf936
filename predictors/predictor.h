#ifndef MPTEB_PREDICTORS_PREDICTOR_H_
#define MPTEB_PREDICTORS_PREDICTOR_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"

namespace mpteb {

// Human motion prediction at the rate of the ETH/UCY benchmark and of the
// released Social GAN models: 8 observed positions and 12 predicted ones,
// 0.4 s apart (3.2 s of history, 4.8 s of future).
inline constexpr int kObsLen = 8;
inline constexpr int kPredLen = 12;
inline constexpr double kPredictionStep = 0.4;  // s

// Positions in metres in a fixed world frame, one column per time step,
// oldest first.  ObsTrack's last column is the current position.
using ObsTrack = Eigen::Matrix<double, 2, kObsLen>;
using PredTrack = Eigen::Matrix<double, 2, kPredLen>;

// The observed past of one agent, as a tracker gives it.
struct AgentHistory {
  int id = 0;
  // Oldest first; the last one is the current position.  Positions must be
  // kPredictionStep apart in time (see ResampleHistory for other rates).
  std::vector<Eigen::Vector2d> positions;
  // Time of each position in seconds, same length, strictly increasing.
  std::vector<double> stamps;
};

// Everyone a prediction is asked for.  The robot, when given, is predicted
// as one more agent of the scene (interaction-aware models such as Social GAN
// then see it, and its own "socially acceptable" future is predicted too).
struct PredictorInput {
  std::vector<AgentHistory> people;
  std::optional<AgentHistory> robot;
};

// K sampled futures of one agent.
struct AgentForecast {
  int id = 0;
  // Times of the kPredLen future positions: last stamp + (t + 1) * step.
  std::vector<double> stamps;
  // samples[k] is the k-th sampled future.
  std::vector<PredTrack> samples;
};

struct PredictorOutput {
  std::vector<AgentForecast> people;  // in the order of PredictorInput::people
  std::optional<AgentForecast> robot;
};

// The checked, fixed-length form of a PredictorInput that every predictor
// computes on: one ObsTrack per agent, the robot (if any) last.
struct ObservedScene {
  std::vector<int> ids;
  std::vector<ObsTrack> tracks;
  std::vector<double> last_stamps;  // time of each track's last column
  int robot_index = -1;             // index of the robot agent, or -1
  int size() const { return static_cast<int>(tracks.size()); }
};

// Futures of a scene: futures[agent][sample].
using SceneFutures = std::vector<std::vector<PredTrack>>;

// Checks one history and brings it to kObsLen positions.  The rule for
// short tracks, which a tracker produces for people it has just seen:
//  - more than kObsLen positions: the last kObsLen are used;
//  - 2 to kObsLen - 1 positions: the missing older positions are filled by
//    extrapolating backwards at the track's mean velocity (first to last
//    position), i.e. the person is assumed to have walked at constant
//    velocity before it was seen;
//  - 1 position: repeated, i.e. the person is assumed to be standing.
// Throws InputError (naming `what`, e.g. "person 7") for an empty history,
// positions and stamps of different lengths, a NaN or infinite value,
// stamps that do not increase, or stamps not kPredictionStep apart (10%
// tolerance).
ObsTrack NormalizeHistory(const AgentHistory& history, const std::string& what,
                          double* last_stamp);

// Checks a PredictorInput (also: duplicate ids) and builds its scene.
ObservedScene MakeObservedScene(const PredictorInput& input);

// Linearly interpolates a track given at any times to `count` positions
// kPredictionStep apart ending at its last stamp (fewer when the track is
// shorter than that); positions before the first stamp are not invented.
// Throws InputError like NormalizeHistory for bad values.
AgentHistory ResampleHistory(const AgentHistory& history, int count = kObsLen);

// Predicts K sampled futures of kPredLen positions for every agent of a
// scene.  Implementations are const and thread-safe: all randomness comes
// from `seed` (same seed, same numbers).  The layer knows nothing of any
// simulator or planner.
class Predictor {
 public:
  virtual ~Predictor() = default;

  // Short name for reports, e.g. "cv", "linear", "sgan-20vp-20_zara1_12".
  virtual std::string Name() const = 0;

  // True when every sample is the same (evaluation may then draw one).
  virtual bool IsDeterministic() const { return false; }

  // futures[a][k] for every agent a of the scene and k < num_samples.
  virtual SceneFutures PredictScene(const ObservedScene& scene, int num_samples,
                                    uint64_t seed) const = 0;

  // Checks and normalises the input (InputError on bad input), predicts,
  // and stamps the result.
  PredictorOutput Predict(const PredictorInput& input, int num_samples,
                          uint64_t seed) const;
};

// Mixes a seed with an index (window number, agent number) into a new
// well-spread seed, so that parallel work is reproducible.
uint64_t MixSeed(uint64_t seed, uint64_t index);

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_PREDICTOR_H_
