#ifndef MPTEB_PREDICTORS_SGAN_MODEL_FILE_H_
#define MPTEB_PREDICTORS_SGAN_MODEL_FILE_H_

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "predictors/json_reader.h"

namespace mpteb {

// Social GAN model files: the JSON format of the released weights in
// models/sgan_official (see its README), which the trainer writes too.
//
//   { "format": "mpteb-sgan-1",               (optional)
//     "source_sha256": "...",                 (optional, released files)
//     "args": { sgan's training arguments },
//     "tensors": { "<generator state-dict name>": {"shape": [..], "data": [..]}
//     }, "d_tensors": { discriminator tensors },  (optional; trained files)
//     "training": { ... }                      (optional; for --resume) }
//
// "tensors" is the generator used for prediction; for a trained file it is
// the checkpoint with the lowest validation ADE, and "d_tensors" the
// discriminator of the same iteration.  "training" holds what resuming needs:
//   { "scene", "seed", "iteration", "epoch", "batch_cursor",
//     "num_iterations", "best_iteration", "best_val_ade",
//     "g_tensors", "d_tensors"           (the latest weights),
//     "g_adam", "d_adam": { "step", "exp_avg": {tensors},
//                           "exp_avg_sq": {tensors} },
//     "history": [[iteration, d_loss, g_l2_loss, g_adv_loss, val_ade,
//                  val_fde], ...] }
// Tensor values are float32; they are written with 9 significant digits so
// that they read back exactly.

// The architecture arguments, with sgan's argument names.
struct SganConfig {
  int obs_len = 8;
  int pred_len = 12;
  int embedding_dim = 16;
  int encoder_h_dim_g = 32;
  int decoder_h_dim_g = 32;
  int mlp_dim = 64;
  int bottleneck_dim = 8;
  int noise_dim = 8;                      // sgan's noise_dim[0]; 0 = no noise
  std::string noise_type = "gaussian";    // gaussian | uniform
  std::string noise_mix_type = "global";  // global | ped
  std::string pooling_type = "pool_net";  // pool_net | none
  // Discriminator and training arguments (defaults: the released models').
  std::string d_type = "global";  // global | local
  int encoder_h_dim_d = 48;
  int best_k = 20;
  double l2_loss_weight = 1.0;
  double g_learning_rate = 1e-4;
  double d_learning_rate = 1e-3;
  double clipping_threshold_g = 2.0;
  int batch_size = 64;
  int num_epochs = 200;
  int checkpoint_every = 300;
  std::string dataset_name;

  bool pooling() const { return pooling_type == "pool_net"; }
  // sgan's mlp_decoder_needed().
  bool context_mlp() const {
    return noise_dim > 0 || pooling() || encoder_h_dim_g != decoder_h_dim_g;
  }
};

struct TensorData {
  std::vector<int> shape;
  std::vector<float> values;  // row-major
  int64_t size() const;
};

using TensorMap = std::map<std::string, TensorData>;

struct AdamStateData {
  int64_t step = 0;
  TensorMap exp_avg;
  TensorMap exp_avg_sq;
};

struct SganTrainingState {
  std::string scene;
  uint64_t seed = 0;
  int64_t iteration = 0;       // iterations done
  int64_t epoch = 0;           // epochs started (the current one)
  int64_t batch_cursor = 0;    // next batch of the current epoch
  int64_t num_iterations = 0;  // planned total
  int64_t best_iteration = -1;
  double best_val_ade = 0.0;
  TensorMap generator;      // latest
  TensorMap discriminator;  // latest
  AdamStateData g_adam;
  AdamStateData d_adam;
  // iteration, d_loss, g_l2_loss, g_adv_loss, val_ade, val_fde
  std::vector<std::array<double, 6>> history;
};

struct SganModelFile {
  SganConfig config;
  std::string source_sha256;
  TensorMap generator;
  TensorMap discriminator;  // empty for the released files
  std::optional<SganTrainingState> training;
};

// Expected tensor names and shapes of the generator and discriminator for
// a configuration (PyTorch state-dict names, as in the released files).
std::map<std::string, std::vector<int>> GeneratorShapes(
    const SganConfig& config);
std::map<std::string, std::vector<int>> DiscriminatorShapes(
    const SganConfig& config);

// Reads and checks a model file.  Throws InputError naming the file and the
// key or tensor for: a missing file, a syntax error or truncation, missing
// or unsupported arguments (pool_every_timestep, batch_norm, spool pooling,
// num_layers != 1, dropout != 0, obs_len != 8, pred_len != 12), a missing,
// unexpected or wrongly shaped tensor, or a value that is not a finite
// float32.  The discriminator and training sections are checked when present.
SganModelFile LoadSganModelFile(const std::string& path);
// The same checks on a parsed file (ParseJson); `path` names it in
// messages.
SganModelFile ReadSganModelFile(const JsonValue& root, const std::string& path);

// Writes `model` (atomically: to path + ".tmp", then renamed).  InputError
// when the file cannot be written.
void SaveSganModelFile(const SganModelFile& model, const std::string& path);

// Writes the generator of the model file `in_path` (its best-validation
// weights for a trained file) and its arguments to `out_path`, without the
// discriminator and the training state: what prediction needs, ~0.6 MB for
// SGAN-20VP-20 instead of ~6 MB.  The result loads like a released file.
// Returns what was read.  InputError as LoadSganModelFile and
// SaveSganModelFile; also when the two paths are the same file.
SganModelFile ExportSganGenerator(const std::string& in_path,
                                  const std::string& out_path);

// Checks `tensors` against `shapes`; InputError "<source>: <section>: ..."
// naming the tensor.
void CheckTensors(const TensorMap& tensors,
                  const std::map<std::string, std::vector<int>>& shapes,
                  const std::string& source, const std::string& section);

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_SGAN_MODEL_FILE_H_
