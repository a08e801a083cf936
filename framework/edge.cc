#include "framework/edge.h"

#include <algorithm>
#include <new>

#if !defined(__SANITIZE_ADDRESS__)
#include "oneapi/tbb/scalable_allocator.h"
#endif

namespace mpteb {

void* EdgeBase::operator new(size_t size) {
#if defined(__SANITIZE_ADDRESS__)
  return ::operator new(size);
#else
  void* pointer = scalable_malloc(size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
#endif
}

void EdgeBase::operator delete(void* pointer) noexcept {
#if defined(__SANITIZE_ADDRESS__)
  ::operator delete(pointer);
#else
  scalable_free(pointer);
#endif
}

ceres::LossFunction* RobustLoss::MakeLossFunction() const {
  switch (type) {
    case Type::kNone:
      return nullptr;
    case Type::kHuber:
      return new ceres::HuberLoss(scale);
    case Type::kCauchy:
      return new ceres::CauchyLoss(scale);
    case Type::kSoftLOne:
      return new ceres::SoftLOneLoss(scale);
  }
  return nullptr;
}

EdgeBase::EdgeBase(std::vector<VertexBase*> vertices, int num_residuals)
    : owned_vertices_(std::move(vertices)),
      owned_weights_(std::max(num_residuals, 0), 1.0),
      vertices_(owned_vertices_.data()),
      num_vertices_(static_cast<int>(owned_vertices_.size())),
      weights_(owned_weights_.data()),
      num_residuals_(num_residuals) {
  CheckAndInitialise();
}

EdgeBase::EdgeBase(VertexBase* const* vertices, int num_vertices,
                   double* weights, int num_residuals)
    : vertices_(vertices),
      num_vertices_(num_vertices),
      weights_(weights),
      num_residuals_(num_residuals) {
  CheckAndInitialise();
}

void EdgeBase::CheckAndInitialise() {
  CHECK_GT(num_residuals_, 0);
  for (int i = 0; i < num_vertices_; ++i) CHECK(vertices_[i] != nullptr);
  std::fill(weights_, weights_ + num_residuals_, 1.0);
}

void EdgeBase::SetWeight(double weight) {
  CHECK(std::isfinite(weight) && weight >= 0.0) << "weight " << weight;
  std::fill(weights_, weights_ + num_residuals_, weight);
}

void EdgeBase::SetWeights(const std::vector<double>& weights) {
  AssignWeights(weights.data(), weights.size());
}

void EdgeBase::SetWeights(std::initializer_list<double> weights) {
  AssignWeights(weights.begin(), weights.size());
}

void EdgeBase::AssignWeights(const double* weights, size_t count) {
  CHECK_EQ(static_cast<int>(count), num_residuals_);
  for (size_t i = 0; i < count; ++i) {
    CHECK(std::isfinite(weights[i]) && weights[i] >= 0.0)
        << "weight " << weights[i];
    weights_[i] = weights[i];
  }
}

void EdgeBase::ScaleWeights(double factor) {
  CHECK(std::isfinite(factor) && factor >= 0.0) << "factor " << factor;
  for (int i = 0; i < num_residuals_; ++i) weights_[i] *= factor;
}

std::unique_ptr<ceres::CostFunction> EdgeBase::MakeCostFunction(
    double weight_scale) const {
  CHECK(std::isfinite(weight_scale) && weight_scale >= 0.0) << weight_scale;
  return MakeWeightedCostFunction(weights().ToVector(), weight_scale);
}

bool EdgeBase::EvaluateWeighted(const double* sqrt_weights,
                                double const* const* parameters,
                                double* residuals, double** jacobians) const {
  const std::unique_ptr<ceres::CostFunction> error = MakeErrorFunction();
  if (!error->Evaluate(parameters, residuals, jacobians)) return false;
  const std::vector<int32_t>& sizes = error->parameter_block_sizes();
  for (int i = 0; i < num_residuals_; ++i) {
    residuals[i] *= sqrt_weights[i];
    if (jacobians == nullptr) continue;
    for (size_t k = 0; k < sizes.size(); ++k) {
      if (jacobians[k] == nullptr) continue;
      for (int c = 0; c < sizes[k]; ++c) {
        jacobians[k][i * sizes[k] + c] *= sqrt_weights[i];
      }
    }
  }
  return true;
}

EdgeBase::Linearization EdgeBase::Linearize(const double* sqrt_weights,
                                            double const* const* parameters,
                                            double* residuals,
                                            double** jacobians) const {
  CHECK(jacobians != nullptr);
  return EvaluateWeighted(sqrt_weights, parameters, residuals, jacobians)
             ? Linearization::kEvaluated
             : Linearization::kFailed;
}

std::vector<double> EdgeBase::ComputeError() const {
  std::vector<double> error(num_residuals_);
  ComputeError(error.data());
  return error;
}

double EdgeBase::Cost() const {
  const std::vector<double> error = ComputeError();
  double squared = 0.0;
  for (int i = 0; i < num_residuals_; ++i) {
    squared += weights_[i] * error[i] * error[i];
  }
  std::unique_ptr<ceres::LossFunction> loss(loss_.MakeLossFunction());
  if (loss == nullptr) return 0.5 * squared;
  double rho[3];
  loss->Evaluate(squared, rho);
  return 0.5 * rho[0];
}

}  // namespace mpteb
