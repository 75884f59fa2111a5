// Stochastic rounding (core/stochastic_rounding.hpp): each operation gives the round-to-nearest
// result or its neighbour towards the exact value, the neighbour with probability distance /
// gap; exact results stay exact; x - y and y - x are negated bits; the draws depend on the key
// alone; outside a site every operation is round to nearest.
#include "core/scalar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace brittle;

template <class T> class StochasticRounding : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(StochasticRounding, Types);

// One operation ('s': the square root of a) in the arithmetic of V: T rounds to nearest,
// Stochastic<T> as its site says, and float128 gives the exact value of T's operands (113 bits:
// exact for the sum and product of two doubles whose exponents differ by less than 60, as below;
// the quotient and root to within 2^-113 relative, far below T's half-ulp).
template <class V> V apply(char op, V a, V b) {
  using std::sqrt;
  switch (op) {
    case '+': return a + b;
    case '-': return a - b;
    case '*': return a * b;
    case '/': return a / b;
    default: return sqrt(a);
  }
}
template <class T> float128 exact(char op, T a, T b) { return apply<float128>(op, float128(a), float128(b)); }
template <class T> T nearest(char op, T a, T b) { return apply<T>(op, a, b); }

template <class T> std::vector<std::pair<T, T>> operands(int count) {
  std::mt19937_64 rng(971);  // fixed: the same operands on every run
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-20, 20), sign(0, 1);
  std::vector<std::pair<T, T>> out;
  for (int k = 0; k < count; ++k) {
    auto one = [&] { return T((sign(rng) ? -1 : 1) * std::ldexp(mantissa(rng), exponent(rng))); };
    out.push_back({one(), one()});
  }
  return out;
}

TYPED_TEST(StochasticRounding, OutsideASiteEveryOperationRoundsToNearest) {
  using T = TypeParam;
  for (char op : {'+', '-', '*', '/', 's'})
    for (auto [a, b] : operands<T>(2000)) {
      const T x = op == 's' ? std::abs(a) : a;
      EXPECT_EQ(apply<Stochastic<T>>(op, x, b).v, nearest<T>(op, x, b)) << op;
    }
}

TYPED_TEST(StochasticRounding, EachResultIsTheNearestOrItsNeighbourTowardsTheExactValue) {
  using T = TypeParam;
  const RoundingClock clock{7, 3};
  int moved = 0, total = 0;
  for (char op : {'+', '-', '*', '/', 's'}) {
    const auto pairs = operands<T>(2000);
    for (size_t k = 0; k < pairs.size(); ++k) {
      const T a = op == 's' ? std::abs(pairs[k].first) : pairs[k].first, b = pairs[k].second;
      const T rn = nearest<T>(op, a, b);
      const float128 x = exact<T>(op, a, b);
      T got;
      {
        const RoundingSite<Stochastic<T>> site(RoundingKind(clock, RoundingSiteKind::Bond), k, k);
        got = apply<Stochastic<T>>(op, a, b).v;
      }
      ++total;
      if (float128(rn) == x) {
        EXPECT_EQ(got, rn) << "an exact result stays exact: " << op;
        continue;
      }
      const T toward = std::nextafter(rn, x > float128(rn) ? T(INFINITY) : T(-INFINITY));
      EXPECT_TRUE(got == rn || got == toward) << op << " " << a << " " << b;
      moved += got == toward;
    }
  }
  // The neighbour is the farther one: p = distance / gap < 1/2 for each result, so fewer than
  // half move; operands with random bits put p near uniform on [0, 1/2], a mean of 1/4.
  EXPECT_GT(moved, total / 8);
  EXPECT_LT(moved, total / 2);
}

// 1 + 3/4 ulp(1): round to nearest gives 1 + ulp, 1/4 ulp above the exact sum; stochastic
// rounding gives 1 with probability (1/4 ulp) / ulp = 1/4. Over n = 40000 sites the frequency's
// standard deviation is sqrt(p (1 - p) / n) = 0.0022; the test allows 5 of them.
TYPED_TEST(StochasticRounding, TheNeighbourComesWithProbabilityDistanceOverGap) {
  using T = TypeParam;
  const T ulp = std::numeric_limits<T>::epsilon();  // ulp(1)
  const Stochastic<T> one(1), three_quarters_ulp(T(0.75) * ulp);
  const int n = 40000;
  int down = 0;
  double mean_excess = 0;  // (result - 1) / ulp, whose expectation is the exact 3/4
  for (int k = 0; k < n; ++k) {
    const RoundingSite<Stochastic<T>> site(RoundingKind({11, 0}, RoundingSiteKind::Bond), k, k);
    const T got = (one + three_quarters_ulp).v;
    ASSERT_TRUE(got == T(1) || got == T(1) + ulp);
    down += got == T(1);
    mean_excess += double((got - T(1)) / ulp) / n;
  }
  const double sigma = std::sqrt(0.25 * 0.75 / n);
  EXPECT_NEAR(double(down) / n, 0.25, 5 * sigma);
  EXPECT_NEAR(mean_excess, 0.75, 5 * sigma) << "unbiased: the mean result is the exact sum";
}

