#include "predictors/sgan_model_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "framework/input_error.h"
#include "predictors/json_reader.h"

namespace mpteb {
namespace {

constexpr char kFormat[] = "mpteb-sgan-1";

std::string ShapeString(const std::vector<int>& shape) {
  std::string out = "[";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) out += ", ";
    out += std::to_string(shape[i]);
  }
  return out + "]";
}

void AddLinear(const std::string& name, int in, int out,
               std::map<std::string, std::vector<int>>* shapes) {
  (*shapes)[name + ".weight"] = {out, in};
  (*shapes)[name + ".bias"] = {out};
}

void AddLstm(const std::string& name, int in, int hidden,
             std::map<std::string, std::vector<int>>* shapes) {
  (*shapes)[name + ".weight_ih_l0"] = {4 * hidden, in};
  (*shapes)[name + ".weight_hh_l0"] = {4 * hidden, hidden};
  (*shapes)[name + ".bias_ih_l0"] = {4 * hidden};
  (*shapes)[name + ".bias_hh_l0"] = {4 * hidden};
}

// Reads the members of one JSON object with errors naming file and key.
class ObjectReader {
 public:
  ObjectReader(const JsonValue& value, const std::string& source,
               const std::string& path)
      : value_(value), source_(source), path_(path) {
    if (!value_.IsObject()) Fail("", "expected an object");
  }

  [[noreturn]] void Fail(const std::string& key,
                         const std::string& what) const {
    std::string full = path_;
    if (!key.empty()) full += (full.empty() ? "" : ".") + key;
    throw InputError(source_ + ": key '" + full + "': " + what);
  }

  std::string KeyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  const JsonValue* Find(const std::string& key) const {
    return value_.Find(key);
  }

  const JsonValue& Get(const std::string& key) const {
    const JsonValue* child = value_.Find(key);
    if (child == nullptr) Fail(key, "missing (required)");
    return *child;
  }

  double GetNumber(const std::string& key) const {
    const JsonValue& child = Get(key);
    if (!child.IsNumber()) {
      Fail(key, std::string("expected a number, got ") +
                    JsonValue::TypeName(child.type()));
    }
    return child.number();
  }

  double GetNumber(const std::string& key, double default_value) const {
    return Find(key) == nullptr ? default_value : GetNumber(key);
  }

  int64_t GetInteger(const std::string& key, int64_t min, int64_t max) const {
    const double x = GetNumber(key);
    if (x != std::floor(x) || x < static_cast<double>(min) ||
        x > static_cast<double>(max)) {
      std::ostringstream out;
      out << "expected an integer in [" << min << ", " << max << "], got " << x;
      Fail(key, out.str());
    }
    return static_cast<int64_t>(x);
  }

  int GetInt(const std::string& key, int default_value, int min,
             int max) const {
    if (Find(key) == nullptr) return default_value;
    return static_cast<int>(GetInteger(key, min, max));
  }

  int GetInt(const std::string& key, int min, int max) const {
    return static_cast<int>(GetInteger(key, min, max));
  }

  bool GetBool(const std::string& key, bool default_value) const {
    const JsonValue* child = Find(key);
    if (child == nullptr || child->IsNull()) return default_value;
    // sgan stores some flags as 0/1 integers.
    if (child->IsNumber() && (child->number() == 0 || child->number() == 1)) {
      return child->number() == 1;
    }
    if (!child->IsBool()) Fail(key, "expected true or false");
    return child->boolean();
  }

  std::string GetString(const std::string& key,
                        const std::string& default_value) const {
    const JsonValue* child = Find(key);
    if (child == nullptr || child->IsNull()) return default_value;
    if (!child->IsString()) Fail(key, "expected a string");
    return child->string();
  }

  const std::string& source() const { return source_; }

 private:
  const JsonValue& value_;
  const std::string& source_;
  std::string path_;
};

