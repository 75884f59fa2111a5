// The lane accumulators (simd.hpp) must hold, lane by lane, exactly the bits of the scalar
// PlainSum / KahanSum (core/summation.hpp); and adding a +-0 term must equal skipping it, the
// fact that lets the fast kernel add the zero terms of missing and broken bonds.
#include "core/summation.hpp"
#include "kernel/simd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <random>
#include <vector>

namespace brittle {
namespace {

// Terms like a node's force components: mixed signs and magnitudes, exact cancellations
// (x then -x, so the running sum returns to +0), magnitude ties and +-0 terms. Seeded: the same terms every run.
template <class S> std::vector<S> terms(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 30), kind(0, 11);
  std::vector<S> out;
  while (int(out.size()) < count) {
    const S x = S(std::ldexp(mantissa(rng), exponent(rng)));
    switch (kind(rng)) {
      case 0: out.push_back(S(0)); break;
      case 1: out.push_back(-S(0)); break;
      case 2: out.push_back(x), out.push_back(-x); break;
      // Ties |sum| == |x| (the accumulators' branch condition): after x, add x or -x again.
      case 3: out.push_back(x), out.push_back(x); break;
      case 4: out.push_back(-x), out.push_back(x), out.push_back(x), out.push_back(-x); break;
      default: out.push_back(x);
    }
  }
  out.resize(count);
  return out;
}

template <class S> bool same_bits(S a, S b) { return std::memcmp(&a, &b, sizeof(S)) == 0; }

template <class S, template <class> class Acc> void zeros_equal_skipping() {
  std::mt19937_64 rng(20240611);  // any fixed seed
  for (int trial = 0; trial < 2000; ++trial) {
    const std::vector<S> t = terms<S>(rng, 48);  // 48: a node's family at m = 4.01
    Acc<S> with_zeros, skipping;
    for (const S& x : t) {
      with_zeros.add(x);
      if (x != S(0)) skipping.add(x);
    }
    ASSERT_TRUE(same_bits(with_zeros.value(), skipping.value())) << "trial " << trial;
  }
}

TEST(LaneSums, AddingPlusOrMinusZeroEqualsSkipping) {
  zeros_equal_skipping<float, PlainSum>();
  zeros_equal_skipping<float, KahanSum>();
  zeros_equal_skipping<double, PlainSum>();
  zeros_equal_skipping<double, KahanSum>();
}

template <class S, template <class> class Acc> void lanes_equal_scalar() {
  using P = simd::Pack<S>;
  constexpr int W = P::width;
  std::mt19937_64 rng(7);  // any fixed seed
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::vector<S>> lanes;
    for (int l = 0; l < W; ++l) lanes.push_back(terms<S>(rng, 48));
    simd::LaneSum<P, Acc<S>::kind> pack;
    for (int k = 0; k < 48; ++k) {
      S column[W];
      for (int l = 0; l < W; ++l) column[l] = lanes[l][k];
      if (k % 3 == 0) {  // add_negated of -x must equal add of x
        for (int l = 0; l < W; ++l) column[l] = -column[l];
        pack.add_negated(P::load(column));
      } else {
        pack.add(P::load(column));
      }
    }
    S result[W];
    P::store(result, pack.value());
    for (int l = 0; l < W; ++l) {
      Acc<S> scalar;
      for (const S& x : lanes[l]) scalar.add(x);
      ASSERT_TRUE(same_bits(result[l], scalar.value())) << "trial " << trial << " lane " << l;
    }
  }
}

TEST(LaneSums, EveryLaneHoldsTheScalarAccumulatorsBits) {
  lanes_equal_scalar<float, PlainSum>();
  lanes_equal_scalar<float, KahanSum>();
  lanes_equal_scalar<double, PlainSum>();
  lanes_equal_scalar<double, KahanSum>();
}

