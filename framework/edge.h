#ifndef MPTEB_FRAMEWORK_EDGE_H_
#define MPTEB_FRAMEWORK_EDGE_H_

#include <array>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/cost_function.h"
#include "ceres/loss_function.h"
#include "framework/ceres_internal_adapter.h"
#include "framework/vertex.h"
#include "glog/logging.h"

namespace mpteb {

// A robust loss applied to an edge's weighted squared error.
struct RobustLoss {
  enum class Type { kNone, kHuber, kCauchy, kSoftLOne };
  Type type = Type::kNone;
  // The loss' scale a (Ceres' convention: quadratic below a^2).
  double scale = 1.0;

  // A new ceres::LossFunction (caller owns), or nullptr for kNone.
  ceres::LossFunction* MakeLossFunction() const;
};

// A read-only view of one of an edge's arrays (its vertices, its weights),
// which Edge<> keeps inline in the edge object: the planners build hundreds
// of edges per outer iteration, and one allocation per edge instead of
// three is measurable.
template <typename T>
class EdgeArrayView {
 public:
  EdgeArrayView(const T* data, int size) : data_(data), size_(size) {}
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  size_t size() const { return static_cast<size_t>(size_); }
  bool empty() const { return size_ == 0; }
  const T& operator[](size_t i) const { return data_[i]; }
  std::vector<T> ToVector() const { return std::vector<T>(begin(), end()); }

 private:
  const T* data_;
  int size_;
};

// A cost term of fixed arity.  Its error e (NumResiduals() values, physical
// units) is computed by a functor; the solver minimises
//   cost = 1/2 * rho( sum_i w_i * e_i^2 )
// with per-residual weights w_i >= 0 and an optional robust loss rho (Ceres'
// convention, hence the 1/2).  The weight is applied outside the functor, so
// the functor stays in physical units and can be tested on its own.
class EdgeBase {
 public:
  // For edges written directly on EdgeBase: the arrays are owned here.
  EdgeBase(std::vector<VertexBase*> vertices, int num_residuals);
  virtual ~EdgeBase() = default;
  EdgeBase(const EdgeBase&) = delete;
  EdgeBase& operator=(const EdgeBase&) = delete;

  // Edges come and go by the thousand per planning call (a planner
  // rebuilds its graph every outer iteration, ~500 edges each time), more
  // than glibc's per-thread cache holds, so most went through its slow
  // paths (~400 instructions per new/delete pair).  They are allocated by
  // TBB's scalable allocator instead, which keeps per-thread bins per size.
  // Sanitizer builds use the global operators, so that ASan sees edges.
  static void* operator new(size_t size);
  static void operator delete(void* pointer) noexcept;

  // Registry name ("velocity") and group ("kinematics"); cost reports and
  // ablation switches use them.
  virtual const char* Name() const = 0;
  virtual const char* Group() const = 0;

  int NumResiduals() const { return num_residuals_; }
  EdgeArrayView<VertexBase*> vertices() const {
    return {vertices_, num_vertices_};
  }
  VertexBase* vertex(int i) const {
    CHECK(i >= 0 && i < num_vertices_) << "vertex " << i;
    return vertices_[i];
  }
  // Block size of each vertex as the edge's functor sees it.
  virtual std::vector<int> ParameterBlockSizes() const = 0;

  // Same weight on every residual.
  void SetWeight(double weight);
  void SetWeights(const std::vector<double>& weights);
  // Same, without a temporary vector (the planners set weights on every
  // edge of every outer iteration).
  void SetWeights(std::initializer_list<double> weights);
  // Multiplies every weight (teb's weight_adapt_factor, ablation scales).
  void ScaleWeights(double factor);
  EdgeArrayView<double> weights() const { return {weights_, num_residuals_}; }

  void set_loss(const RobustLoss& loss) { loss_ = loss; }
  const RobustLoss& loss() const { return loss_; }

  // Cost function with the weights (times weight_scale) applied; the caller
  // owns it.
  std::unique_ptr<ceres::CostFunction> MakeCostFunction(
      double weight_scale = 1.0) const;
  // Cost function of the bare functor: residuals are the error e.
  virtual std::unique_ptr<ceres::CostFunction> MakeErrorFunction() const = 0;