SganConfig ReadConfig(const JsonValue& args_value, const std::string& source) {
  ObjectReader args(args_value, source, "args");
  SganConfig config;
  config.obs_len = args.GetInt("obs_len", 1, 1000);
  config.pred_len = args.GetInt("pred_len", 1, 1000);
  if (config.obs_len != 8) args.Fail("obs_len", "only obs_len 8 is supported");
  if (config.pred_len != 12) {
    args.Fail("pred_len", "only pred_len 12 is supported");
  }
  config.embedding_dim = args.GetInt("embedding_dim", 1, 4096);
  config.encoder_h_dim_g = args.GetInt("encoder_h_dim_g", 1, 4096);
  config.decoder_h_dim_g = args.GetInt("decoder_h_dim_g", 1, 4096);
  config.mlp_dim = args.GetInt("mlp_dim", 1, 65536);
  config.bottleneck_dim = args.GetInt("bottleneck_dim", 1, 65536);
  const JsonValue& noise = args.Get("noise_dim");
  if (noise.IsNull()) {
    config.noise_dim = 0;
  } else if (noise.IsNumber()) {
    config.noise_dim = args.GetInt("noise_dim", 0, 4096);
  } else if (noise.IsNumberArray() && noise.size() == 1 &&
             noise.numbers()[0] >= 0 && noise.numbers()[0] <= 4096 &&
             noise.numbers()[0] == std::floor(noise.numbers()[0])) {
    config.noise_dim = static_cast<int>(noise.numbers()[0]);
  } else {
    args.Fail("noise_dim", "expected null, an integer or [integer]");
  }
  if (config.noise_dim >= config.decoder_h_dim_g) {
    args.Fail("noise_dim", "must be smaller than decoder_h_dim_g");
  }
  config.noise_type = args.GetString("noise_type", "gaussian");
  if (config.noise_type != "gaussian" && config.noise_type != "uniform") {
    args.Fail("noise_type", "expected 'gaussian' or 'uniform', got '" +
                                config.noise_type + "'");
  }
  config.noise_mix_type = args.GetString("noise_mix_type", "ped");
  if (config.noise_mix_type != "global" && config.noise_mix_type != "ped") {
    args.Fail("noise_mix_type", "expected 'global' or 'ped', got '" +
                                    config.noise_mix_type + "'");
  }
  config.pooling_type = args.GetString("pooling_type", "none");
  if (config.pooling_type == "None") config.pooling_type = "none";
  if (config.pooling_type != "pool_net" && config.pooling_type != "none") {
    args.Fail("pooling_type", "expected 'pool_net' or 'none' ('" +
                                  config.pooling_type + "' is not supported)");
  }
  if (args.GetBool("pool_every_timestep", false)) {
    args.Fail("pool_every_timestep", "only false is supported");
  }
  if (args.GetBool("batch_norm", false)) {
    args.Fail("batch_norm", "only false is supported");
  }
  if (args.GetInt("num_layers", 1, 1, 1000) != 1) {
    args.Fail("num_layers", "only 1 is supported");
  }
  if (args.GetNumber("dropout", 0.0) != 0.0) {
    args.Fail("dropout", "only 0 is supported");
  }
  config.d_type = args.GetString("d_type", "global");
  if (config.d_type != "global" && config.d_type != "local") {
    args.Fail("d_type", "expected 'global' or 'local'");
  }
  config.encoder_h_dim_d = args.GetInt("encoder_h_dim_d", 48, 1, 4096);
  config.best_k = args.GetInt("best_k", 20, 1, 1000);
  config.l2_loss_weight = args.GetNumber("l2_loss_weight", 1.0);
  config.g_learning_rate = args.GetNumber("g_learning_rate", 1e-4);
  config.d_learning_rate = args.GetNumber("d_learning_rate", 1e-3);
  config.clipping_threshold_g = args.GetNumber("clipping_threshold_g", 2.0);
  config.batch_size = args.GetInt("batch_size", 64, 1, 1 << 20);
  config.num_epochs = args.GetInt("num_epochs", 200, 0, 1 << 20);
  config.checkpoint_every = args.GetInt("checkpoint_every", 300, 1, 1 << 30);
  config.dataset_name = args.GetString("dataset_name", "");
  return config;
}

