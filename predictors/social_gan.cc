#include "predictors/social_gan.h"

#include <dlfcn.h>

#include <cmath>
#include <filesystem>
#include <mutex>

#include "framework/input_error.h"
#include "glog/logging.h"
#include "predictors/social_gan_predictor.h"

namespace mpteb {
namespace sgan {
namespace {

torch::Tensor Linear(const torch::Tensor& x, const torch::Tensor& weight,
                     const torch::Tensor& bias) {
  return torch::addmm(bias, x, weight.t());
}

// sgan's make_mlp without batch norm or dropout: ReLU after every Linear,
// the last one included.
torch::Tensor Mlp2(const Params& params, const std::string& prefix,
                   const torch::Tensor& x) {
  torch::Tensor y = torch::relu(Linear(x, params.at(prefix + ".0.weight"),
                                       params.at(prefix + ".0.bias")));
  return torch::relu(Linear(y, params.at(prefix + ".2.weight"),
                            params.at(prefix + ".2.bias")));
}

// One step of PyTorch's LSTM: gates = x W_ih^T + b_ih + h W_hh^T + b_hh,
// split in PyTorch's order i, f, g, o.
void LstmStep(const torch::Tensor& input_gates, const torch::Tensor& w_hh,
              const torch::Tensor& b_hh, torch::Tensor* h, torch::Tensor* c) {
  const torch::Tensor gates = input_gates + Linear(*h, w_hh, b_hh);
  const auto chunks = gates.chunk(4, 1);
  const torch::Tensor i = torch::sigmoid(chunks[0]);
  const torch::Tensor f = torch::sigmoid(chunks[1]);
  const torch::Tensor g = torch::tanh(chunks[2]);
  const torch::Tensor o = torch::sigmoid(chunks[3]);
  *c = f * *c + i * g;
  *h = o * torch::tanh(*c);
}

torch::Tensor FromVector(const std::vector<float>& values,
                         std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(values.data()), shape,
                          torch::kFloat32)
      .clone();
}

// Rows 2H..3H (the g gate) of a [4H, ...] matrix or [4H] vector times 2, for
// tanh(x) = 2 sigmoid(2x) - 1.
torch::Tensor ScaleGateG(const torch::Tensor& t) {
  torch::Tensor out = t.clone();
  const int64_t h = t.size(0) / 4;
  out.narrow(0, 2 * h, h).mul_(2.0);
  return out;
}

// One LSTM step from precomputed gates with the g rows scaled by two.
void FastLstmStep(const torch::Tensor& gates, torch::Tensor* h,
                  torch::Tensor* c, bool zero_cell) {
  const torch::Tensor s = torch::sigmoid(gates);
  const auto chunks = s.chunk(4, 1);
  // g = 2 sigmoid(2x) - 1
  const torch::Tensor g = chunks[2] * 2.0 - 1.0;
  if (zero_cell) {
    *c = chunks[0] * g;
  } else {
    *c = torch::addcmul(chunks[0] * g, chunks[1], *c);
  }
  *h = chunks[3] * torch::tanh(*c);
}

}  // namespace

Params ToTorch(const TensorMap& data, bool requires_grad) {
  Params params;
  for (const auto& [name, tensor] : data) {
    std::vector<int64_t> shape(tensor.shape.begin(), tensor.shape.end());
    torch::Tensor t = FromVector(tensor.values, shape);
    if (requires_grad) t.set_requires_grad(true);
    params.emplace(name, t);
  }
  return params;
}

TensorMap FromTorch(const Params& params) {
  TensorMap data;
  for (const auto& [name, tensor] : params) {
    const torch::Tensor t = tensor.detach().contiguous().to(torch::kFloat32);
    TensorData out;
    for (int64_t d : t.sizes()) out.shape.push_back(static_cast<int>(d));
    const float* p = t.data_ptr<float>();
    out.values.assign(p, p + t.numel());
    data.emplace(name, std::move(out));
  }
  return data;
}

Params InitParams(const std::map<std::string, std::vector<int>>& shapes,
                  std::mt19937* rng) {
  // Every tensor of a Linear layer is named "<layer>.weight" or
  // "<layer>.bias"; LSTM tensors end in "_l0".
  std::map<std::string, int> fan_in;
  for (const auto& [name, shape] : shapes) {
    if (name.size() > 7 && name.compare(name.size() - 7, 7, ".weight") == 0) {
      fan_in[name.substr(0, name.size() - 7)] = shape[1];
    }
  }
  TensorMap data;
  for (const auto& [name, shape] : shapes) {
    TensorData tensor;
    tensor.shape = shape;
    tensor.values.resize(static_cast<size_t>(tensor.size()));
    const bool lstm = name.find("_l0") != std::string::npos;
    if (lstm) {
      // PyTorch LSTM: every tensor U(-1/sqrt(hidden), 1/sqrt(hidden)).
      const int hidden = shape[0] / 4;
      const float bound = 1.0f / std::sqrt(static_cast<float>(hidden));
      std::uniform_real_distribution<float> u(-bound, bound);
      for (float& v : tensor.values) v = u(*rng);
    } else if (name.compare(name.size() - 7, 7, ".weight") == 0) {
      // sgan's init_weights: kaiming_normal_ (fan_in, gain sqrt(2)).
      const float stddev = std::sqrt(2.0f / static_cast<float>(shape[1]));
      std::normal_distribution<float> n(0.0f, stddev);
      for (float& v : tensor.values) v = n(*rng);
    } else {
      // nn.Linear's default bias: U(-1/sqrt(fan_in), 1/sqrt(fan_in)).
      const std::string layer = name.substr(0, name.size() - 5);
      const float bound =
          1.0f / std::sqrt(static_cast<float>(fan_in.at(layer)));
      std::uniform_real_distribution<float> u(-bound, bound);
      for (float& v : tensor.values) v = u(*rng);
    }
    data.emplace(name, std::move(tensor));
  }
  return ToTorch(data, true);
}

PoolGroups MakePoolGroups(const SeqStartEnd& seq_start_end) {
  std::map<int, std::vector<std::pair<int, int>>> by_size;
  for (const auto& [start, end] : seq_start_end) {
    CHECK_LT(start, end);
    by_size[end - start].emplace_back(start, end);
  }
  PoolGroups out;
  for (const auto& [n, windows] : by_size) {
    const int64_t m = static_cast<int64_t>(windows.size()) * n;
    torch::Tensor persons = torch::empty({m}, torch::kLong);
    torch::Tensor members = torch::empty({m, n}, torch::kLong);
    int64_t* p = persons.data_ptr<int64_t>();
    int64_t* q = members.data_ptr<int64_t>();
    for (const auto& [start, end] : windows) {
      for (int i = start; i < end; ++i) {
        *p++ = i;
        for (int j = start; j < end; ++j) *q++ = j;
      }
    }
    out.groups.push_back({persons, members});
  }
  out.identity = seq_start_end.size() == 1;
  return out;
}

namespace {

// Builds [T, B, 2] float tensors from tracks given per person as 2 x T
// matrices, and their sgan relative form.
template <typename Track>
void FillTracks(const std::vector<const Track*>& tracks, float* out) {
  const int b = static_cast<int>(tracks.size());
  const int t_len = static_cast<int>(Track::ColsAtCompileTime);
  for (int t = 0; t < t_len; ++t) {
    for (int p = 0; p < b; ++p) {
      out[(t * b + p) * 2 + 0] = static_cast<float>((*tracks[p])(0, t));
      out[(t * b + p) * 2 + 1] = static_cast<float>((*tracks[p])(1, t));
    }
  }
}

}  // namespace

Batch MakeBatch(const std::vector<const TrajectoryWindow*>& windows) {
  std::vector<const ObsTrack*> observed;
  std::vector<const PredTrack*> future;
  Batch batch;
  int start = 0;
  for (const TrajectoryWindow* window : windows) {
    for (int p = 0; p < window->size(); ++p) {
      observed.push_back(&window->observed[p]);
      future.push_back(&window->future[p]);
    }
    batch.seq_start_end.emplace_back(start, start + window->size());
    start += window->size();
  }
  const int b = start;
  batch.obs = torch::empty({kObsLen, b, 2}, torch::kFloat32);
  batch.obs_rel = torch::zeros({kObsLen, b, 2}, torch::kFloat32);
  batch.pred = torch::empty({kPredLen, b, 2}, torch::kFloat32);
  batch.pred_rel = torch::empty({kPredLen, b, 2}, torch::kFloat32);
  FillTracks(observed, batch.obs.data_ptr<float>());
  FillTracks(future, batch.pred.data_ptr<float>());
  // Relative displacements in double, then float, as sgan does in numpy.
  float* obs_rel = batch.obs_rel.data_ptr<float>();
  float* pred_rel = batch.pred_rel.data_ptr<float>();
  for (int p = 0; p < b; ++p) {
    for (int t = 1; t < kObsLen; ++t) {
      const Eigen::Vector2d d = observed[p]->col(t) - observed[p]->col(t - 1);
      obs_rel[(t * b + p) * 2 + 0] = static_cast<float>(d.x());
      obs_rel[(t * b + p) * 2 + 1] = static_cast<float>(d.y());
    }
    for (int t = 0; t < kPredLen; ++t) {
      const Eigen::Vector2d d =
          future[p]->col(t) - (t == 0 ? observed[p]->col(kObsLen - 1)
                                      : Eigen::Vector2d(future[p]->col(t - 1)));
      pred_rel[(t * b + p) * 2 + 0] = static_cast<float>(d.x());
      pred_rel[(t * b + p) * 2 + 1] = static_cast<float>(d.y());
    }
  }
  batch.groups = MakePoolGroups(batch.seq_start_end);
  return batch;
}

Batch MakeSceneBatch(const ObservedScene& scene) {
  std::vector<const ObsTrack*> observed;
  for (const ObsTrack& track : scene.tracks) observed.push_back(&track);
  const int b = scene.size();
  Batch batch;
  batch.obs = torch::empty({kObsLen, b, 2}, torch::kFloat32);
  batch.obs_rel = torch::zeros({kObsLen, b, 2}, torch::kFloat32);
  FillTracks(observed, batch.obs.data_ptr<float>());
  float* obs_rel = batch.obs_rel.data_ptr<float>();
  for (int p = 0; p < b; ++p) {
    for (int t = 1; t < kObsLen; ++t) {
      const Eigen::Vector2d d = observed[p]->col(t) - observed[p]->col(t - 1);
      obs_rel[(t * b + p) * 2 + 0] = static_cast<float>(d.x());
      obs_rel[(t * b + p) * 2 + 1] = static_cast<float>(d.y());
    }
  }
  batch.seq_start_end = {{0, b}};
  batch.groups = MakePoolGroups(batch.seq_start_end);
  return batch;
}

torch::Tensor SampleNoise(const SganConfig& config, int rows,
                          std::mt19937* rng) {
  torch::Tensor noise = torch::empty({rows, config.noise_dim}, torch::kFloat32);
  float* p = noise.data_ptr<float>();
  const int64_t n = noise.numel();
  if (config.noise_type == "uniform") {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int64_t i = 0; i < n; ++i) p[i] = u(*rng);
  } else {
    std::normal_distribution<float> g(0.0f, 1.0f);
    for (int64_t i = 0; i < n; ++i) p[i] = g(*rng);
  }
  return noise;
}

