#include "framework/vertex.h"

#include "glog/logging.h"

namespace mpteb {

bool IdentityPlusJacobianManifold::PlusJacobian(const double* /*x*/,
                                                double* jacobian) const {
  const int n = AmbientSize();
  CHECK_EQ(n, TangentSize());
  for (int i = 0; i < n * n; ++i) jacobian[i] = i % (n + 1) == 0 ? 1.0 : 0.0;
  return true;
}

VertexBase::VertexBase(int dimension) : dimension_(dimension) {
  CHECK_GT(dimension, 0);
}

void VertexBase::SetLowerBound(int index, double value) {
  CHECK_GE(index, 0);
  CHECK_LT(index, dimension_);
  if (lower_.empty()) {
    lower_.assign(dimension_, -std::numeric_limits<double>::infinity());
  }
  lower_[index] = value;
}

void VertexBase::SetUpperBound(int index, double value) {
  CHECK_GE(index, 0);
  CHECK_LT(index, dimension_);
  if (upper_.empty()) {
    upper_.assign(dimension_, std::numeric_limits<double>::infinity());
  }
  upper_[index] = value;
}

double VertexBase::lower_bound(int index) const {
  CHECK_GE(index, 0);
  CHECK_LT(index, dimension_);
  return lower_.empty() ? -std::numeric_limits<double>::infinity()
                        : lower_[index];
}

double VertexBase::upper_bound(int index) const {
  CHECK_GE(index, 0);
  CHECK_LT(index, dimension_);
  return upper_.empty() ? std::numeric_limits<double>::infinity()
                        : upper_[index];
}

}  // namespace mpteb
