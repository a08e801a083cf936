#ifndef MPTEB_FRAMEWORK_VERTEX_H_
#define MPTEB_FRAMEWORK_VERTEX_H_

#include <array>
#include <limits>
#include <vector>

#include "ceres/manifold.h"

namespace mpteb {

// A manifold whose PlusJacobian is the identity at every point (tangent and
// ambient sizes equal): a pose whose angle Plus wraps, a time difference
// kept above a bound.  The sparse_lm solver then uses an edge's ambient
// Jacobians as they are, without evaluating PlusJacobian per vertex at
// every linearisation.  Derived classes give AmbientSize() == TangentSize()
// and Plus / Minus (and MinusJacobian).
class IdentityPlusJacobianManifold : public ceres::Manifold {
 public:
  // The identity, row-major.
  bool PlusJacobian(const double* x, double* jacobian) const final;
};

// An optimisation variable: one parameter block of fixed size.  Vertices are
// heap-allocated by the Graph and never move, so the block's address is
// stable and Ceres can keep it across solves.  A vertex may carry a manifold
// (shared by all vertices of its type), per-coordinate bounds and a fixed flag.
class VertexBase {
 public:
  explicit VertexBase(int dimension);
  virtual ~VertexBase() = default;
  VertexBase(const VertexBase&) = delete;
  VertexBase& operator=(const VertexBase&) = delete;

  // Short snake_case name of the vertex type ("pose", "time_diff", "human"),
  // used by the edge registry to describe what an edge connects.
  virtual const char* TypeName() const = 0;

  int Dimension() const { return dimension_; }
  virtual double* data() = 0;
  virtual const double* data() const = 0;

  // The parameter block's manifold, or nullptr for plain Euclidean space.
  // Owned by the vertex type and alive for the whole program; ceres::Problem
  // is told not to take ownership.
  virtual ceres::Manifold* manifold() const { return nullptr; }

  // The vertex's index in its Graph's vertices(), kept by the Graph; -1
  // until inserted.
  int id() const { return id_; }
  void set_id(int id) { id_ = id; }
  // The graph that owns the vertex (set on insertion), so that a graph can
  // tell its own vertices in O(1) when edges are added.
  const void* owner() const { return owner_; }
  void set_owner(const void* owner) { owner_ = owner; }

  // A fixed vertex is held constant by the solver.
  bool fixed() const { return fixed_; }
  void set_fixed(bool fixed) { fixed_ = fixed; }

  // Bounds on coordinate `index` of the block; +-infinity when unset.
  void SetLowerBound(int index, double value);
  void SetUpperBound(int index, double value);
  double lower_bound(int index) const;
  double upper_bound(int index) const;
  bool HasBounds() const { return !lower_.empty() || !upper_.empty(); }

 private:
  int dimension_;
  int id_ = -1;
  const void* owner_ = nullptr;
  bool fixed_ = false;
  // Empty until a bound is set, so unbounded vertices cost nothing.
  std::vector<double> lower_;
  std::vector<double> upper_;
};

// A vertex with a block of kDim doubles stored inline.
template <int kDim>
class Vertex : public VertexBase {
 public:
  static constexpr int kDimension = kDim;

  Vertex() : VertexBase(kDim) { estimate_.fill(0.0); }

  double* data() override { return estimate_.data(); }
  const double* data() const override { return estimate_.data(); }

  const std::array<double, kDim>& estimate() const { return estimate_; }
  void set_estimate(const std::array<double, kDim>& estimate) {
    estimate_ = estimate;
  }

 protected:
  std::array<double, kDim> estimate_;
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_VERTEX_H_