torch::Tensor PoolHidden(const Params& params, const std::string& prefix,
                         const torch::Tensor& hidden,
                         const torch::Tensor& end_pos,
                         const PoolGroups& groups) {
  // [emb(P_j - P_i); h_j] W1^T + b1 = (P_j - P_i) (W1a W_e)^T + h_j W1b^T
  //                                   + (W1a b_e + b1),
  // with W1 = [W1a | W1b]: the same first layer, computed per person.
  const torch::Tensor& w_e = params.at(prefix + ".spatial_embedding.weight");
  const torch::Tensor& b_e = params.at(prefix + ".spatial_embedding.bias");
  const torch::Tensor& w1 = params.at(prefix + ".mlp_pre_pool.0.weight");
  const torch::Tensor& b1 = params.at(prefix + ".mlp_pre_pool.0.bias");
  const torch::Tensor& w2 = params.at(prefix + ".mlp_pre_pool.2.weight");
  const torch::Tensor& b2 = params.at(prefix + ".mlp_pre_pool.2.bias");
  const int64_t e = w_e.size(0);
  const int64_t h = hidden.size(1);
  const torch::Tensor w1a = w1.narrow(1, 0, e);
  const torch::Tensor w1b = w1.narrow(1, e, h);
  const torch::Tensor pos_term = end_pos.mm(w1a.mm(w_e).t());  // [B, 512]
  const torch::Tensor bias = torch::mv(w1a, b_e) + b1;
  const torch::Tensor j_term = torch::addmm(bias, hidden, w1b.t()) + pos_term;
  std::vector<torch::Tensor> results;
  for (const PoolGroups::Group& group : groups.groups) {
    const int64_t m = group.members.size(0);
    const int64_t n = group.members.size(1);
    const torch::Tensor pre =
        j_term.index_select(0, group.members.reshape({-1})).view({m, n, -1}) -
        pos_term.index_select(0, group.persons).unsqueeze(1);
    const torch::Tensor out =
        torch::relu(torch::matmul(torch::relu(pre), w2.t()) + b2);
    results.push_back(std::get<0>(out.max(1)));
  }
  if (groups.identity) return results[0];
  const torch::Tensor pooled = torch::cat(results, 0);
  std::vector<torch::Tensor> index;
  for (const PoolGroups::Group& group : groups.groups) {
    index.push_back(group.persons);
  }
  // Rows back into person order.
  return torch::zeros({hidden.size(0), pooled.size(1)}, pooled.options())
      .index_copy(0, torch::cat(index, 0), pooled);
}

