#pragma once
// numerics.rounding = stochastic: float and double whose operations round at random.
//
// Each add, subtract, multiply, divide and square root of a Stochastic<T> computes the
// round-to-nearest result r and the residual e = exact - r (exact for add, subtract and multiply
// by the error-free transformations; for divide and square root the exact remainder divided in
// double, so the probability below is right to within 2^-53). It returns the neighbour r' of r
// on the side of e with probability p = |e| / |r' - r| and r otherwise. That is Verrou's
// "average" mode (stochastic rounding proportional to the distance), not CADNA's CESTAC, which
// picks up or down with probability 1/2: with p proportional to the distance each operation is
// unbiased (its expected result is the exact one), exact results stay exact (e = 0), and the
// spread it produces is the one of round-off's size, not twice it. The choice is made from the
// same uniform draw u for x and -x (u < p), so rounding is odd-symmetric: x - y and y - x give
// negated bits with the same draw.
//
// The draws are counter-based: a site (the seed, the time index, two node numbers and what is
// computed there) has a 64-bit key, and an operation's draw is a hash (SplitMix64's output
// function: Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA
// 2014) of the key, the operation and its operands' magnitudes, unordered for the commutative
// add and multiply. So the draws depend neither on threads, ranks or the order in which sites
// run, nor on the order in which a compiler evaluates the operands of an expression; x - y and
// y - x, and an end's bond evaluation and the other end's on negated operands, draw the same.
// A run's bits depend on the seed alone. Outside a site (set-up, loads, damage, diagnostics)
// the operations round to nearest.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace brittle {

// SplitMix64's output function: a bijection of 64-bit words whose outputs pass BigCrush for
// consecutive inputs spaced by the golden gamma.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ull;

// What a site computes: its operations draw with a key of their own.
enum class RoundingSiteKind : std::uint64_t { Bond = 1, NodeSum = 2, KickDrift = 3, Kick = 4 };

// The run's seed and the time index of the state being computed (a(n) is computed at index n;
// the kick and drift of step n -> n + 1 at index n, its closing kick at n + 1).
struct RoundingClock {
  std::uint64_t seed = 0;
  std::int64_t index = 0;
};

constexpr std::uint64_t rounding_key(const RoundingClock& clock, std::uint64_t a, std::uint64_t b, RoundingSiteKind kind) {
  std::uint64_t h = mix64(clock.seed + kGoldenGamma);
  h = mix64(h ^ std::uint64_t(clock.index));
  h = mix64(h ^ a);
  return mix64(h ^ ((b << 3) | std::uint64_t(kind)));
}

// The calling thread's site: off outside one.
struct RoundingStream {
  std::uint64_t key = 0;
  bool active = false;
  // Operation `op`'s draw on operands whose magnitudes have the bits a and b, uniform on [0, 1)
  // in steps of 2^-53.
  double draw(std::uint64_t op, std::uint64_t a, std::uint64_t b) const {
    return double(mix64(mix64(key ^ (a * kGoldenGamma + op)) ^ b) >> 11) * 0x1p-53;
  }
};
inline thread_local RoundingStream rounding_stream;

enum RoundingOperation : std::uint64_t { kAdd = 1, kMultiply = 2, kDivide = 3, kSquareRoot = 4 };

// The bits of |x|, the draws' view of an operand (the same for x and -x).
template <class T> std::uint64_t magnitude_bits(T x) {
  using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  Bits bits;
  std::memcpy(&bits, &x, sizeof bits);
  return std::uint64_t(bits & (Bits(-1) >> 1));
}
// The draw of a commutative operation: the operands' magnitudes in either order.
template <class T> double commutative_draw(const RoundingStream& stream, std::uint64_t op, T x, T y) {
  const std::uint64_t a = magnitude_bits(x), b = magnitude_bits(y);
  return a < b ? stream.draw(op, a, b) : stream.draw(op, b, a);
}

