#include "sim/assignment.h"

#include <algorithm>
#include <limits>

#include "glog/logging.h"

namespace mpteb {
namespace sim {

std::vector<int> SolveAssignment(const std::vector<double>& cost, int rows,
                                 int cols, double forbidden) {
  CHECK_EQ(static_cast<int>(cost.size()), rows * cols);
  std::vector<int> result(rows, -1);
  if (rows == 0 || cols == 0) return result;
  // The potentials method needs n <= m; solve the transpose otherwise.
  const bool transpose = rows > cols;
  const int n = transpose ? cols : rows;
  const int m = transpose ? rows : cols;
  // Forbidden pairs get a cost larger than any feasible assignment, then are
  // dropped, so the feasible pairs are still chosen optimally.
  double largest = 0.0;
  for (double c : cost) {
    if (c < forbidden) largest = std::max(largest, std::abs(c));
  }
  const double big = (largest + 1.0) * (n + 1);
  auto at = [&](int i, int j) {
    const double c = transpose ? cost[j * cols + i] : cost[i * cols + j];
    return c >= forbidden ? big : c;
  };
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays as in the classic formulation; p[j]: row matched to col j.
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  std::vector<double> minv(m + 1);
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = at(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= m; ++j) {
    if (p[j] == 0) continue;
    const int i = p[j] - 1;
    const int col = j - 1;
    const int r = transpose ? col : i;
    const int c = transpose ? i : col;
    if (cost[r * cols + c] < forbidden) result[r] = c;
  }
  return result;
}

}  // namespace sim
}  // namespace mpteb