// The pack primitives the fast kernel uses at rows' ends and for bond bits, lane by lane against
// their scalar meaning, for every lane range of the pack's width.
template <class S> void pack_primitives_act_per_lane() {
  using P = simd::Pack<S>;
  constexpr int W = P::width;
  S values[3 * W], out[W];
  for (int l = 0; l < 3 * W; ++l) values[l] = S(l + 1);  // nonzero: a zero lane shows up
  for (int lo = -W; lo <= W; ++lo)
    for (int hi = lo; hi <= 2 * W; ++hi) {
      P::store(out, P::load_lanes(values + W, lo, hi));
      for (int l = 0; l < W; ++l) EXPECT_EQ(out[l], l >= lo && l < hi ? values[W + l] : S(0)) << lo << " " << hi;
    }
  for (int count = 0; count <= W; ++count) {
    for (int l = 0; l < W; ++l) out[l] = S(-1);
    P::store_lanes(out, P::load(values), count);
    for (int l = 0; l < W; ++l) EXPECT_EQ(out[l], l < count ? values[l] : S(-1)) << count;
  }
  std::uint32_t words[W];
  for (int l = 0; l < W; ++l) words[l] = 0x9e3779b9u * std::uint32_t(l + 1);  // mixed bits per lane (the golden-ratio constant of hashing)
  for (int count = 0; count <= W; ++count) {
    const auto w = P::load_words(words, count);
    for (int bit = 0; bit < 32; ++bit) {
      const unsigned on = P::lane_bits(P::test_mask(w, 1u << bit));
      for (int l = 0; l < W; ++l)
        EXPECT_EQ((on >> l) & 1u, l < count ? (words[l] >> bit) & 1u : 0u) << "bit " << bit << " lane " << l;
    }
  }
  // The rounding error of a + b, against KahanSum's own rule (core/summation.hpp), on pairs that
  // reach every case of LaneSum's argument: ties of either sign, zeros of both signs, exact and
  // inexact sums, both magnitude orders, subnormals and the largest finite numbers' neighbours.
  const S tiny = std::numeric_limits<S>::denorm_min(), huge = std::numeric_limits<S>::max() / S(4);
  const S one_ulp = std::numeric_limits<S>::epsilon();
  const std::vector<std::pair<S, S>> cases = {
      {S(2), S(-2)}, {S(-1), S(3)}, {S(-4), S(1)}, {S(0), -S(0)}, {-S(0), -S(0)}, {-S(0), S(0)}, {S(0), S(0)},
      {S(1), one_ulp / S(3)}, {one_ulp / S(3), S(1)}, {S(-1), -one_ulp / S(3)}, {S(1), -S(1) - one_ulp},
      {S(1) + one_ulp, S(1)}, {S(0.1), S(0.2)}, {S(3), -S(0)}, {-S(0), S(-3)}, {tiny, -tiny}, {tiny, tiny * S(3)},
      {huge, huge / S(3)}, {-huge, S(1)}, {S(1e-3), S(-1e-3) * (S(1) + one_ulp)}};
  for (std::size_t c0 = 0; c0 < cases.size(); c0 += W) {
    S a[W], b[W], t[W], e[W];
    for (int l = 0; l < W; ++l) {
      const auto& ab = cases[(c0 + l) % cases.size()];
      a[l] = ab.first, b[l] = ab.second, t[l] = a[l] + b[l];
    }
    P::store(e, P::addition_error(P::load(a), P::load(b), P::load(t)));
    for (int l = 0; l < W; ++l) {
      const S expected = std::abs(a[l]) >= std::abs(b[l]) ? (a[l] - t[l]) + b[l] : (b[l] - t[l]) + a[l];
      EXPECT_TRUE(same_bits(e[l], expected)) << "a " << a[l] << " b " << b[l] << ": " << e[l] << " against " << expected;
    }
    // The error of t = a - b: KahanSum's rule on a + (-b), up to the sign of a zero error, which
    // cannot change a compensation that starts at +0 (LaneSum<P, Kahan>::add_negated).
    for (int l = 0; l < W; ++l) t[l] = a[l] - b[l];
    P::store(e, P::subtraction_error(P::load(a), P::load(b), P::load(t)));
    for (int l = 0; l < W; ++l) {
      const S minus_b = -b[l];
      const S expected = std::abs(a[l]) >= std::abs(minus_b) ? (a[l] - t[l]) + minus_b : (minus_b - t[l]) + a[l];
      EXPECT_TRUE(same_bits(e[l], expected) || (e[l] == S(0) && expected == S(0)))
          << "a " << a[l] << " b " << b[l] << ": " << e[l] << " against " << expected;
      EXPECT_TRUE(same_bits(S(0) + e[l], S(0) + expected)) << "a " << a[l] << " b " << b[l];
    }
  }
}

TEST(Packs, PrimitivesActLaneByLane) {
  pack_primitives_act_per_lane<float>();
  pack_primitives_act_per_lane<double>();
}

}  // namespace
}  // namespace brittle
