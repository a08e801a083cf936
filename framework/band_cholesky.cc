#include "framework/band_cholesky.h"

#include <utility>

#include "glog/logging.h"

namespace mpteb {
namespace {

// kernel<kW> for w == kW in 1 .. kMaxUnrolledBandwidth, kernel<0> else.
template <typename Call, int... kWidths>
auto Dispatch(int w, Call&& call, std::integer_sequence<int, kWidths...>) {
  using Result = decltype(call(std::integral_constant<int, 0>()));
  Result result{};
  const bool unrolled =
      ((w == kWidths + 1 &&
        (result = call(std::integral_constant<int, kWidths + 1>()), true)) ||
       ...);
  if (!unrolled) result = call(std::integral_constant<int, 0>());
  return result;
}

using Widths = std::make_integer_sequence<int, kMaxUnrolledBandwidth>;

}  // namespace

bool SolveBandCholesky(double* a, int n, int w, const double* rhs, double* x) {
  CHECK_GE(n, 0);
  CHECK(w >= 0 && w <= kMaxBandwidth) << "half-bandwidth " << w;
  return Dispatch(
      w,
      [&](auto width) {
        return band_internal::SolveBandKernel<decltype(width)::value>(a, n, w,
                                                                      rhs, x);
      },
      Widths());
}

void BandTimesVector(const double* a, int n, int w, const double* x,
                     double* y) {
  CHECK_GE(n, 0);
  CHECK(w >= 0 && w <= kMaxBandwidth) << "half-bandwidth " << w;
  Dispatch(
      w,
      [&](auto width) {
        band_internal::BandTimesVectorKernel<decltype(width)::value>(a, n, w, x,
                                                                     y);
        return true;
      },
      Widths());
}

}  // namespace mpteb
