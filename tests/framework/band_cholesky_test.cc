#include "framework/band_cholesky.h"

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "Eigen/Dense"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

// A random symmetric positive definite band matrix (diagonally dominant),
// as the dense matrix and in band storage.
struct Band {
  Eigen::MatrixXd dense;
  std::vector<double> rows;  // n rows of w + 1
};

Band RandomBand(int n, int w, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Band b;
  b.dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - w); j < i; ++j) {
      b.dense(i, j) = b.dense(j, i) = u(rng);
    }
  }
  for (int i = 0; i < n; ++i) b.dense(i, i) = 2.0 * w + 1.0 + u(rng);
  b.rows.assign(static_cast<size_t>(n) * (w + 1), 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - w); j <= i; ++j) {
      b.rows[static_cast<size_t>(i) * (w + 1) + (j - i + w)] = b.dense(i, j);
    }
  }
  return b;
}

TEST(BandCholesky, SolvesAndMultipliesAsTheDenseMatrix) {
  // Unrolled widths (1, 10, 16), run-time ones (17, 30), the diagonal
  // alone, and bands narrower than their width.
  for (int w : {0, 1, 3, 10, 16, 17, 30}) {
    for (int n : {1, 5, 40}) {
      const Band b = RandomBand(n, w, 7u * w + n);
      const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
      Eigen::VectorXd y(n);
      BandTimesVector(b.rows.data(), n, w, rhs.data(), y.data());
      EXPECT_LT((y - b.dense * rhs).norm(), 1e-12 * (1.0 + y.norm()))
          << "w " << w << " n " << n;
      std::vector<double> a = b.rows;
      Eigen::VectorXd x(n);
      ASSERT_TRUE(SolveBandCholesky(a.data(), n, w, rhs.data(), x.data()))
          << "w " << w << " n " << n;
      const Eigen::VectorXd expected = b.dense.llt().solve(rhs);
      EXPECT_LT((x - expected).norm(), 1e-10 * (1.0 + expected.norm()))
          << "w " << w << " n " << n;
    }
  }
}

// The unrolled kernels do the run-time kernel's arithmetic: the same bits.
TEST(BandCholesky, UnrolledAndRunTimeKernelsAgreeBitForBit) {
  const int n = 60;
  for (int w : {2, 10, 16}) {
    const Band b = RandomBand(n, w, 11u + w);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, 0.5, -3.0);
    std::vector<double> a1 = b.rows, a2 = b.rows;
    Eigen::VectorXd x1(n), x2(n), y1(n), y2(n);
    ASSERT_TRUE(SolveBandCholesky(a1.data(), n, w, rhs.data(), x1.data()));
    ASSERT_TRUE(band_internal::SolveBandKernel<0>(a2.data(), n, w, rhs.data(),
                                                  x2.data()));
    EXPECT_EQ(std::memcmp(x1.data(), x2.data(), n * sizeof(double)), 0) << w;
    BandTimesVector(b.rows.data(), n, w, rhs.data(), y1.data());
    band_internal::BandTimesVectorKernel<0>(b.rows.data(), n, w, rhs.data(),
                                            y2.data());
    EXPECT_EQ(std::memcmp(y1.data(), y2.data(), n * sizeof(double)), 0) << w;
  }
}

TEST(BandCholesky, RefusesMatricesThatAreNotPositiveDefinite) {
  const int n = 8, w = 2;
  Band b = RandomBand(n, w, 3);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd x(n);
  std::vector<double> a = b.rows;
  a[static_cast<size_t>(4) * (w + 1) + w] = -1.0;  // a negative pivot
  EXPECT_FALSE(SolveBandCholesky(a.data(), n, w, rhs.data(), x.data()));
  a = b.rows;
  a[static_cast<size_t>(2) * (w + 1) + w] =
      std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SolveBandCholesky(a.data(), n, w, rhs.data(), x.data()));
  a = b.rows;
  a[static_cast<size_t>(6) * (w + 1) + w] =
      std::numeric_limits<double>::infinity();
  EXPECT_FALSE(SolveBandCholesky(a.data(), n, w, rhs.data(), x.data()));
  // Empty is fine.
  EXPECT_TRUE(SolveBandCholesky(nullptr, 0, w, nullptr, nullptr));
}

}  // namespace
}  // namespace mpteb