  // Residuals sqrt_weights[i] * e_i at `parameters` and, when jacobians is
  // not null, their Jacobians (row-major, one per vertex; a null entry is
  // skipped), as MakeCostFunction's Evaluate, but without building a
  // ceres::CostFunction: SolveSparseLm calls it for every term of every
  // solve.  Edge<> evaluates its functor by autodiff in place; this default
  // goes through MakeErrorFunction().
  virtual bool EvaluateWeighted(const double* sqrt_weights,
                                double const* const* parameters,
                                double* residuals, double** jacobians) const;

  // What Linearize did.
  enum class Linearization {
    kFailed,        // the functor returned false
    kEvaluated,     // residuals and Jacobians written
    kZeroJacobian,  // residuals written, all exactly 0; Jacobians are 0 and
                    // were not written
  };
  // For the solver: EvaluateWeighted with Jacobians, except that an edge
  // whose functor declares itself a hinge (see Edge<>) first evaluates its
  // residuals alone and, when every one is exactly 0, skips the autodiff
  // pass: a hinge's Jacobian is 0 there, so the term adds nothing to J^T J
  // or the gradient and the solver skips it too.  Most hinge terms of a
  // band (limits not reached, obstacles beyond their inflation) are such.
  // jacobians must be non-null.  This default is EvaluateWeighted.
  virtual Linearization Linearize(const double* sqrt_weights,
                                  double const* const* parameters,
                                  double* residuals, double** jacobians) const;

  // True when the functor gives hand-written derivatives that
  // EvaluateWeighted takes instead of autodiff wherever they apply (see
  // Edge<>); the tests compare the two.
  virtual bool HasAnalyticJacobian() const { return false; }

  // e at the vertices' current values.
  virtual void ComputeError(double* error) const = 0;
  std::vector<double> ComputeError() const;
  // The edge's cost at the current values, as the solver sees it.
  double Cost() const;

 protected:
  // For Edge<>: `vertices` and `weights` (num_residuals values, set to 1
  // here) live in the derived object, constructed before this base.
  EdgeBase(VertexBase* const* vertices, int num_vertices, double* weights,
           int num_residuals);

  // The cost function with residual i scaled by sqrt(weights[i] * scale).
  virtual std::unique_ptr<ceres::CostFunction> MakeWeightedCostFunction(
      const std::vector<double>& weights, double scale) const = 0;

 private:
  // CHECKs count == NumResiduals() and every weight finite and >= 0.
  void AssignWeights(const double* weights, size_t count);
  void CheckAndInitialise();

  // Only for the std::vector constructor.
  std::vector<VertexBase*> owned_vertices_;
  std::vector<double> owned_weights_;
  VertexBase* const* vertices_;
  int num_vertices_;
  double* weights_;
  int num_residuals_;
  RobustLoss loss_;
};

namespace internal {

// Multiplies a functor's residuals by sqrt(w_i) after it ran, for any
// arity; on a borrowed functor and borrowed weights, for an evaluation in
// place (no copy of the functor, which may hold vectors).
template <typename Functor, int kNumResiduals>
class BorrowedWeightedFunctor {
 public:
  BorrowedWeightedFunctor(const Functor* functor, const double* sqrt_weights)
      : functor_(functor), sqrt_weights_(sqrt_weights) {}

  template <typename... Args>
  bool operator()(Args... args) const {
    if (!(*functor_)(args...)) return false;
    auto* residuals = std::get<sizeof...(Args) - 1>(std::make_tuple(args...));
    for (int i = 0; i < kNumResiduals; ++i) residuals[i] *= sqrt_weights_[i];
    return true;
  }