TensorMap ReadTensors(const JsonValue& value, const std::string& source,
                      const std::string& section) {
  ObjectReader reader(value, source, section);
  TensorMap tensors;
  for (const auto& [name, entry] : value.members()) {
    const std::string what = "tensor '" + name + "'";
    if (!entry.IsObject()) {
      throw InputError(source + ": " + section + ": " + what +
                       ": expected {\"shape\": [...], \"data\": [...]}");
    }
    const JsonValue* shape = entry.Find("shape");
    const JsonValue* data = entry.Find("data");
    if (shape == nullptr || data == nullptr) {
      throw InputError(source + ": " + section + ": " + what + ": missing '" +
                       (shape == nullptr ? "shape" : "data") + "'");
    }
    TensorData tensor;
    if (!shape->IsNumberArray()) {
      throw InputError(source + ": " + section + ": " + what +
                       ": 'shape' must be an array of integers");
    }
    for (double d : shape->numbers()) {
      if (d < 0 || d != std::floor(d) || d > 1e9) {
        throw InputError(source + ": " + section + ": " + what +
                         ": 'shape' must be an array of integers");
      }
      tensor.shape.push_back(static_cast<int>(d));
    }
    std::vector<int> data_shape;
    std::vector<double> values;
    FlattenJsonNumbers(*data, source, section + "." + name + ".data",
                       &data_shape, &values);
    if (static_cast<int64_t>(values.size()) != tensor.size()) {
      throw InputError(source + ": " + section + ": " + what + ": " +
                       std::to_string(values.size()) +
                       " values in 'data', but shape " +
                       ShapeString(tensor.shape) + " needs " +
                       std::to_string(tensor.size()));
    }
    tensor.values.resize(values.size());
    constexpr double kMax = std::numeric_limits<float>::max();
    for (size_t i = 0; i < values.size(); ++i) {
      if (!(std::abs(values[i]) <= kMax)) {
        throw InputError(source + ": " + section + ": " + what + ": value " +
                         std::to_string(i) + " is not a finite float32");
      }
      tensor.values[i] = static_cast<float>(values[i]);
    }
    tensors.emplace(name, std::move(tensor));
  }
  return tensors;
}

AdamStateData ReadAdam(const JsonValue& value, const std::string& source,
                       const std::string& path,
                       const std::map<std::string, std::vector<int>>& shapes) {
  ObjectReader reader(value, source, path);
  AdamStateData adam;
  adam.step = reader.GetInteger("step", 0, int64_t{1} << 50);
  adam.exp_avg = ReadTensors(reader.Get("exp_avg"), source, path + ".exp_avg");
  adam.exp_avg_sq =
      ReadTensors(reader.Get("exp_avg_sq"), source, path + ".exp_avg_sq");
  CheckTensors(adam.exp_avg, shapes, source, path + ".exp_avg");
  CheckTensors(adam.exp_avg_sq, shapes, source, path + ".exp_avg_sq");
  return adam;
}

SganTrainingState ReadTraining(const JsonValue& value,
                               const std::string& source,
                               const SganConfig& config) {
  ObjectReader reader(value, source, "training");
  SganTrainingState state;
  state.scene = reader.GetString("scene", "");
  // Seeds are written as decimal strings: 64-bit integers do not survive a
  // trip through a JSON double.
  const std::string seed = reader.GetString("seed", "0");
  const auto result =
      std::from_chars(seed.data(), seed.data() + seed.size(), state.seed);
  if (result.ec != std::errc() || result.ptr != seed.data() + seed.size()) {
    reader.Fail("seed", "expected a decimal integer string");
  }
  constexpr int64_t kMax = int64_t{1} << 50;
  state.iteration = reader.GetInteger("iteration", 0, kMax);
  state.epoch = reader.GetInteger("epoch", 0, kMax);
  state.batch_cursor = reader.GetInteger("batch_cursor", 0, kMax);
  state.num_iterations = reader.GetInteger("num_iterations", 0, kMax);
  state.best_iteration = reader.GetInteger("best_iteration", -1, kMax);
  state.best_val_ade = reader.GetNumber("best_val_ade");
  const auto g_shapes = GeneratorShapes(config);
  const auto d_shapes = DiscriminatorShapes(config);
  state.generator =
      ReadTensors(reader.Get("g_tensors"), source, "training.g_tensors");
  CheckTensors(state.generator, g_shapes, source, "training.g_tensors");
  state.discriminator =
      ReadTensors(reader.Get("d_tensors"), source, "training.d_tensors");
  CheckTensors(state.discriminator, d_shapes, source, "training.d_tensors");
  state.g_adam =
      ReadAdam(reader.Get("g_adam"), source, "training.g_adam", g_shapes);
  state.d_adam =
      ReadAdam(reader.Get("d_adam"), source, "training.d_adam", d_shapes);
  if (const JsonValue* history = reader.Find("history")) {
    if (!history->IsArray()) reader.Fail("history", "expected an array");
    for (const JsonValue& row : history->items()) {
      if (!row.IsNumberArray() || row.size() != 6) {
        reader.Fail("history", "expected rows of 6 numbers");
      }
      std::array<double, 6> entry;
      for (int i = 0; i < 6; ++i) entry[i] = row.numbers()[i];
      state.history.push_back(entry);
    }
  }
  return state;
}

