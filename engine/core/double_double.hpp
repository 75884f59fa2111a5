#pragma once
// Double-double ("double-word") arithmetic: a value is the unevaluated sum hi + lo of two doubles
// with |lo| <= ulp(hi) / 2, about 106 bits. Every operation is a fixed sequence of correctly
// rounded double operations (add, subtract, multiply, divide, square root) and the fused
// multiply-add of an error-free product, called explicitly (never contracted), so a result's
// bits are those of the sequence on any machine.
//
// The algorithms are the double-word ones analysed by Joldes, Muller and Popescu, "Tight and
// rigorous error bounds for basic building blocks of double-word arithmetic" (ACM TOMS 44, 2017),
// and, for the square root, Lefevre, Louvet, Muller, Picot and Rideau, "Accurate calculation of
// Euclidean norms using double-word arithmetic" (ACM TOMS 49, 2023); relative error bounds with
// u = 2^-53:
//
//   add        AccurateDWPlusDW (their Alg. 6)            3 u^2
//   multiply   DWTimesDW1 (Alg. 10; no further fma)       7 u^2
//   divide     DWDivDW2 (Alg. 17)                         15 u^2 + 56 u^3
//   sqrt       SQRTDWtoDW                                 25/8 u^2
//
// Why not QD's dd_real, which the engine used before: its subtraction adds a.lo and then
// subtracts b.lo, so a - b is not exactly -(b - a). The operations here are odd in each argument
// (negating an operand negates every intermediate, as round-to-nearest is symmetric) and the
// addition is commutative bit for bit (two_sum's rounded sum and its exact error are; the lo
// parts are added to each other before the rest), so x - y = x + (-y) = -((-x) + y) = -(y - x)
// exactly: a bond's terms from its two ends are exact negatives, which the fast kernel's one
// evaluation per bond needs (kernel/pack_loop.hpp).
//
// The algorithms are written once over a lane type O: O::V is double or a SIMD pack of doubles
// (kernel/simd.hpp), whose +, -, *, / are the lanes' IEEE operations, and O gives the fused
// multiply-subtract, the square root, a comparison and a selection. Every lane of a pack
// therefore computes exactly the scalar's bits.
#include <cmath>
#include <limits>

// DoubleWord<__m512d> (kernel/simd.hpp) drops the intrinsic type's may_alias attribute, which
// matters only for pointer casts; the lanes are held by value.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"

namespace brittle {

template <class D> struct DoubleWord {
  D hi, lo;
};

// The lane operations a double-word algorithm needs of one double.
struct DoubleLane {
  using V = double;
  using M = bool;
  static V multiply_subtract(V a, V b, V c) { return std::fma(a, b, -c); }  // a b - c, rounded once
  static V square_root(V x) { return std::sqrt(x); }
  static M greater(V a, V b) { return a > b; }
  static V select(M m, V a, V b) { return m ? a : b; }
  static V zero() { return 0.0; }
};

#define BRITTLE_DW_INLINE static inline __attribute__((always_inline))

template <class O> struct DoubleWordArithmetic {
  using D = typename O::V;
  using W = DoubleWord<D>;

  // a + b = s + e exactly, for any a, b (Knuth's TwoSum: six operations, no comparison).
  BRITTLE_DW_INLINE W two_sum(D a, D b) {
    const D s = a + b;
    const D z = s - a;
    return {s, (a - (s - z)) + (b - z)};
  }
  // a + b = s + e exactly if |a| >= |b| or a = 0 (Dekker's Fast2Sum).
  BRITTLE_DW_INLINE W fast_two_sum(D a, D b) {
    const D s = a + b;
    return {s, b - (s - a)};
  }
  // a b = p + e exactly (unless e underflows): the fused operation rounds a b - p once, and
  // a b - p is representable.
  BRITTLE_DW_INLINE W two_product(D a, D b) {
    const D p = a * b;
    return {p, O::multiply_subtract(a, b, p)};
  }

  BRITTLE_DW_INLINE W negate(const W& x) { return {-x.hi, -x.lo}; }

  BRITTLE_DW_INLINE W add(const W& x, const W& y) {
    const W s = two_sum(x.hi, y.hi);
    const W t = two_sum(x.lo, y.lo);
    const W v = fast_two_sum(s.hi, s.lo + t.hi);
    return fast_two_sum(v.hi, t.lo + v.lo);
  }
  BRITTLE_DW_INLINE W subtract(const W& x, const W& y) { return add(x, negate(y)); }

  BRITTLE_DW_INLINE W multiply(const W& x, const W& y) {
    const W c = two_product(x.hi, y.hi);
    const D cross = x.hi * y.lo + x.lo * y.hi;  // commutative: x y and y x are the same bits
    return fast_two_sum(c.hi, c.lo + cross);
  }
  // x y for a double y, the division's step: the his' exact product plus x.lo y, rounded.
  BRITTLE_DW_INLINE W multiply(const W& x, D y) {
    const W c = two_product(x.hi, y);
    return fast_two_sum(c.hi, c.lo + x.lo * y);
  }

  BRITTLE_DW_INLINE W divide(const W& x, const W& y) {
    const D th = x.hi / y.hi;
    const W r = multiply(y, th);
    const W pi = two_sum(x.hi, -r.hi);
    const D dh = pi.lo - r.lo;
    const D dl = dh + x.lo;
    const D d = pi.hi + dl;
    return fast_two_sum(th, d / y.hi);
  }

  // sqrt(x) for x >= 0 (sqrt(0) = 0). x.hi - sh sh is representable (the square root's
  // remainder), so the fused operation computes it exactly.
  BRITTLE_DW_INLINE W square_root(const W& x) {
    const D sh = O::square_root(x.hi);
    const D remainder = -O::multiply_subtract(sh, sh, x.hi);
    const D numerator = x.lo + remainder;
    const D sl = O::select(O::greater(sh, O::zero()), numerator / (sh + sh), O::zero());
    return fast_two_sum(sh, sl);
  }
};

// The operators of a value made of a hi and a lo: the scalar below and kernel/simd.hpp's packs.
// T gives from(DoubleWord) and word(); O is its lanes' operations.
template <class T, class O> struct DoubleWordOperators {
  using Arithmetic = DoubleWordArithmetic<O>;
  friend T operator-(const T& x) { return T::from(Arithmetic::negate(x.word())); }
  friend T operator+(const T& x, const T& y) { return T::from(Arithmetic::add(x.word(), y.word())); }
  friend T operator-(const T& x, const T& y) { return T::from(Arithmetic::subtract(x.word(), y.word())); }
  friend T operator*(const T& x, const T& y) { return T::from(Arithmetic::multiply(x.word(), y.word())); }
  friend T operator/(const T& x, const T& y) { return T::from(Arithmetic::divide(x.word(), y.word())); }
};

#undef BRITTLE_DW_INLINE
#pragma GCC diagnostic pop

// The scalar: numerics.scalar = double-double.
struct DoubleDouble : DoubleWordOperators<DoubleDouble, DoubleLane> {
  double hi = 0, lo = 0;