torch::Tensor Encode(const Params& params, const std::string& prefix,
                     const torch::Tensor& traj_rel) {
  const int64_t steps = traj_rel.size(0);
  const int64_t b = traj_rel.size(1);
  const torch::Tensor& w_ih = params.at(prefix + ".encoder.weight_ih_l0");
  const torch::Tensor& w_hh = params.at(prefix + ".encoder.weight_hh_l0");
  const torch::Tensor& b_ih = params.at(prefix + ".encoder.bias_ih_l0");
  const torch::Tensor& b_hh = params.at(prefix + ".encoder.bias_hh_l0");
  const int64_t hidden = w_hh.size(1);
  const torch::Tensor embedding =
      Linear(traj_rel.reshape({-1, 2}),
             params.at(prefix + ".spatial_embedding.weight"),
             params.at(prefix + ".spatial_embedding.bias"));
  const torch::Tensor input_gates =
      Linear(embedding, w_ih, b_ih).view({steps, b, 4 * hidden});
  torch::Tensor h = torch::zeros({b, hidden}, traj_rel.options());
  torch::Tensor c = torch::zeros({b, hidden}, traj_rel.options());
  // unbind, not input_gates[t]: one backward node for all steps instead of
  // one full-size zero tensor per step (same gradients).
  const std::vector<torch::Tensor> step_gates = input_gates.unbind(0);
  for (int64_t t = 0; t < steps; ++t) {
    LstmStep(step_gates[t], w_hh, b_hh, &h, &c);
  }
  return h;
}