void AppendNumber(double value, std::string* out) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

void AppendFloat(float value, std::string* out) {
  // Shortest representation that reads back to the same float.
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

void AppendTensors(const TensorMap& tensors, const std::string& indent,
                   std::string* out) {
  *out += "{";
  bool first = true;
  for (const auto& [name, tensor] : tensors) {
    *out += first ? "\n" : ",\n";
    first = false;
    *out += indent + "  ";
    AppendJsonString(name, out);
    *out += ": {\"shape\": [";
    for (size_t i = 0; i < tensor.shape.size(); ++i) {
      if (i > 0) *out += ", ";
      *out += std::to_string(tensor.shape[i]);
    }
    *out += "], \"data\": [";
    for (size_t i = 0; i < tensor.values.size(); ++i) {
      if (i > 0) *out += ", ";
      AppendFloat(tensor.values[i], out);
    }
    *out += "]}";
  }
  *out += "\n" + indent + "}";
}

void AppendConfig(const SganConfig& c, std::string* out) {
  auto key = [out](const char* name) {
    *out += "\n    \"";
    *out += name;
    *out += "\": ";
  };
  auto str = [out](const std::string& s) { AppendJsonString(s, out); };
  *out += "{";
  key("obs_len");
  *out += std::to_string(c.obs_len) + ",";
  key("pred_len");
  *out += std::to_string(c.pred_len) + ",";
  key("embedding_dim");
  *out += std::to_string(c.embedding_dim) + ",";
  key("encoder_h_dim_g");
  *out += std::to_string(c.encoder_h_dim_g) + ",";
  key("decoder_h_dim_g");
  *out += std::to_string(c.decoder_h_dim_g) + ",";
  key("mlp_dim");
  *out += std::to_string(c.mlp_dim) + ",";
  key("bottleneck_dim");
  *out += std::to_string(c.bottleneck_dim) + ",";
  key("noise_dim");
  *out += "[" + std::to_string(c.noise_dim) + "],";
  key("noise_type");
  str(c.noise_type);
  *out += ",";
  key("noise_mix_type");
  str(c.noise_mix_type);
  *out += ",";
  key("pooling_type");
  str(c.pooling_type);
  *out += ",";
  key("pool_every_timestep");
  *out += "false,";
  key("batch_norm");
  *out += "false,";
  key("num_layers");
  *out += "1,";
  key("dropout");
  *out += "0.0,";
  key("d_type");
  str(c.d_type);
  *out += ",";
  key("encoder_h_dim_d");
  *out += std::to_string(c.encoder_h_dim_d) + ",";
  key("best_k");
  *out += std::to_string(c.best_k) + ",";
  key("l2_loss_weight");
  AppendNumber(c.l2_loss_weight, out);
  *out += ",";
  key("g_learning_rate");
  AppendNumber(c.g_learning_rate, out);
  *out += ",";
  key("d_learning_rate");
  AppendNumber(c.d_learning_rate, out);
  *out += ",";
  key("clipping_threshold_g");
  AppendNumber(c.clipping_threshold_g, out);
  *out += ",";
  key("batch_size");
  *out += std::to_string(c.batch_size) + ",";
  key("num_epochs");
  *out += std::to_string(c.num_epochs) + ",";
  key("checkpoint_every");
  *out += std::to_string(c.checkpoint_every) + ",";
  key("d_steps");
  *out += "1,";
  key("g_steps");
  *out += "1,";
  key("skip");
  *out += "1,";
  key("delim");
  *out += "\"tab\",";
  key("dataset_name");
  str(c.dataset_name);
  *out += "\n  }";
}

void AppendAdam(const AdamStateData& adam, std::string* out) {
  *out += "{\"step\": " + std::to_string(adam.step) + ",\n      \"exp_avg\": ";
  AppendTensors(adam.exp_avg, "      ", out);
  *out += ",\n      \"exp_avg_sq\": ";
  AppendTensors(adam.exp_avg_sq, "      ", out);
  *out += "}";
}

}  // namespace