 private:
  const Functor* functor_;
  const double* sqrt_weights_;
};

// Functor::kHinge, false when the functor does not declare it.
template <typename Functor, typename = void>
struct IsHinge : std::false_type {};
template <typename Functor>
struct IsHinge<Functor, std::void_t<decltype(Functor::kHinge)>>
    : std::bool_constant<Functor::kHinge> {};

// Functor::kAnalyticJacobian, false when the functor does not declare it.
template <typename Functor, typename = void>
struct HasAnalyticJacobian : std::false_type {};
template <typename Functor>
struct HasAnalyticJacobian<Functor,
                           std::void_t<decltype(Functor::kAnalyticJacobian)>>
    : std::bool_constant<Functor::kAnalyticJacobian> {};

// The same owning its functor and weights, for a ceres::CostFunction that
// may outlive the edge.
template <typename Functor, int kNumResiduals>
class WeightedFunctor {
 public:
  WeightedFunctor(const Functor& functor,
                  const std::array<double, kNumResiduals>& sqrt_weights)
      : functor_(functor), sqrt_weights_(sqrt_weights) {}

  template <typename... Args>
  bool operator()(Args... args) const {
    return BorrowedWeightedFunctor<Functor, kNumResiduals>(
        &functor_, sqrt_weights_.data())(args...);
  }