torch::Tensor NoisePerPerson(const SganConfig& config,
                             const SeqStartEnd& seq_start_end, int num_persons,
                             int samples, const torch::Tensor& noise) {
  if (config.noise_mix_type != "global") {
    CHECK_EQ(noise.size(0), static_cast<int64_t>(samples) * num_persons);
    return noise;
  }
  const int windows = static_cast<int>(seq_start_end.size());
  CHECK_EQ(noise.size(0), static_cast<int64_t>(samples) * windows);
  torch::Tensor index =
      torch::empty({static_cast<int64_t>(samples) * num_persons}, torch::kLong);
  int64_t* p = index.data_ptr<int64_t>();
  for (int k = 0; k < samples; ++k) {
    for (int w = 0; w < windows; ++w) {
      for (int i = seq_start_end[w].first; i < seq_start_end[w].second; ++i) {
        *p++ = static_cast<int64_t>(k) * windows + w;
      }
    }
  }
  return noise.index_select(0, index);
}

torch::Tensor GeneratorContext(const SganConfig& config, const Params& params,
                               const Batch& batch) {
  const torch::Tensor encoder_h = Encode(params, "encoder", batch.obs_rel);
  torch::Tensor context = encoder_h;
  if (config.pooling()) {
    const torch::Tensor pool = PoolHidden(params, "pool_net", encoder_h,
                                          batch.obs[kObsLen - 1], batch.groups);
    context = torch::cat({encoder_h, pool}, 1);
  }
  if (config.context_mlp())
    context = Mlp2(params, "mlp_decoder_context", context);
  return context;
}

