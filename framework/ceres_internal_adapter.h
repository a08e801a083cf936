#ifndef MPTEB_FRAMEWORK_CERES_INTERNAL_ADAPTER_H_
#define MPTEB_FRAMEWORK_CERES_INTERNAL_ADAPTER_H_

// The one place mpteb calls Ceres' internal API (namespace ceres::internal,
// outside Ceres' stable interface): what ceres::AutoDiffCostFunction::
// Evaluate does, applied to a functor an edge owns, so that a solve needs no
// ceres::CostFunction per term (framework/edge.h).  Written against Ceres
// 2.1 (Debian 12's libceres-dev); a Ceres upgrade that moves these touches
// this file only.

#include "ceres/autodiff_cost_function.h"

namespace mpteb {
namespace ceres_adapter {

// The parameter block sizes of a functor, known at compile time.
template <int... kDimensions>
using ParameterDims = ceres::internal::StaticParameterDims<kDimensions...>;

// functor(parameters[0], ..., parameters[n - 1], residuals).
template <typename Dims, typename Functor>
bool Evaluate(const Functor& functor, double const* const* parameters,
              double* residuals) {
  return ceres::internal::VariadicEvaluate<Dims>(functor, parameters,
                                                 residuals);
}

// The residuals and, for every non-null jacobians[k], the row-major
// kNumResiduals x Dims[k] Jacobian, by forward-mode autodiff.
template <int kNumResiduals, typename Dims, typename Functor>
bool AutoDifferentiate(const Functor& functor, double const* const* parameters,
                       double* residuals, double** jacobians) {
  return ceres::internal::AutoDifferentiate<kNumResiduals, Dims>(
      functor, parameters, kNumResiduals, residuals, jacobians);
}

}  // namespace ceres_adapter
}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_CERES_INTERNAL_ADAPTER_H_