int64_t TensorData::size() const {
  int64_t n = 1;
  for (int d : shape) n *= d;
  return n;
}

std::map<std::string, std::vector<int>> GeneratorShapes(
    const SganConfig& config) {
  std::map<std::string, std::vector<int>> shapes;
  const int e = config.embedding_dim;
  const int h_enc = config.encoder_h_dim_g;
  const int h_dec = config.decoder_h_dim_g;
  AddLinear("encoder.spatial_embedding", 2, e, &shapes);
  AddLstm("encoder.encoder", e, h_enc, &shapes);
  AddLinear("decoder.spatial_embedding", 2, e, &shapes);
  AddLstm("decoder.decoder", e, h_dec, &shapes);
  AddLinear("decoder.hidden2pos", h_dec, 2, &shapes);
  int context_in = h_enc;
  if (config.pooling()) {
    AddLinear("pool_net.spatial_embedding", 2, e, &shapes);
    AddLinear("pool_net.mlp_pre_pool.0", e + h_enc, 512, &shapes);
    AddLinear("pool_net.mlp_pre_pool.2", 512, config.bottleneck_dim, &shapes);
    context_in += config.bottleneck_dim;
  }
  if (config.context_mlp()) {
    AddLinear("mlp_decoder_context.0", context_in, config.mlp_dim, &shapes);
    AddLinear("mlp_decoder_context.2", config.mlp_dim, h_dec - config.noise_dim,
              &shapes);
  }
  return shapes;
}

std::map<std::string, std::vector<int>> DiscriminatorShapes(
    const SganConfig& config) {
  std::map<std::string, std::vector<int>> shapes;
  const int e = config.embedding_dim;
  const int h = config.encoder_h_dim_d;
  AddLinear("encoder.spatial_embedding", 2, e, &shapes);
  AddLstm("encoder.encoder", e, h, &shapes);
  AddLinear("real_classifier.0", h, config.mlp_dim, &shapes);
  AddLinear("real_classifier.2", config.mlp_dim, 1, &shapes);
  if (config.d_type == "global") {
    AddLinear("pool_net.spatial_embedding", 2, e, &shapes);
    AddLinear("pool_net.mlp_pre_pool.0", e + h, 512, &shapes);
    AddLinear("pool_net.mlp_pre_pool.2", 512, h, &shapes);
  }
  return shapes;
}

void CheckTensors(const TensorMap& tensors,
                  const std::map<std::string, std::vector<int>>& shapes,
                  const std::string& source, const std::string& section) {
  for (const auto& [name, shape] : shapes) {
    const auto it = tensors.find(name);
    if (it == tensors.end()) {
      throw InputError(source + ": " + section + ": missing tensor '" + name +
                       "' (shape " + ShapeString(shape) + ")");
    }
    if (it->second.shape != shape) {
      throw InputError(source + ": " + section + ": tensor '" + name +
                       "' has shape " + ShapeString(it->second.shape) +
                       ", expected " + ShapeString(shape) +
                       " for the architecture in 'args'");
    }
  }
  for (const auto& [name, tensor] : tensors) {
    if (shapes.count(name) == 0) {
      throw InputError(source + ": " + section + ": unexpected tensor '" +
                       name + "' for the architecture in 'args'");
    }
  }
}

SganModelFile LoadSganModelFile(const std::string& path) {
  return ReadSganModelFile(LoadJsonFile(path), path);
}