// The neighbour of a finite r on the side of e != 0: one step of r's bits, up in magnitude
// when e has r's sign, down otherwise (0's neighbours are the smallest subnormals).
template <class T> inline T neighbour_towards(T r, double e) {
  using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  if (r == 0) return e > 0 ? std::numeric_limits<T>::denorm_min() : -std::numeric_limits<T>::denorm_min();
  Bits bits;
  std::memcpy(&bits, &r, sizeof bits);
  bits = (e > 0) == (r > 0) ? bits + 1 : bits - 1;
  T out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}

// r = RN(x) and e ~ x - r: r or its neighbour towards e, with probability |e| / gap of the
// neighbour, for the draw u. (A branch-free choice measured slower: bench/notes.md.)
template <class T> __attribute__((always_inline)) inline T round_at_random(T r, double e, double u) {
  if (e == 0 || !std::isfinite(r)) return r;  // exact (often: a field still at rest), or overflowed
  const T toward = neighbour_towards(r, e);
  const double gap = std::abs(double(toward) - double(r));  // adjacent values: exact, a power of two
  return u * gap < std::abs(e) ? toward : r;                // u < p, both sides exact for add and multiply
}

template <class T> struct Stochastic {
  T v{};

  constexpr Stochastic() = default;
  template <class U, class = std::enable_if_t<std::is_arithmetic_v<U>>>
  constexpr Stochastic(U x) : v(static_cast<T>(x)) {}  // NOLINT: a number is a number, rounded to T once

  explicit constexpr operator float() const { return float(v); }
  explicit constexpr operator double() const { return double(v); }
  explicit constexpr operator long double() const { return static_cast<long double>(v); }
  explicit constexpr operator int() const { return int(v); }
  explicit constexpr operator long() const { return long(v); }
  explicit constexpr operator long long() const { return static_cast<long long>(v); }

  friend Stochastic operator-(const Stochastic& x) { return Stochastic(-x.v); }
  friend Stochastic operator+(const Stochastic& x, const Stochastic& y) {
    const T s = x.v + y.v;
    RoundingStream& stream = rounding_stream;
    if (!stream.active) return Stochastic(s);
    const T z = s - x.v;
    const double e = double((x.v - (s - z)) + (y.v - z));  // Knuth's TwoSum
    return Stochastic(e == 0 ? s : round_at_random(s, e, commutative_draw(stream, kAdd, x.v, y.v)));
  }
  friend Stochastic operator-(const Stochastic& x, const Stochastic& y) { return x + Stochastic(-y.v); }
  friend Stochastic operator*(const Stochastic& x, const Stochastic& y) {
    const T p = x.v * y.v;
    RoundingStream& stream = rounding_stream;
    if (!stream.active) return Stochastic(p);
    const double e = double(std::fma(x.v, y.v, -p));  // x y - p is representable
    return Stochastic(e == 0 ? p : round_at_random(p, e, commutative_draw(stream, kMultiply, x.v, y.v)));
  }
  friend Stochastic operator/(const Stochastic& x, const Stochastic& y) {
    const T q = x.v / y.v;
    RoundingStream& stream = rounding_stream;
    if (!stream.active) return Stochastic(q);
    const T remainder = std::fma(-q, y.v, x.v);  // x - q y, representable
    if (remainder == 0) return Stochastic(q);
    return Stochastic(round_at_random(q, double(remainder) / double(y.v),
                                      stream.draw(kDivide, magnitude_bits(x.v), magnitude_bits(y.v))));
  }
  friend Stochastic sqrt(const Stochastic& x) {
    const T r = std::sqrt(x.v);
    RoundingStream& stream = rounding_stream;
    if (!stream.active) return Stochastic(r);
    const T remainder = std::fma(-r, r, x.v);  // x - r r, representable
    if (remainder == 0 || !(r > 0)) return Stochastic(r);
    return Stochastic(round_at_random(r, double(remainder) / (2.0 * double(r)), stream.draw(kSquareRoot, magnitude_bits(x.v), 0)));
  }
  friend Stochastic abs(const Stochastic& x) { return Stochastic(std::abs(x.v)); }
  friend bool isfinite(const Stochastic& x) { return std::isfinite(x.v); }

  Stochastic& operator+=(const Stochastic& y) { return *this = *this + y; }
  Stochastic& operator-=(const Stochastic& y) { return *this = *this - y; }
  Stochastic& operator*=(const Stochastic& y) { return *this = *this * y; }
  Stochastic& operator/=(const Stochastic& y) { return *this = *this / y; }

  friend bool operator==(const Stochastic& x, const Stochastic& y) { return x.v == y.v; }
  friend bool operator!=(const Stochastic& x, const Stochastic& y) { return x.v != y.v; }
  friend bool operator<(const Stochastic& x, const Stochastic& y) { return x.v < y.v; }
  friend bool operator>(const Stochastic& x, const Stochastic& y) { return x.v > y.v; }
  friend bool operator<=(const Stochastic& x, const Stochastic& y) { return x.v <= y.v; }
  friend bool operator>=(const Stochastic& x, const Stochastic& y) { return x.v >= y.v; }
};