torch::Tensor DecodeFrom(const Params& params, torch::Tensor h,
                         torch::Tensor rel) {
  const torch::Tensor& w_ih = params.at("decoder.decoder.weight_ih_l0");
  const torch::Tensor& w_hh = params.at("decoder.decoder.weight_hh_l0");
  const torch::Tensor& b_ih = params.at("decoder.decoder.bias_ih_l0");
  const torch::Tensor& b_hh = params.at("decoder.decoder.bias_hh_l0");
  const torch::Tensor& w_emb = params.at("decoder.spatial_embedding.weight");
  const torch::Tensor& b_emb = params.at("decoder.spatial_embedding.bias");
  const torch::Tensor& w_pos = params.at("decoder.hidden2pos.weight");
  const torch::Tensor& b_pos = params.at("decoder.hidden2pos.bias");
  torch::Tensor c = torch::zeros_like(h);
  std::vector<torch::Tensor> out;
  for (int t = 0; t < kPredLen; ++t) {
    const torch::Tensor input = Linear(rel, w_emb, b_emb);
    LstmStep(Linear(input, w_ih, b_ih), w_hh, b_hh, &h, &c);
    rel = Linear(h, w_pos, b_pos);
    out.push_back(rel);
  }
  return torch::stack(out, 0);
}

torch::Tensor DecoderInitialHidden(const SganConfig& config,
                                   const torch::Tensor& context,
                                   const torch::Tensor& noise_rows) {
  if (config.noise_dim <= 0) return context;
  return torch::cat({context, noise_rows}, 1);
}

torch::Tensor GeneratorForwardSamples(const SganConfig& config,
                                      const Params& params, const Batch& batch,
                                      int samples, const torch::Tensor& noise) {
  const int b = batch.num_persons();
  // The deterministic part is the same for every sample: repeat it.
  const torch::Tensor context =
      GeneratorContext(config, params, batch).repeat({samples, 1});
  const torch::Tensor noise_rows =
      config.noise_dim > 0
          ? NoisePerPerson(config, batch.seq_start_end, b, samples, noise)
          : torch::Tensor();
  return DecodeFrom(params, DecoderInitialHidden(config, context, noise_rows),
                    batch.obs_rel[kObsLen - 1].repeat({samples, 1}));
}

torch::Tensor GeneratorForward(const SganConfig& config, const Params& params,
                               const Batch& batch, const torch::Tensor& noise) {
  return GeneratorForwardSamples(config, params, batch, 1, noise);
}

torch::Tensor DiscriminatorScores(const SganConfig& config,
                                  const Params& params,
                                  const torch::Tensor& traj,
                                  const torch::Tensor& traj_rel,
                                  const PoolGroups& groups) {
  const torch::Tensor final_h = Encode(params, "encoder", traj_rel);
  torch::Tensor input = final_h;
  if (config.d_type == "global") {
    // sgan pools with the start positions here, not the end positions.
    input = PoolHidden(params, "pool_net", final_h, traj[0], groups);
  }
  return Mlp2(params, "real_classifier", input);
}

torch::Tensor RelativeToAbsolute(const torch::Tensor& rel,
                                 const torch::Tensor& start_pos) {
  return torch::cumsum(rel, 0) + start_pos.unsqueeze(0);
}