SganModelFile ReadSganModelFile(const JsonValue& root,
                                const std::string& path) {
  ObjectReader reader(root, path, "");
  SganModelFile model;
  const std::string format = reader.GetString("format", kFormat);
  if (format != kFormat) {
    reader.Fail("format",
                "unknown format '" + format + "' (expected '" + kFormat + "')");
  }
  model.source_sha256 = reader.GetString("source_sha256", "");
  model.config = ReadConfig(reader.Get("args"), path);
  model.generator = ReadTensors(reader.Get("tensors"), path, "tensors");
  CheckTensors(model.generator, GeneratorShapes(model.config), path, "tensors");
  if (const JsonValue* d = reader.Find("d_tensors")) {
    model.discriminator = ReadTensors(*d, path, "d_tensors");
    CheckTensors(model.discriminator, DiscriminatorShapes(model.config), path,
                 "d_tensors");
  }
  if (const JsonValue* training = reader.Find("training")) {
    model.training = ReadTraining(*training, path, model.config);
  }
  return model;
}

void SaveSganModelFile(const SganModelFile& model, const std::string& path) {
  std::string out;
  out.reserve(1 << 20);
  out += "{\"format\": \"";
  out += kFormat;
  out += "\",\n";
  if (!model.source_sha256.empty()) {
    out += "\"source_sha256\": ";
    AppendJsonString(model.source_sha256, &out);
    out += ",\n";
  }
  out += "\"args\": ";
  AppendConfig(model.config, &out);
  out += ",\n\"tensors\": ";
  AppendTensors(model.generator, "", &out);
  if (!model.discriminator.empty()) {
    out += ",\n\"d_tensors\": ";
    AppendTensors(model.discriminator, "", &out);
  }
  if (model.training.has_value()) {
    const SganTrainingState& t = *model.training;
    out += ",\n\"training\": {\n  \"scene\": ";
    AppendJsonString(t.scene, &out);
    out += ",\n  \"seed\": \"" + std::to_string(t.seed) + "\"";
    out += ",\n  \"iteration\": " + std::to_string(t.iteration);
    out += ",\n  \"epoch\": " + std::to_string(t.epoch);
    out += ",\n  \"batch_cursor\": " + std::to_string(t.batch_cursor);
    out += ",\n  \"num_iterations\": " + std::to_string(t.num_iterations);
    out += ",\n  \"best_iteration\": " + std::to_string(t.best_iteration);
    out += ",\n  \"best_val_ade\": ";
    AppendNumber(t.best_val_ade, &out);
    out += ",\n  \"history\": [";
    for (size_t i = 0; i < t.history.size(); ++i) {
      out += i == 0 ? "\n    [" : ",\n    [";
      for (int j = 0; j < 6; ++j) {
        if (j > 0) out += ", ";
        AppendNumber(t.history[i][j], &out);
      }
      out += "]";
    }
    out += "],\n  \"g_tensors\": ";
    AppendTensors(t.generator, "  ", &out);
    out += ",\n  \"d_tensors\": ";
    AppendTensors(t.discriminator, "  ", &out);
    out += ",\n  \"g_adam\": ";
    AppendAdam(t.g_adam, &out);
    out += ",\n  \"d_adam\": ";
    AppendAdam(t.d_adam, &out);
    out += "\n}";
  }
  out += "\n}\n";
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) throw InputError(temporary + ": cannot open for writing");
    file.write(out.data(), static_cast<std::streamsize>(out.size()));
    if (!file) throw InputError(temporary + ": write failed");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    throw InputError(path + ": cannot move " + temporary +
                     " into place: " + error.message());
  }
}

SganModelFile ExportSganGenerator(const std::string& in_path,
                                  const std::string& out_path) {
  std::error_code error;
  if (std::filesystem::equivalent(in_path, out_path, error)) {
    throw InputError(out_path +
                     ": is the model file being exported; choose another");
  }
  SganModelFile model = LoadSganModelFile(in_path);
  SganModelFile generator_only;
  generator_only.config = model.config;
  generator_only.source_sha256 = model.source_sha256;
  generator_only.generator = model.generator;
  SaveSganModelFile(generator_only, out_path);
  return model;
}

}  // namespace mpteb