  constexpr DoubleDouble() = default;
  constexpr DoubleDouble(double x) : hi(x), lo(0) {}  // NOLINT: a double is a double-double
  constexpr DoubleDouble(int x) : hi(x), lo(0) {}     // NOLINT: so are small integers
  constexpr DoubleDouble(double h, double l) : hi(h), lo(l) {}  // h + l must be normalized
  static DoubleDouble from(DoubleWord<double> w) { return {w.hi, w.lo}; }
  DoubleWord<double> word() const { return {hi, lo}; }

  explicit operator double() const { return hi + lo; }  // = hi, as |lo| <= ulp(hi) / 2
  explicit operator float() const { return float(hi + lo); }
  explicit operator long double() const { return static_cast<long double>(hi) + static_cast<long double>(lo); }

  DoubleDouble& operator+=(const DoubleDouble& y) { return *this = *this + y; }
  DoubleDouble& operator-=(const DoubleDouble& y) { return *this = *this - y; }
  DoubleDouble& operator*=(const DoubleDouble& y) { return *this = *this * y; }
  DoubleDouble& operator/=(const DoubleDouble& y) { return *this = *this / y; }

  // Normalized values compare by hi, then lo.
  friend bool operator==(const DoubleDouble& x, const DoubleDouble& y) { return x.hi == y.hi && x.lo == y.lo; }
  friend bool operator!=(const DoubleDouble& x, const DoubleDouble& y) { return !(x == y); }
  friend bool operator<(const DoubleDouble& x, const DoubleDouble& y) { return x.hi < y.hi || (x.hi == y.hi && x.lo < y.lo); }
  friend bool operator>(const DoubleDouble& x, const DoubleDouble& y) { return y < x; }
  friend bool operator<=(const DoubleDouble& x, const DoubleDouble& y) { return x < y || x == y; }
  friend bool operator>=(const DoubleDouble& x, const DoubleDouble& y) { return y <= x; }
};

inline DoubleDouble sqrt(const DoubleDouble& x) { return DoubleDouble::from(DoubleDouble::Arithmetic::square_root(x.word())); }
inline DoubleDouble abs(const DoubleDouble& x) { return x.hi < 0 ? -x : x; }
inline bool isfinite(const DoubleDouble& x) { return std::isfinite(x.hi) && std::isfinite(x.lo); }

}  // namespace brittle

template <> class std::numeric_limits<brittle::DoubleDouble> {
 public:
  static constexpr bool is_specialized = true;
  static constexpr int digits = 106;
  static constexpr int radix = 2;
  static constexpr bool is_signed = true, is_integer = false, is_exact = false;
  static constexpr bool has_infinity = true, has_quiet_NaN = true;
  // 2^-104, four units of the last of 106 bits: QD's epsilon, and about the operations' bound
  // (3 to 15 u^2, u = 2^-53; see above).
  static constexpr brittle::DoubleDouble epsilon() { return {0x1p-104, 0.0}; }
  // lo below half of hi's ulp (2^971): hi + lo must round to hi.
  static constexpr brittle::DoubleDouble max() { return {std::numeric_limits<double>::max(), 0x1p+969}; }
  static constexpr brittle::DoubleDouble min() { return {std::numeric_limits<double>::min(), 0.0}; }
  static constexpr brittle::DoubleDouble infinity() { return {std::numeric_limits<double>::infinity(), 0.0}; }
  static constexpr brittle::DoubleDouble quiet_NaN() { return {std::numeric_limits<double>::quiet_NaN(), 0.0}; }
};