 private:
  Functor functor_;
  std::array<double, kNumResiduals> sqrt_weights_;
};

}  // namespace internal

namespace internal {

// Edge<>'s inline arrays; a base class placed before EdgeBase, so that they
// exist when EdgeBase's constructor takes their addresses.
template <int kNumVertices, int kNumResiduals>
struct EdgeStorage {
  std::array<VertexBase*, kNumVertices> vertex_storage;
  std::array<double, kNumResiduals> weight_storage;
};

}  // namespace internal

// An edge whose error is Functor, a Ceres autodiff functor:
//   template <typename T>
//   bool operator()(const T* const block_0, ..., T* residuals) const;
// with one block per vertex type in VertexTypes (each with a kDimension).
// Concrete edges derive from this and add Name() and Group().
//
// A functor whose every residual is a hinge, written so that a residual is
// exactly 0 only on a branch that returns a constant 0 (teb's penalties in
// framework/penalties.h, optionally times a constant), declares
//   static constexpr bool kHinge = true;
// Then wherever all its residuals are 0 its autodiff Jacobian is 0 as well,
// and Linearize skips computing it.  A wrong declaration loses gradient
// silently: each declaring edge's test checks it (HingeSkipIsExact in
// tests/edge_test_kit.h), and the planners' tests compare bands
// solved with and without the skip (OptimizerOptions::skip_zero_hinges).
//
// A functor on the solver's hot path may also give its derivatives by hand:
//   static constexpr bool kAnalyticJacobian = true;
//   bool AnalyticJacobianApplies() const;  // else autodiff, e.g. for a mode
//                                          // the hand-written path lacks
//   bool Evaluate(double const* const* parameters, double* residuals,
//                 double** jacobians) const;
// giving the error and its Jacobians (row-major, one per vertex; a null
// entry is skipped) as autodiff of operator() gives them.  Then
// EvaluateWeighted with Jacobians calls it instead of autodiff (a band's
// velocity, acceleration and kinematics terms: a Jet pass over 7 or 11
// parameters costs several times the hand-written chain rule), and the
// residual-only pass (and the hinge skip's decision) still runs
// operator()<double>.  operator() stays the definition: the Ceres cost
// functions (MakeCostFunction, MakeErrorFunction) still differentiate it,
// and each such edge's test compares the two
// (AnalyticJacobianEqualsAutodiffAtRandomPoints in tests/edge_test_kit.h:
// exactly, for the band terms, so that no result changes).
template <typename Functor, int kNumResiduals, typename... VertexTypes>
class Edge
    : private internal::EdgeStorage<sizeof...(VertexTypes), kNumResiduals>,
      public EdgeBase {
  using Storage = internal::EdgeStorage<sizeof...(VertexTypes), kNumResiduals>;

 public:
  using FunctorType = Functor;
  static constexpr int kResiduals = kNumResiduals;

  Edge(const Functor& functor, VertexTypes*... vertices)
      : Storage{{static_cast<VertexBase*>(vertices)...}, {}},
        EdgeBase(Storage::vertex_storage.data(),
                 static_cast<int>(sizeof...(VertexTypes)),
                 Storage::weight_storage.data(), kNumResiduals),
        functor_(functor) {}

  std::vector<int> ParameterBlockSizes() const override {
    return {VertexTypes::kDimension...};
  }

  std::unique_ptr<ceres::CostFunction> MakeWeightedCostFunction(
      const std::vector<double>& weights, double scale) const override {
    using Weighted = internal::WeightedFunctor<Functor, kNumResiduals>;
    std::array<double, kNumResiduals> w;
    for (int i = 0; i < kNumResiduals; ++i) {
      w[i] = std::sqrt(weights[i] * scale);
    }
    return std::make_unique<ceres::AutoDiffCostFunction<
        Weighted, kNumResiduals, VertexTypes::kDimension...>>(
        new Weighted(functor_, w));
  }

  std::unique_ptr<ceres::CostFunction> MakeErrorFunction() const override {
    return std::make_unique<ceres::AutoDiffCostFunction<
        Functor, kNumResiduals, VertexTypes::kDimension...>>(
        new Functor(functor_));
  }

  // What ceres::AutoDiffCostFunction::Evaluate does, on the edge's own
  // functor.
  bool EvaluateWeighted(const double* sqrt_weights,
                        double const* const* parameters, double* residuals,
                        double** jacobians) const override {
    using Dims = ceres_adapter::ParameterDims<VertexTypes::kDimension...>;
    const internal::BorrowedWeightedFunctor<Functor, kNumResiduals> weighted(
        &functor_, sqrt_weights);
    if (jacobians == nullptr) {
      return ceres_adapter::Evaluate<Dims>(weighted, parameters, residuals);
    }
    if constexpr (internal::HasAnalyticJacobian<Functor>::value) {
      if (functor_.AnalyticJacobianApplies()) {
        if (!functor_.Evaluate(parameters, residuals, jacobians)) return false;
        // As BorrowedWeightedFunctor: row i times sqrt(w_i).
        constexpr int kDimensions[] = {VertexTypes::kDimension...};
        for (int i = 0; i < kNumResiduals; ++i) {
          residuals[i] *= sqrt_weights[i];
        }
        for (int k = 0; k < static_cast<int>(sizeof...(VertexTypes)); ++k) {
          double* jacobian = jacobians[k];
          if (jacobian == nullptr) continue;
          for (int i = 0; i < kNumResiduals; ++i) {
            for (int c = 0; c < kDimensions[k]; ++c) {
              jacobian[i * kDimensions[k] + c] *= sqrt_weights[i];
            }
          }
        }
        return true;
      }
    }
    return ceres_adapter::AutoDifferentiate<kNumResiduals, Dims>(
        weighted, parameters, residuals, jacobians);
  }

  bool HasAnalyticJacobian() const override {
    return internal::HasAnalyticJacobian<Functor>::value;
  }

  Linearization Linearize(const double* sqrt_weights,
                          double const* const* parameters, double* residuals,
                          double** jacobians) const override {
    if constexpr (internal::IsHinge<Functor>::value) {
      // Residuals alone first (EvaluateWeighted without Jacobians; also
      // with hand-written Jacobians, whose residuals are the Jet's, which
      // may differ from these in the last bit: the skip decides on these,
      // as it always has).
      if (!Edge::EvaluateWeighted(sqrt_weights, parameters, residuals,
                                  nullptr)) {
        return Linearization::kFailed;
      }
      bool all_zero = true;
      for (int i = 0; i < kNumResiduals; ++i) {
        all_zero = all_zero && residuals[i] == 0.0;
      }
      if (all_zero) return Linearization::kZeroJacobian;
    }
    return EvaluateWeighted(sqrt_weights, parameters, residuals, jacobians)
               ? Linearization::kEvaluated
               : Linearization::kFailed;
  }

  using EdgeBase::ComputeError;
  void ComputeError(double* error) const override {
    CallFunctor(error, std::index_sequence_for<VertexTypes...>());
  }

  const Functor& functor() const { return functor_; }
  Functor* mutable_functor() { return &functor_; }

 private:
  template <size_t... I>
  void CallFunctor(double* error, std::index_sequence<I...>) const {
    const bool ok = functor_(
        static_cast<const double*>(vertices()[I]->data())..., error);
    CHECK(ok) << Name() << ": functor returned false";
  }

  Functor functor_;
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_EDGE_H_
