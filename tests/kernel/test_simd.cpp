// The lane accumulators (simd.hpp) must hold, lane by lane, exactly the bits of the scalar
// PlainSum / KahanSum (core/summation.hpp); and adding a +-0 term must equal skipping it, the
// fact that lets the fast kernel add the zero terms of missing and broken bonds.
#include "core/summation.hpp"
#include "kernel/simd.hpp"

#include <gtest/gtest.h>

#include <cstring>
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

}  // namespace
}  // namespace brittle