FastGenerator::FastGenerator(const SganConfig& config, const Params& params)
    : config_(config) {
  torch::NoGradGuard no_grad;
  // Folded in double precision, then stored as float.
  auto p = [&](const std::string& name) {
    return params.at(name).detach().to(torch::kFloat64);
  };
  auto f = [](const torch::Tensor& t) {
    return t.to(torch::kFloat32).contiguous();
  };
  {
    const torch::Tensor w_ih = p("encoder.encoder.weight_ih_l0");
    const torch::Tensor in =
        w_ih.mm(p("encoder.spatial_embedding.weight"));  // [4H, 2]
    const torch::Tensor bias =
        torch::mv(w_ih, p("encoder.spatial_embedding.bias")) +
        p("encoder.encoder.bias_ih_l0") + p("encoder.encoder.bias_hh_l0");
    enc_in_t_ = f(ScaleGateG(in).t());
    enc_bias_ = f(ScaleGateG(bias));
    enc_hh_t_ = f(ScaleGateG(p("encoder.encoder.weight_hh_l0")).t());
  }
  if (config_.pooling()) {
    const torch::Tensor w_e = p("pool_net.spatial_embedding.weight");
    const torch::Tensor w1 = p("pool_net.mlp_pre_pool.0.weight");
    const int64_t e = w_e.size(0);
    const int64_t h = config_.encoder_h_dim_g;
    const torch::Tensor w1a = w1.narrow(1, 0, e);
    pool_pos_t_ = f(w1a.mm(w_e).t());
    pool_h_t_ = f(w1.narrow(1, e, h).t());
    pool_bias_ = f(torch::mv(w1a, p("pool_net.spatial_embedding.bias")) +
                   p("pool_net.mlp_pre_pool.0.bias"));
    pool_w2_t_ = f(p("pool_net.mlp_pre_pool.2.weight").t());
    pool_b2_ = f(p("pool_net.mlp_pre_pool.2.bias"));
  }
  if (config_.context_mlp()) {
    ctx_w1_t_ = f(p("mlp_decoder_context.0.weight").t());
    ctx_b1_ = f(p("mlp_decoder_context.0.bias"));
    ctx_w2_t_ = f(p("mlp_decoder_context.2.weight").t());
    ctx_b2_ = f(p("mlp_decoder_context.2.bias"));
  }
  {
    const torch::Tensor w_ih = p("decoder.decoder.weight_ih_l0");
    const torch::Tensor w_hh = p("decoder.decoder.weight_hh_l0");
    const torch::Tensor w_pos = p("decoder.hidden2pos.weight");  // [2, H]
    const torch::Tensor b_pos = p("decoder.hidden2pos.bias");
    const torch::Tensor in = w_ih.mm(p("decoder.spatial_embedding.weight"));
    const torch::Tensor bias0 =
        torch::mv(w_ih, p("decoder.spatial_embedding.bias")) +
        p("decoder.decoder.bias_ih_l0") + p("decoder.decoder.bias_hh_l0");
    // Later steps: the input is hidden2pos(h) of the previous step, whose h
    // is also the recurrent state, so input and recurrence fold into one
    // matrix.
    const torch::Tensor loop = w_hh + in.mm(w_pos);
    const torch::Tensor bias = bias0 + torch::mv(in, b_pos);
    dec_in_t_ = f(ScaleGateG(in).t());
    dec_bias0_ = f(ScaleGateG(bias0));
    dec_hh_t_ = f(ScaleGateG(w_hh).t());
    dec_loop_t_ = f(ScaleGateG(loop).t());
    dec_bias_ = f(ScaleGateG(bias));
    pos_w_t_ = f(w_pos.t());
    pos_b_ = f(b_pos);
  }
}

torch::Tensor FastGenerator::RunLstmEncoder(
    const torch::Tensor& obs_rel) const {
  const int64_t steps = obs_rel.size(0);
  const int64_t b = obs_rel.size(1);
  const torch::Tensor input_gates =
      torch::addmm(enc_bias_, obs_rel.reshape({-1, 2}), enc_in_t_)
          .view({steps, b, -1});
  torch::Tensor h, c;
  FastLstmStep(input_gates[0], &h, &c, /*zero_cell=*/true);
  for (int64_t t = 1; t < steps; ++t) {
    FastLstmStep(torch::addmm(input_gates[t], h, enc_hh_t_), &h, &c, false);
  }
  return h;
}

torch::Tensor FastGenerator::Context(const Batch& batch) const {
  const torch::Tensor encoder_h = RunLstmEncoder(batch.obs_rel);
  torch::Tensor context = encoder_h;
  if (config_.pooling()) {
    const torch::Tensor pos_term = batch.obs[kObsLen - 1].mm(pool_pos_t_);
    const torch::Tensor j_term =
        torch::addmm(pool_bias_, encoder_h, pool_h_t_) + pos_term;
    std::vector<torch::Tensor> results;
    for (const PoolGroups::Group& group : batch.groups.groups) {
      const int64_t m = group.members.size(0);
      const int64_t n = group.members.size(1);
      torch::Tensor pre =
          j_term.index_select(0, group.members.reshape({-1})).view({m, n, -1});
      pre.sub_(pos_term.index_select(0, group.persons).unsqueeze(1));
      pre.relu_();
      torch::Tensor out =
          torch::addmm(pool_b2_, pre.view({m * n, -1}), pool_w2_t_);
      results.push_back(std::get<0>(out.view({m, n, -1}).max(1)).relu_());
    }
    torch::Tensor pool;
    if (batch.groups.identity) {
      pool = results[0];
    } else {
      std::vector<torch::Tensor> index;
      for (const PoolGroups::Group& group : batch.groups.groups) {
        index.push_back(group.persons);
      }
      pool = torch::zeros({encoder_h.size(0), pool_b2_.size(0)},
                          encoder_h.options())
                 .index_copy_(0, torch::cat(index, 0), torch::cat(results, 0));
    }
    context = torch::cat({encoder_h, pool}, 1);
  }
  if (config_.context_mlp()) {
    context = torch::addmm(ctx_b1_, context, ctx_w1_t_).relu_();
    context = torch::addmm(ctx_b2_, context, ctx_w2_t_).relu_();
  }
  return context;
}

