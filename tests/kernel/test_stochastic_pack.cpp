// The packs of Stochastic<T> (kernel/stochastic_pack.hpp): every lane of an operation inside a
// pack's site gives the bits of the scalar operation inside that lane's own site
// (core/stochastic_rounding.hpp), for random operands and for the special values a run meets
// (zeros of both signs, subnormals, the largest finite numbers, infinities, NaN, exact
// results); outside a site, and under RoundToNearest, the lanes round to nearest.
#include "core/stochastic_rounding.hpp"
#include "kernel/simd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace brittle {
namespace {

template <class T> bool same_bits(T a, T b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

template <class T> std::vector<T> special_values() {
  using N = std::numeric_limits<T>;
  return {T(0),          -T(0),         N::denorm_min(), -N::denorm_min() * T(3), N::min(), N::max(), -N::max(),
          N::infinity(), -N::infinity(), N::quiet_NaN(), T(1),  T(-2),  T(0.75),   T(3) * N::epsilon(), T(1) + N::epsilon()};
}

// Operands: random mantissas over a wide range of exponents, and the special values.
template <class T> std::vector<T> operands(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-30, 30), sign(0, 1), pick(0, 7);
  const std::vector<T> special = special_values<T>();
  std::vector<T> out;
  for (int k = 0; k < count; ++k) {
    if (pick(rng) == 0) out.push_back(special[std::size_t(k) % special.size()]);
    else out.push_back(T((sign(rng) ? -1 : 1) * std::ldexp(mantissa(rng), exponent(rng))));
  }
  return out;
}

template <class T, class V> V apply(char op, const V& a, const V& b) {
  switch (op) {
    case '+': return a + b;
    case '-': return a - b;
    case '*': return a * b;
    case '/': return a / b;
    default: {
      if constexpr (std::is_same_v<V, Stochastic<T>>) return sqrt(a);
      else if constexpr (std::is_same_v<V, T>) return std::sqrt(a);
      else return simd::Pack<Stochastic<T>>::square_root(a);
    }
  }
}

template <class T> void lanes_are_the_scalar_sites() {
  using S = Stochastic<T>;
  using P = simd::Pack<S>;
  constexpr int W = P::width;
  // (In a build without packs, W = 1 and this compares the scalar with itself.)
  std::mt19937_64 rng(2024);  // any fixed seed: the same operands on every run
  const RoundingKind kind(RoundingClock{3, 17}, RoundingSiteKind::Bond);
  int moved = 0, total = 0;
  for (char op : {'+', '-', '*', '/', 's'})
    for (int trial = 0; trial < 300; ++trial) {
      const std::vector<T> a = operands<T>(rng, W), b = operands<T>(rng, W);
      S sa[W], sb[W], lanes[W];
      for (int l = 0; l < W; ++l) sa[l] = op == 's' ? S(std::abs(a[l])) : S(a[l]), sb[l] = b[l];
      const std::uint64_t n0 = std::uint64_t(trial) * W, m0 = n0 + 1000003;  // a bond's two ends, lower first
      {
        const RoundingSite<S, W> site(kind, n0, m0);
        P::store(lanes, apply<T>(op, P::load(sa), P::load(sb)));
      }
      for (int l = 0; l < W; ++l) {
        const RoundingSite<S> site(kind, n0 + l, m0 + l);
        const S scalar = apply<T>(op, sa[l], sb[l]);
        ASSERT_TRUE(same_bits(lanes[l].v, scalar.v) || (std::isnan(lanes[l].v) && std::isnan(scalar.v)))
            << op << " lane " << l << ": " << sa[l].v << ", " << sb[l].v << " gives " << lanes[l].v << " against " << scalar.v;
        ++total;
        moved += !same_bits(scalar.v, apply<T>(op, sa[l].v, sb[l].v));
      }
    }
  // The comparison must see random roundings: a quarter of inexact results move on average
  // (core's tests measure the probability), so well over a twentieth of all of them here.
  EXPECT_GT(moved, total / 20);
}

TEST(StochasticPacks, EachLaneIsTheScalarOperationInItsOwnSite) {
  lanes_are_the_scalar_sites<float>();
  lanes_are_the_scalar_sites<double>();
}

template <class T> void lanes_round_to_nearest_outside_sites() {
  using S = Stochastic<T>;
  using P = simd::Pack<S>;
  constexpr int W = P::width;
  std::mt19937_64 rng(99);  // any fixed seed
  const RoundingKind kind(RoundingClock{5, 2}, RoundingSiteKind::NodeSum);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<T> a = operands<T>(rng, W), b = operands<T>(rng, W);
    S sa[W], sb[W], outside[W], nearest[W];
    for (int l = 0; l < W; ++l) sa[l] = a[l], sb[l] = b[l];
    P::store(outside, P::load(sa) * P::load(sb) + P::load(sb) / P::load(sa));
    {
      const RoundingSite<S, W> site(kind, std::uint64_t(trial), std::uint64_t(trial));
      const RoundToNearest<S> to_nearest;
      P::store(nearest, P::load(sa) * P::load(sb) + P::load(sb) / P::load(sa));
    }
    for (int l = 0; l < W; ++l) {
      const T expected = a[l] * b[l] + b[l] / a[l];
      EXPECT_TRUE(same_bits(outside[l].v, expected) || std::isnan(expected)) << "outside a site, lane " << l;
      EXPECT_TRUE(same_bits(nearest[l].v, expected) || std::isnan(expected)) << "RoundToNearest, lane " << l;
    }
  }
}

TEST(StochasticPacks, OutsideASiteAndUnderRoundToNearestTheLanesRoundToNearest) {
  lanes_round_to_nearest_outside_sites<float>();
  lanes_round_to_nearest_outside_sites<double>();
}

// The compensated sum's increment (simd::LaneSum<P, Kahan>) with stochastic operations: each
// lane is KahanSum's own rule with the scalar's rounding (core/summation.hpp).
template <class T> void kahan_increment_is_the_scalars() {
  using S = Stochastic<T>;
  using P = simd::Pack<S>;
  constexpr int W = P::width;
  std::mt19937_64 rng(5);  // any fixed seed
  const RoundingKind kind(RoundingClock{8, 1}, RoundingSiteKind::NodeSum);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<T> a = operands<T>(rng, W), b = operands<T>(rng, W);
    S sa[W], sb[W], st[W], e[W];
    for (int l = 0; l < W; ++l) sa[l] = a[l], sb[l] = b[l];
    {
      const RoundingSite<S, W> site(kind, std::uint64_t(trial) * W, std::uint64_t(trial) * W);
      const auto t = P::load(sa) + P::load(sb);
      P::store(st, t);
      P::store(e, P::addition_error(P::load(sa), P::load(sb), t));
    }
    for (int l = 0; l < W; ++l) {
      const RoundingSite<S> site(kind, std::uint64_t(trial) * W + l, std::uint64_t(trial) * W + l);
      const S t = sa[l] + sb[l];
      const S expected = abs(sa[l]) >= abs(sb[l]) ? (sa[l] - t) + sb[l] : (sb[l] - t) + sa[l];
      ASSERT_TRUE(same_bits(st[l].v, t.v) || std::isnan(t.v)) << "lane " << l;
      EXPECT_TRUE(same_bits(e[l].v, expected.v) || std::isnan(expected.v)) << "lane " << l << ": " << sa[l].v << " + " << sb[l].v;
    }
  }
}

TEST(StochasticPacks, TheCompensatedSumsIncrementIsTheScalars) {
  kahan_increment_is_the_scalars<float>();
  kahan_increment_is_the_scalars<double>();
}

}  // namespace
}  // namespace brittle
