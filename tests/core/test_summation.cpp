// Compensated (Neumaier) summation beats plain summation on sums with a known exact value, in
// every scalar type, under the project's compile flags: an optimizer that simplified
// (s - t) + x to zero would make the two equal and fail these tests.
#include "core/summation.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace {

using brittle::float128;
using brittle::KahanSum;
using brittle::PlainSum;

template <class S> class Summation : public ::testing::Test {};
// Not double-double: the cancelling constructions below need a fixed precision, and a
// double-double holds 1 + eps / 4 exactly (its lo is any double below hi's last bit).
using Scalars = ::testing::Types<float, double, long double, float128>;
TYPED_TEST_SUITE(Summation, Scalars);

// Terms built to cancel: 1, then n copies of eps/4 (each lost against 1 by plain +=), then -1.
// Exact sum: n eps/4, exactly representable.
template <class S> std::vector<S> cancelling_terms(int n) {
  const S tiny = std::numeric_limits<S>::epsilon() / S(4);
  std::vector<S> t{S(1)};
  for (int i = 0; i < n; ++i) t.push_back(tiny);
  t.push_back(S(-1));
  return t;
}

template <class Acc, class S> S sum(const std::vector<S>& terms) {
  Acc acc;
  for (const auto& x : terms) acc.add(x);
  return acc.value();
}

TYPED_TEST(Summation, KahanRecoversWhatPlainLoses) {
  using S = TypeParam;
  const int n = 1000;
  const auto terms = cancelling_terms<S>(n);
  const S exact = S(n) * std::numeric_limits<S>::epsilon() / S(4);
  const S plain = sum<PlainSum<S>>(terms);
  const S kahan = sum<KahanSum<S>>(terms);
  EXPECT_EQ(plain, S(0)) << "each eps/4 is below half an ulp of 1, so plain += drops all of them";
  EXPECT_EQ(kahan, exact) << "Neumaier's compensation keeps every dropped low-order part";
}

TYPED_TEST(Summation, KahanHandlesTermLargerThanSum) {
  // Neumaier's branch: the new term is larger than the running sum ([1, 1e100, 1, -1e100] sums to 2
  // in double; scaled so every type overflows nothing): exact result 2.
  using S = TypeParam;
  const S big = S(1) / (std::numeric_limits<S>::epsilon() * std::numeric_limits<S>::epsilon());
  const std::vector<S> terms{S(1), big, S(1), -big};
  EXPECT_EQ(sum<KahanSum<S>>(terms), S(2));
  EXPECT_EQ(sum<PlainSum<S>>(terms), S(0)) << "plain summation loses both ones against big";
}

TYPED_TEST(Summation, AddingZeroChangesNothing) {
  // The fast kernel may add +0 for a broken bond instead of skipping it; both must give the same bits.
  using S = TypeParam;
  const std::vector<S> terms{S(3) / S(7), S(-1) / S(3), S(5) / S(11)};
  KahanSum<S> skip, with_zero;
  PlainSum<S> pskip, pzero;
  for (const auto& x : terms) {
    skip.add(x);
    with_zero.add(x);
    with_zero.add(S(0));
    pskip.add(x);
    pzero.add(x);
    pzero.add(S(0));
  }
  EXPECT_EQ(skip.value(), with_zero.value());
  EXPECT_EQ(pskip.value(), pzero.value());
}

}  // namespace