torch::Tensor FastGenerator::Decode(const Batch& batch,
                                    const torch::Tensor& context, int samples,
                                    const torch::Tensor& noise) const {
  const int b = batch.num_persons();
  torch::Tensor h = samples == 1 ? context : context.repeat({samples, 1});
  if (config_.noise_dim > 0) {
    h = torch::cat(
        {h, NoisePerPerson(config_, batch.seq_start_end, b, samples, noise)},
        1);
  }
  const int64_t rows = h.size(0);
  const int64_t hidden = h.size(1);
  const torch::Tensor last_rel = batch.obs_rel[kObsLen - 1];
  torch::Tensor first_input = torch::addmm(dec_bias0_, last_rel, dec_in_t_);
  if (samples > 1) first_input = first_input.repeat({samples, 1});
  // All hidden states, written in place, then hidden2pos once.
  torch::Tensor states = torch::empty({kPredLen, rows, hidden}, h.options());
  torch::Tensor c;
  FastLstmStep(torch::addmm(first_input, h, dec_hh_t_), &h, &c,
               /*zero_cell=*/true);
  states[0].copy_(h);
  for (int t = 1; t < kPredLen; ++t) {
    FastLstmStep(torch::addmm(dec_bias_, h, dec_loop_t_), &h, &c, false);
    states[t].copy_(h);
  }
  return torch::addmm(pos_b_, states.view({-1, hidden}), pos_w_t_)
      .view({kPredLen, rows, 2});
}

namespace {

// True when LockBlasIfUnsafe must take a real lock.
bool BlasNeedsLock() {
  static const bool needs = [] {
    // The symbol is OpenBLAS's own; found in whichever libopenblas the
    // process loaded through libblas.so.3.
    using GetParallel = int (*)();
    const auto get_parallel = reinterpret_cast<GetParallel>(
        dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
    return get_parallel != nullptr && get_parallel() == 0;
  }();
  return needs;
}

}  // namespace

std::unique_lock<std::mutex> LockBlasIfUnsafe() {
  static std::mutex mutex;
  if (!BlasNeedsLock()) return std::unique_lock<std::mutex>();
  return std::unique_lock<std::mutex>(mutex);
}

}  // namespace sgan

class SocialGanPredictor::Impl {
 public:
  Impl(const SganModelFile& model, std::string name)
      : config(model.config),
        name(std::move(name)),
        params(sgan::ToTorch(model.generator, false)),
        fast(model.config, params) {}

  SganConfig config;
  std::string name;
  sgan::Params params;
  sgan::FastGenerator fast;
};

namespace {

std::string ModelName(const std::string& path) {
  std::string stem = std::filesystem::path(path).filename().string();
  const std::string suffix = ".json";
  if (stem.size() > suffix.size() &&
      stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
    stem.resize(stem.size() - suffix.size());
  }
  return stem;
}

void SetThreads(const SocialGanPredictor::Options& options) {
  if (options.torch_threads > 0) at::set_num_threads(options.torch_threads);
}

}  // namespace

SocialGanPredictor::SocialGanPredictor(const std::string& model_path)
    : SocialGanPredictor(model_path, Options()) {}

SocialGanPredictor::SocialGanPredictor(const std::string& model_path,
                                       const Options& options)
    : SocialGanPredictor(LoadSganModelFile(model_path), ModelName(model_path),
                         options) {}