TYPED_TEST(StochasticRounding, NegatedOperandsGiveNegatedBitsWithTheSameDraws) {
  using T = TypeParam;
  const RoundingClock clock{5, 9};
  const auto pairs = operands<T>(3000);
  for (size_t k = 0; k < pairs.size(); ++k) {
    const Stochastic<T> a = pairs[k].first, b = pairs[k].second;
    Stochastic<T> forward[3], backward[3];
    {
      const RoundingSite<Stochastic<T>> site(RoundingKind(clock, RoundingSiteKind::Bond), k, k + 1);
      forward[0] = a - b, forward[1] = a * b, forward[2] = a / b;
    }
    {
      const RoundingSite<Stochastic<T>> site(RoundingKind(clock, RoundingSiteKind::Bond), k, k + 1);
      backward[0] = b - a, backward[1] = b * (-a), backward[2] = (-a) / b;
    }
    for (int i = 0; i < 3; ++i) EXPECT_EQ(backward[i].v, -forward[i].v) << i;
  }
}

// A draw is a function of the site, the operation and the operands, not of how many operations
// came before: the order in which an expression's operands are evaluated cannot matter.
TYPED_TEST(StochasticRounding, ADrawDoesNotDependOnTheOperationsBeforeIt) {
  using T = TypeParam;
  const auto pairs = operands<T>(500);
  for (size_t k = 0; k < pairs.size(); ++k) {
    const Stochastic<T> a = pairs[k].first, b = pairs[k].second;
    Stochastic<T> alone, after;
    {
      const RoundingSite<Stochastic<T>> site(RoundingKind({2, 1}, RoundingSiteKind::Bond), k, k);
      alone = a * b;
    }
    {
      const RoundingSite<Stochastic<T>> site(RoundingKind({2, 1}, RoundingSiteKind::Bond), k, k);
      const Stochastic<T> before = (a + b) / b;
      after = a * b;
      EXPECT_TRUE(isfinite(before));
    }
    EXPECT_EQ(alone.v, after.v);
  }
}

TEST(StochasticRoundingKeys, TheDrawsDependOnTheKeyAlone) {
  auto draws = [](RoundingClock clock, std::uint64_t a, std::uint64_t b, RoundingSiteKind kind) {
    const RoundingSite<Stochastic<double>> site(RoundingKind(clock, kind), a, b);
    using Rounding = Stochastic<double>::Rounding;
    std::vector<std::uint64_t> out;
    for (std::uint64_t k = 0; k < 8; ++k) out.push_back(Rounding::draw(rounding_stream.key, kAdd, k, k + 1));
    return out;
  };
  const auto base = draws({1, 2}, 3, 4, RoundingSiteKind::Bond);
  EXPECT_EQ(base, draws({1, 2}, 3, 4, RoundingSiteKind::Bond));
  EXPECT_NE(base, draws({2, 2}, 3, 4, RoundingSiteKind::Bond)) << "seed";
  EXPECT_NE(base, draws({1, 3}, 3, 4, RoundingSiteKind::Bond)) << "time index";
  EXPECT_NE(base, draws({1, 2}, 4, 4, RoundingSiteKind::Bond)) << "first node";
  EXPECT_NE(base, draws({1, 2}, 3, 5, RoundingSiteKind::Bond)) << "second node";
  EXPECT_NE(base, draws({1, 2}, 3, 4, RoundingSiteKind::NodeSum)) << "what the site computes";
  EXPECT_FALSE(rounding_stream.active) << "a site restores the stream it found";
}

TEST(StochasticRoundingKeys, RoundToNearestInsideASiteAndSitesNest) {
  const Stochastic<double> one(1), tiny(0x1p-54 * 3);
  const RoundingSite<Stochastic<double>> outer(RoundingKind({1, 0}, RoundingSiteKind::NodeSum), 0, 0);
  const std::uint64_t key = rounding_stream.key;
  {
    const RoundingSite<Stochastic<double>> inner(RoundingKind({1, 0}, RoundingSiteKind::Bond), 1, 2);
    EXPECT_NE(rounding_stream.key, key);
    const RoundToNearest<Stochastic<double>> nearest;
    for (int k = 0; k < 100; ++k) EXPECT_EQ((one + tiny).v, 1.0 + 0x1p-52);
  }
  EXPECT_TRUE(rounding_stream.active);
  EXPECT_EQ(rounding_stream.key, key) << "the outer site is back";
}

}  // namespace