template <class S> struct IsStochastic : std::false_type {};
template <class T> struct IsStochastic<Stochastic<T>> : std::true_type {};
template <class S> constexpr bool is_stochastic = IsStochastic<S>::value;

// A site's stream for the scope of this object, then the enclosing one again (a bond's site
// inside its node's). For round-to-nearest scalars it is nothing.
template <class S> struct RoundingSite {
  RoundingSite(const RoundingClock&, std::uint64_t, std::uint64_t, RoundingSiteKind) {}
};
template <class T> struct RoundingSite<Stochastic<T>> {
  RoundingSite(const RoundingClock& clock, std::uint64_t a, std::uint64_t b, RoundingSiteKind kind)
      : saved_(rounding_stream) {
    rounding_stream = {rounding_key(clock, a, b, kind), true};
  }
  ~RoundingSite() { rounding_stream = saved_; }
  RoundingSite(const RoundingSite&) = delete;
  RoundingSite& operator=(const RoundingSite&) = delete;

 private:
  RoundingStream saved_;
};

// Round to nearest for the scope of this object (a diagnostic computed inside a site).
template <class S> struct RoundToNearest {
  RoundToNearest() {}
};
template <class T> struct RoundToNearest<Stochastic<T>> {
  RoundToNearest() : saved_(rounding_stream) { rounding_stream.active = false; }
  ~RoundToNearest() { rounding_stream = saved_; }
  RoundToNearest(const RoundToNearest&) = delete;
  RoundToNearest& operator=(const RoundToNearest&) = delete;

 private:
  RoundingStream saved_;
};

// A node's own operations (its sums and a = F / rho, or its kick and drift): the site of the node twice.
template <class S> RoundingSite<S> node_rounding_site(const RoundingClock& clock, std::int64_t n, RoundingSiteKind kind) {
  return RoundingSite<S>(clock, std::uint64_t(n), std::uint64_t(n), kind);
}

// A bond's evaluation is the site of its two ends, lower first, so that both ends (the
// reference kernel evaluates it at each) draw the same and get negated terms.
template <class S> RoundingSite<S> bond_rounding_site(const RoundingClock& clock, std::int64_t n, std::int64_t m) {
  return RoundingSite<S>(clock, std::uint64_t(n < m ? n : m), std::uint64_t(n < m ? m : n), RoundingSiteKind::Bond);
}

}  // namespace brittle

template <class T> class std::numeric_limits<brittle::Stochastic<T>> : public std::numeric_limits<T> {
 public:
  static constexpr brittle::Stochastic<T> epsilon() { return std::numeric_limits<T>::epsilon(); }
  static constexpr brittle::Stochastic<T> max() { return std::numeric_limits<T>::max(); }
  static constexpr brittle::Stochastic<T> min() { return std::numeric_limits<T>::min(); }
  static constexpr brittle::Stochastic<T> lowest() { return std::numeric_limits<T>::lowest(); }
  static constexpr brittle::Stochastic<T> infinity() { return std::numeric_limits<T>::infinity(); }
  static constexpr brittle::Stochastic<T> quiet_NaN() { return std::numeric_limits<T>::quiet_NaN(); }
};
