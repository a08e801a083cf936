#ifndef MPTEB_FRAMEWORK_BAND_CHOLESKY_H_
#define MPTEB_FRAMEWORK_BAND_CHOLESKY_H_

// Dense symmetric band matrices: Cholesky solve and product, the linear
// algebra of SolveSparseLm (sparse_lm.h) when a graph's J^T J is banded.
//
// Storage: an n x n symmetric matrix of half-bandwidth w (entries (i, j)
// with |i - j| > w are 0) is n rows of w + 1 doubles, row i holding the
// lower triangle's columns i - w .. i, the diagonal last; slots before
// column 0 are ignored.  Half-bandwidths up to kMaxUnrolledBandwidth run
// kernels with the width fixed at compile time (unrolled loops); wider ones
// up to kMaxBandwidth the same arithmetic with run-time loop bounds, so
// every rounding is the same either way.

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace mpteb {

// Largest half-bandwidth SolveSparseLm factorises as a dense band (wider:
// a sparse LDL^T).
inline constexpr int kMaxBandwidth = 48;
// Largest half-bandwidth with compile-time kernels.  A TEB band's is 10
// (an acceleration edge spans pose, dT, pose, dT, pose).
inline constexpr int kMaxUnrolledBandwidth = 16;

// Factorises the band `a` (n rows, half-bandwidth w, 0 <= w <=
// kMaxBandwidth) in place as L L^T and solves L L^T x = rhs.  Returns false
// (x undefined, `a` partly overwritten) when the matrix is not positive
// definite or a pivot is not finite.
bool SolveBandCholesky(double* a, int n, int w, const double* rhs, double* x);

// y = A x for the symmetric band A stored as above.
void BandTimesVector(const double* a, int n, int w, const double* x, double* y);

namespace band_internal {

// Column j of a band's Cholesky factor L (rows j + 1 .. j + count), then its
// rank-1 update of the trailing band: a(j + i, j + k) -= L(j + i, j) L(j + k,
// j) for 0 < k <= i.  The band is stored by rows, row r holding columns r - w
// .. r, the diagonal last.  kW, kCount > 0: w and count known at compile time,
// so that the short loops unroll; the arithmetic, hence every rounding, is the
// same either way.
template <int kW, int kCount>
inline void EliminateBandColumn(double* a, int j, int runtime_w,
                                int runtime_count, double inverse) {
  const int w = kW > 0 ? kW : runtime_w;
  const int count = kCount > 0 ? kCount : runtime_count;
  const int width = w + 1;
  double column[kMaxBandwidth];
  for (int i = 1; i <= count; ++i) {
    double& l = a[static_cast<size_t>(j + i) * width + (w - i)];
    l *= inverse;
    column[i - 1] = l;
  }
  for (int i = 1; i <= count; ++i) {
    const double lij = column[i - 1];
    if (lij == 0.0) continue;
    double* row_i = a + static_cast<size_t>(j + i) * width + (w + 1 - i);
    for (int k = 0; k < i; ++k) row_i[k] -= lij * column[k];
  }
}

// L L^T of the band in place (right-looking, as LAPACK's dpbtf2: the
// updates are independent multiply-adds, not a chain of dependent dot
// products; the diagonal slot keeps 1 / L_jj), then L L^T x = rhs.  False
// when the band is not positive definite.  kW > 0: w == kW.
template <int kW>
inline bool SolveBandKernel(double* a, int n, int runtime_w, const double* rhs,
                            double* x) {
  const int w = kW > 0 ? kW : runtime_w;
  const int width = w + 1;
  for (int j = 0; j < n; ++j) {
    double* row_j = a + static_cast<size_t>(j) * width;
    const double d = row_j[w];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double inverse = 1.0 / std::sqrt(d);
    row_j[w] = inverse;
    const int count = std::min(n - 1 - j, w);
    if (kW > 0 && count == kW) {
      EliminateBandColumn<kW, kW>(a, j, w, count, inverse);
    } else {
      EliminateBandColumn<kW, 0>(a, j, w, count, inverse);
    }
  }
  for (int i = 0; i < n; ++i) {  // L y = rhs
    const double* row_i = a + static_cast<size_t>(i) * width;
    double sum = rhs[i];
    if (kW > 0 && i >= w) {
      for (int k = 0; k < w; ++k) sum -= row_i[k] * x[i - w + k];
    } else {
      for (int k = std::max(0, i - w); k < i; ++k)
        sum -= row_i[k - i + w] * x[k];
    }
    x[i] = sum * row_i[w];
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    const double* row_i = a + static_cast<size_t>(i) * width;
    x[i] *= row_i[w];
    const double xi = x[i];
    if (kW > 0 && i >= w) {
      for (int k = 0; k < w; ++k) x[i - w + k] -= row_i[k] * xi;
    } else {
      for (int k = std::max(0, i - w); k < i; ++k)
        x[k] -= row_i[k - i + w] * xi;
    }
  }
  return true;
}

// y = A x for the symmetric band A stored as in SolveBandKernel (row i: columns
// i - w .. i).  kW > 0: w == kW, for unrolled loops; same arithmetic.
template <int kW>
inline void BandTimesVectorKernel(const double* a, int n, int runtime_w,
                                  const double* x, double* y) {
  const int w = kW > 0 ? kW : runtime_w;
  std::fill(y, y + n, 0.0);
  for (int i = 0; i < n; ++i) {
    const double* row_i = a + static_cast<size_t>(i) * (w + 1);
    double yi = y[i];
    if (kW > 0 && i >= w) {
      for (int k = 0; k < w; ++k) {
        const double v = row_i[k];
        yi += v * x[i - w + k];
        y[i - w + k] += v * x[i];
      }
    } else {
      for (int j = std::max(0, i - w); j < i; ++j) {
        const double v = row_i[j - i + w];
        yi += v * x[j];
        y[j] += v * x[i];
      }
    }
    y[i] = yi + row_i[w] * x[i];
  }
}

}  // namespace band_internal
}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_BAND_CHOLESKY_H_