SocialGanPredictor::SocialGanPredictor(const SganModelFile& model,
                                       const std::string& name,
                                       const Options& options) {
  CheckTensors(model.generator, GeneratorShapes(model.config), name, "tensors");
  // FastGenerator folds the weights with BLAS products (mm, mv): under the
  // lock like every other torch computation of the predictor, so that a
  // predictor built while another one predicts (a new episode beside a
  // running one) does not run serial OpenBLAS in two threads at once.
  const std::unique_lock<std::mutex> blas = sgan::LockBlasIfUnsafe();
  SetThreads(options);
  impl_ = std::make_unique<Impl>(model, name);
}

SocialGanPredictor::~SocialGanPredictor() = default;

std::string SocialGanPredictor::Name() const { return impl_->name; }

const SganConfig& SocialGanPredictor::config() const { return impl_->config; }

SceneFutures SocialGanPredictor::PredictScene(const ObservedScene& scene,
                                              int num_samples,
                                              uint64_t seed) const {
  CHECK_GE(num_samples, 1);
  SceneFutures futures(scene.size());
  if (scene.size() == 0) return futures;
  const std::unique_lock<std::mutex> blas = sgan::LockBlasIfUnsafe();
  c10::InferenceMode inference;
  const sgan::Batch batch = sgan::MakeSceneBatch(scene);
  std::mt19937 rng(static_cast<uint32_t>(MixSeed(seed, 1)));
  const int noise_rows = impl_->config.noise_mix_type == "global"
                             ? num_samples
                             : num_samples * scene.size();
  torch::Tensor noise;
  if (impl_->config.noise_dim > 0) {
    noise = sgan::SampleNoise(impl_->config, noise_rows, &rng);
  }
  const torch::Tensor context = impl_->fast.Context(batch);
  const torch::Tensor rel =
      impl_->fast.Decode(batch, context, num_samples, noise);
  const torch::Tensor abs =
      sgan::RelativeToAbsolute(rel,
                               batch.obs[kObsLen - 1].repeat({num_samples, 1}))
          .contiguous();
  const float* p = abs.data_ptr<float>();
  const int b = scene.size();
  const int64_t rows = static_cast<int64_t>(num_samples) * b;
  for (int a = 0; a < b; ++a) {
    futures[a].resize(num_samples);
    for (int k = 0; k < num_samples; ++k) {
      PredTrack& track = futures[a][k];
      const int64_t row = static_cast<int64_t>(k) * b + a;
      for (int t = 0; t < kPredLen; ++t) {
        track(0, t) = p[(t * rows + row) * 2 + 0];
        track(1, t) = p[(t * rows + row) * 2 + 1];
      }
    }
  }
  return futures;
}

std::vector<float> SocialGanPredictor::ForwardWithNoise(
    const std::vector<float>& obs_traj, const std::vector<float>& obs_traj_rel,
    const std::vector<std::pair<int, int>>& seq_start_end,
    const std::vector<float>& noise, bool reference) const {
  CHECK(!seq_start_end.empty());
  const int b = seq_start_end.back().second;
  CHECK_EQ(static_cast<int>(obs_traj.size()), kObsLen * b * 2);
  CHECK_EQ(obs_traj_rel.size(), obs_traj.size());
  const std::unique_lock<std::mutex> blas = sgan::LockBlasIfUnsafe();
  c10::InferenceMode inference;
  sgan::Batch batch;
  batch.obs = sgan::FromVector(obs_traj, {kObsLen, b, 2});
  batch.obs_rel = sgan::FromVector(obs_traj_rel, {kObsLen, b, 2});
  batch.seq_start_end = seq_start_end;
  batch.groups = sgan::MakePoolGroups(seq_start_end);
  torch::Tensor z;
  if (impl_->config.noise_dim > 0) {
    const int64_t rows =
        static_cast<int64_t>(noise.size()) / impl_->config.noise_dim;
    CHECK_EQ(rows * impl_->config.noise_dim,
             static_cast<int64_t>(noise.size()));
    z = sgan::FromVector(noise, {rows, impl_->config.noise_dim});
  }
  torch::Tensor rel;
  if (reference) {
    rel = sgan::GeneratorForward(impl_->config, impl_->params, batch, z);
  } else {
    rel = impl_->fast.Decode(batch, impl_->fast.Context(batch), 1, z);
  }
  rel = rel.contiguous();
  const float* p = rel.data_ptr<float>();
  return std::vector<float>(p, p + rel.numel());
}

}  // namespace mpteb
