// The engine's double-double (core/double_double.hpp) against float128 (113 bits, more than its
// 106) with the published error bounds, against QD's dd_real (an independent implementation),
// for the exact antisymmetry the fast kernel needs, and lane by lane against its SIMD packs.
#include "core/double_double.hpp"
#include "core/scalar.hpp"
#include "core/summation.hpp"
#include "kernel/simd.hpp"
#include "model/material.hpp"

#include <gtest/gtest.h>
#include <qd/dd_real.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace {

using brittle::DoubleDouble;
using brittle::float128;

const double u = std::ldexp(1.0, -53);  // double's unit roundoff
const double u2 = u * u;
// float128's rounding of the reference result, relative: 2^-113.
const double reference_rounding = std::ldexp(1.0, -113);

bool same_bits(const DoubleDouble& a, const DoubleDouble& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A normalized double-double with hi in +-[1, 2) 2^e and a lo of 53 random bits below hi's last
// bit, so that hi + lo spans at most 107 bits and is exact in float128.
DoubleDouble random_value(std::mt19937_64& rng, int min_exp, int max_exp) {
  std::uniform_int_distribution<int> exponent(min_exp, max_exp);
  std::uniform_real_distribution<double> unit(1.0, 2.0), half(-0.5, 0.5);
  const int e = exponent(rng);
  const double hi = std::ldexp(unit(rng), e) * (rng() & 1 ? -1.0 : 1.0);
  const double lo = std::ldexp(half(rng), e - 52);  // |lo| <= ulp(hi) / 2
  const double s = hi + lo;                         // Fast2Sum: normalized
  return {s, lo - (s - hi)};
}

float128 exact(const DoubleDouble& x) { return brittle::to_float128(x); }
double relative(const DoubleDouble& got, const float128& want) {
  return want == 0 ? double(abs(exact(got))) : double(abs((exact(got) - want) / want));
}

dd_real qd(const DoubleDouble& x) { return dd_real(x.hi, x.lo); }
DoubleDouble from_qd(const dd_real& x) { return {x.x[0], x.x[1]}; }

struct Operands {
  std::vector<DoubleDouble> x, y;
};
// Pairs over 40 binades; every fourth y nearly cancels x (x + y loses up to 52 leading bits).
Operands operands(int count) {
  std::mt19937_64 rng(20261224);
  Operands o;
  std::uniform_int_distribution<int> ulps(1, 1 << 20);
  for (int k = 0; k < count; ++k) {
    const DoubleDouble x = random_value(rng, -20, 20);
    DoubleDouble y = random_value(rng, -20, 20);
    if (k % 4 == 0) {  // y.hi = -x.hi + up to 2^20 of x.hi's ulps; y.lo as random_value's
      const double hi = -x.hi + std::ldexp(double(ulps(rng)), std::ilogb(x.hi) - 52);
      y = DoubleDouble(hi, std::ldexp(std::uniform_real_distribution<double>(-0.5, 0.5)(rng), std::ilogb(hi) - 52));
    }
    const double s = y.hi + y.lo;
    o.x.push_back(x);
    o.y.push_back({s, y.lo - (s - y.hi)});
  }
  return o;
}

// The bounds of core/double_double.hpp's algorithms (Joldes, Muller and Popescu 2017 for +, *, /;
// Lefevre et al. 2023 for sqrt), in units of u^2, plus the reference's own rounding.
TEST(DoubleDouble, EveryOperationKeepsItsPublishedBoundAgainstFloat128) {
  const Operands o = operands(20000);
  double worst_add = 0, worst_mul = 0, worst_div = 0, worst_sqrt = 0;
  for (size_t k = 0; k < o.x.size(); ++k) {
    const DoubleDouble& x = o.x[k];
    const DoubleDouble& y = o.y[k];
    worst_add = std::max(worst_add, relative(x + y, exact(x) + exact(y)));
    worst_mul = std::max(worst_mul, relative(x * y, exact(x) * exact(y)));
    worst_div = std::max(worst_div, relative(x / y, exact(x) / exact(y)));
    worst_sqrt = std::max(worst_sqrt, relative(sqrt(abs(x)), sqrt(abs(exact(x)))));
  }
  EXPECT_LE(worst_add, 3 * u2 + reference_rounding);
  EXPECT_LE(worst_mul, 7 * u2 + reference_rounding);
  EXPECT_LE(worst_div, 15 * u2 + 56 * u2 * u + reference_rounding);
  EXPECT_LE(worst_sqrt, 25.0 / 8 * u2 + reference_rounding);
  std::printf("largest relative errors in u^2: add %.2f, multiply %.2f, divide %.2f, sqrt %.2f\n", worst_add / u2,
              worst_mul / u2, worst_div / u2, worst_sqrt / u2);
  EXPECT_EQ(sqrt(DoubleDouble(0.0)), DoubleDouble(0.0));
}

// QD (Hida, Li and Bailey) states its operations to about its epsilon 2^-104 = 4 u^2 where its
// sloppy addition does not cancel. The two implementations are to agree in all but the last
// four of 106 bits, 32 u^2 = 2^-101 relative: more than this engine's largest bound (15 u^2,
// division) plus twice QD's epsilon. Sums of operands of one sign only: QD's sloppy sum has no
// relative bound under cancellation (the reason this engine uses the accurate one).
TEST(DoubleDouble, AgreesWithQdInAllButTheLastFourBits) {
  const Operands o = operands(20000);
  const double tolerance = 32 * u2;
  int sums = 0;
  double worst = 0;
  for (size_t k = 0; k < o.x.size(); ++k) {
    const DoubleDouble& x = o.x[k];
    const DoubleDouble& y = o.y[k];
    const double differences[] = {
        (x.hi > 0) == (y.hi > 0) ? relative(x + y, exact(from_qd(qd(x) + qd(y)))) : 0.0,
        relative(x * y, exact(from_qd(qd(x) * qd(y)))), relative(x / y, exact(from_qd(qd(x) / qd(y)))),
        relative(sqrt(abs(x)), exact(from_qd(sqrt(abs(qd(x))))))};
    sums += (x.hi > 0) == (y.hi > 0);
    for (double d : differences) {
      EXPECT_LE(d, tolerance) << k;
      worst = std::max(worst, d);
    }
  }
  EXPECT_GT(sums, 5000);
  std::printf("largest relative difference from QD: %.2f u^2\n", worst / u2);
  // pi (model/material.hpp): QD's constant, and within u^2 pi of float128's.
  EXPECT_TRUE(same_bits(brittle::pi_of<DoubleDouble>(), from_qd(dd_real::_pi)));
  EXPECT_LE(relative(brittle::pi_of<DoubleDouble>(), boost::math::constants::pi<float128>()), u2 + reference_rounding);
}

// What the fast kernel's one evaluation per bond needs (kernel/pack_loop.hpp): x - y is exactly
// -(y - x), sums and products do not depend on their operands' order, and products and quotients
// negate with either operand. QD's subtraction is not antisymmetric, which is why the engine has
// its own double-double.
TEST(DoubleDouble, SubtractionIsExactlyAntisymmetricWhereQdsIsNot) {
  const Operands o = operands(10000);
  int qd_asymmetric = 0;
  for (size_t k = 0; k < o.x.size(); ++k) {
    const DoubleDouble& x = o.x[k];
    const DoubleDouble& y = o.y[k];
    ASSERT_TRUE(same_bits(x - y, -(y - x))) << k;
    ASSERT_TRUE(same_bits(x + y, y + x)) << k;
    ASSERT_TRUE(same_bits(x * y, y * x)) << k;
    ASSERT_TRUE(same_bits((-x) * y, -(x * y))) << k;
    ASSERT_TRUE(same_bits(x * (-y), -(x * y))) << k;
    ASSERT_TRUE(same_bits((-x) / y, -(x / y))) << k;
    ASSERT_TRUE(same_bits(x / (-y), -(x / y))) << k;
    qd_asymmetric += !same_bits(from_qd(qd(x) - qd(y)), from_qd(-(qd(y) - qd(x))));
  }
  EXPECT_GT(qd_asymmetric, 0);
  std::printf("QD's a - b differs from -(b - a) in %d of %zu pairs; this double-double's in none\n", qd_asymmetric,
              o.x.size());
}

#ifdef BRITTLE_SIMD_DOUBLE_DOUBLE
using P = brittle::simd::Pack<DoubleDouble>;
constexpr int W = P::width;

// Operands of the lane tests: random values, zeros of both signs, equal his with different los
// (the order's second key).
std::vector<DoubleDouble> lane_values(std::mt19937_64& rng, int count) {
  std::vector<DoubleDouble> v;
  for (int k = 0; k < count; ++k) v.push_back(random_value(rng, -30, 30));
  v[1] = DoubleDouble(0.0), v[2] = DoubleDouble(-0.0);
  return v;
}

TEST(DoubleDoublePack, EveryLaneComputesTheScalarsBits) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 200; ++round) {
    const std::vector<DoubleDouble> a = lane_values(rng, W);
    std::vector<DoubleDouble> b = lane_values(rng, W), c = lane_values(rng, W);
    b[5] = -a[5], b[6] = a[6];  // KahanSum's tie |a| = |b|
    c[3] = DoubleDouble(a[3].hi, a[3].lo + (round % 2 ? u : -u) * std::abs(a[3].lo));  // equal his
    const P::V pa = P::load(a.data()), pb = P::load(b.data()), pc = P::load(c.data());
    DoubleDouble out[W];
    auto expect_lanes = [&](const P::V& v, auto scalar, const char* what) {
      P::store(out, v);
      for (int l = 0; l < W; ++l) ASSERT_TRUE(same_bits(out[l], scalar(l))) << what << " lane " << l << " round " << round;
    };
    expect_lanes(pa + pb, [&](int l) { return a[l] + b[l]; }, "+");
    expect_lanes(pa - pb, [&](int l) { return a[l] - b[l]; }, "-");
    expect_lanes(pa * pb, [&](int l) { return a[l] * b[l]; }, "*");
    expect_lanes(pa / pc, [&](int l) { return a[l] / c[l]; }, "/");
    expect_lanes(-pa, [&](int l) { return -a[l]; }, "negate");
    expect_lanes(P::square_root(P::magnitude(pa)), [&](int l) { return sqrt(abs(a[l])); }, "sqrt");
    expect_lanes(P::minimum(pa, pc), [&](int l) { return a[l] < c[l] ? a[l] : c[l]; }, "minimum");
    expect_lanes(P::select(P::greater(pa, pc), pb, pc), [&](int l) { return a[l] > c[l] ? b[l] : c[l]; }, "greater");
    // KahanSum's increment (core/summation.hpp), ties of magnitude included (lanes 5, 6).
    const P::V t = pa + pb;
    expect_lanes(P::addition_error(pa, pb, t), [&](int l) {
      const DoubleDouble s = a[l] + b[l];
      return abs(a[l]) >= abs(b[l]) ? (a[l] - s) + b[l] : (b[l] - s) + a[l];
    }, "addition error");
  }
}

TEST(DoubleDoublePack, PartialLoadsAndStoresTouchOnlyTheirLanes) {
  std::mt19937_64 rng(11);
  const std::vector<DoubleDouble> a = lane_values(rng, W);
  DoubleDouble out[W];
  for (int lo = -1; lo <= W; ++lo)
    for (int hi = lo; hi <= W + 1; ++hi) {
      P::store(out, P::load_lanes(a.data(), lo, hi));
      for (int l = 0; l < W; ++l)
        EXPECT_TRUE(same_bits(out[l], l >= lo && l < hi ? a[l] : DoubleDouble(0.0))) << lo << " " << hi << " " << l;
    }
  for (int count = 0; count <= W; ++count) {
    std::vector<DoubleDouble> target(W, DoubleDouble(7.0));
    P::store_lanes(target.data(), P::load(a.data()), count);
    for (int l = 0; l < W; ++l) EXPECT_TRUE(same_bits(target[l], l < count ? a[l] : DoubleDouble(7.0))) << count << " " << l;
  }
}
#endif

}  // namespace
