#pragma once
// numerics.rounding = stochastic: float and double whose operations round at random.
//
// Each add, subtract, multiply, divide and square root of a Stochastic<T> computes the
// round-to-nearest result r and the residual e = exact - r (exact for add, subtract and multiply
// by the error-free transformations; for divide and square root the exact remainder divided in
// T, so the probability below is right to within T's half-ulp). It returns the neighbour r' of
// r on the side of e with probability p = |e| / |r' - r| and r otherwise. That is Verrou's
// "average" mode (stochastic rounding proportional to the distance), not CADNA's CESTAC, which
// picks up or down with probability 1/2: with p proportional to the distance each operation is
// unbiased (its expected result is the exact one), exact results stay exact (e = 0), and the
// spread it produces is the one of round-off's size, not twice it. The choice is made from the
// same uniform draw u for x and -x (u < p), so rounding is odd-symmetric: x - y and y - x give
// negated bits with the same draw.
//
// The draws are counter-based: a site (the seed, the time index, two node numbers and what is
// computed there) has a 64-bit key (SplitMix64's output function: Steele, Lea and Flood, "Fast
// splittable pseudorandom number generators", OOPSLA 2014), and an operation's draw is a
// two-multiply hash of the key, the operation and its operands' magnitudes, unordered for the
// commutative add and multiply. So the draws depend neither on threads, ranks or the order in
// which sites run, nor on the order in which a compiler evaluates the operands of an
// expression; x - y and y - x, and an end's bond evaluation and the other end's on negated
// operands, draw the same. A run's bits depend on the seed alone. Outside a site (set-up,
// loads, damage, diagnostics) the operations round to nearest.
//
// The arithmetic of one rounding is written once, for a scalar (W = 1) and for W lanes of GCC
// vectors (kernel/stochastic_pack.hpp), so each lane computes the scalar's bits: only IEEE
// operations, integer operations on the bits, and selections.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

// The rounding's functions are small and run once per operation: always inlined, so a pack's
// lanes stay in registers (an outlined operator passes them through memory).
#define BRITTLE_ROUNDING_INLINE inline __attribute__((always_inline))

namespace brittle {

// SplitMix64's output function: a bijection of 64-bit words whose outputs pass BigCrush for
// consecutive inputs spaced by the golden gamma. For a 64-bit word or a vector of them.
constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ull;
constexpr std::uint64_t kMixMultiplier1 = 0xbf58476d1ce4e5b9ull, kMixMultiplier2 = 0x94d049bb133111ebull;
template <class K> constexpr K mix64(K z) {
  z = (z ^ (z >> 30)) * kMixMultiplier1;
  z = (z ^ (z >> 27)) * kMixMultiplier2;
  return z ^ (z >> 31);
}

// What a site computes: its operations draw with a key of their own.
enum class RoundingSiteKind : std::uint64_t { Bond = 1, NodeSum = 2, KickDrift = 3, Kick = 4 };

// The run's seed and the time index of the state being computed (a(n) is computed at index n;
// the kick and drift of step n -> n + 1 at index n, its closing kick at n + 1).
struct RoundingClock {
  std::uint64_t seed = 0;
  std::int64_t index = 0;
};

// The key shared by the sites of one kind at one time index (computed once per loop).
struct RoundingKind {
  std::uint64_t key;
  constexpr RoundingKind(const RoundingClock& clock, RoundingSiteKind kind)
      : key(mix64(mix64(mix64(clock.seed + kGoldenGamma) ^ std::uint64_t(clock.index)) ^ std::uint64_t(kind))) {}
};
// A site's name: its two node numbers a <= b, each below 2^32 (grids are far smaller), as one word.
constexpr std::uint64_t rounding_site_word(std::uint64_t a, std::uint64_t b) { return (a << 32) | b; }
constexpr std::uint64_t rounding_key(const RoundingKind& kind, std::uint64_t a, std::uint64_t b) {
  return mix64(kind.key ^ rounding_site_word(a, b));
}

// The words of T's bits, and the draws' constants for them. A site's 64-bit key is folded to
// 32 bits for float.
template <class T> using RoundingWord = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
template <class Word> struct DrawConstants;
template <> struct DrawConstants<std::uint64_t> {
  static constexpr std::uint64_t gamma = kGoldenGamma, m1 = kMixMultiplier1, m2 = kMixMultiplier2;  // SplitMix64's
  static constexpr int half = 32, unit_shift = 12;              // u: the top 52 bits
  static constexpr std::uint64_t one = 0x3ff0000000000000ull;  // 1.0's bits
};
template <> struct DrawConstants<std::uint32_t> {  // the multipliers of Wellons' "lowbias32"
  static constexpr std::uint32_t gamma = 0x9e3779b9u, m1 = 0x7feb352du, m2 = 0x846ca68bu;
  static constexpr int half = 16, unit_shift = 9;  // u: the top 23 bits
  static constexpr std::uint32_t one = 0x3f800000u;
};
template <class T> constexpr RoundingWord<T> fold_key(std::uint64_t key) {
  if constexpr (sizeof(T) == 8) return key;
  else return std::uint32_t(key ^ (key >> 32));
}

enum RoundingOperation : unsigned { kAdd = 1, kMultiply = 2, kDivide = 3, kSquareRoot = 4 };

// W lanes of T: the scalar itself (W = 1) or a GCC vector, with the bits as words.
template <class T, int W> struct RoundingLanes {
  typedef T F __attribute__((vector_size(sizeof(T) * W)));
  typedef RoundingWord<T> U __attribute__((vector_size(sizeof(T) * W)));
  typedef std::make_signed_t<RoundingWord<T>> I __attribute__((vector_size(sizeof(T) * W)));
  BRITTLE_ROUNDING_INLINE static U bits(F x) { return (U)x; }
  BRITTLE_ROUNDING_INLINE static F from_bits(U b) { return (F)b; }
};
template <class T> struct RoundingLanes<T, 1> {
  using F = T;
  using U = RoundingWord<T>;
  using I = std::make_signed_t<U>;
  BRITTLE_ROUNDING_INLINE static U bits(F x) {
    U b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  }
  BRITTLE_ROUNDING_INLINE static F from_bits(U b) {
    F x;
    std::memcpy(&x, &b, sizeof x);
    return x;
  }
};

// One operation's rounding, for the lanes L (RoundingLanes plus multiply_subtract(a, b, c), a b - c
// rounded once, and square_root, both correctly rounded).
template <class T, class L> struct RandomRounding {
  using F = typename L::F;
  using U = typename L::U;
  using I = typename L::I;  // per lane: all ones to round at random, 0 to keep r (kernel/stochastic_pack.hpp)
  using Word = RoundingWord<T>;
  using C = DrawConstants<Word>;
  static constexpr Word kSign = Word(1) << (8 * sizeof(T) - 1);

  BRITTLE_ROUNDING_INLINE static U magnitude_bits(F x) { return L::bits(x) & Word(~kSign); }
  BRITTLE_ROUNDING_INLINE static F magnitude(F x) { return L::from_bits(magnitude_bits(x)); }

  // Operation `op`'s draw at the site `key` on operand magnitudes lo, hi: a word whose top bits
  // are uniform.
  BRITTLE_ROUNDING_INLINE static U draw(U key, unsigned op, U lo, U hi) {
    U h = (lo ^ (key + Word(op * C::gamma))) * C::m1;
    h ^= hi;
    h ^= h >> C::half;
    return h * C::m2;
  }
  // The draw of a commutative operation: the operands' magnitudes in either order.
  BRITTLE_ROUNDING_INLINE static U commutative_draw(U key, unsigned op, F x, F y) {
    const U a = magnitude_bits(x), b = magnitude_bits(y);
    return a < b ? draw(key, op, a, b) : draw(key, op, b, a);
  }

  // r = RN(x), e ~ x - r: r, or its neighbour r' on e's side when u |r' - r| < |e|, u the draw
  // as a number in [0, 1). r' is one step of r's bits, up in magnitude when e has r's sign, down
  // otherwise; adjacent values' gap is exact. e = 0 keeps r. So does a non-finite r, whose gap
  // is inf or NaN (u gap < |e| is then false), and an r' that would overflow (gap inf). r = 0
  // comes only with e = 0 (a sum or a product that rounds to 0 is exact or has e = RN(x y) = 0,
  // a quotient's e is RN(x / y) = 0) or e = NaN (the square root of 0), so 0 needs no rule of
  // its own.
  BRITTLE_ROUNDING_INLINE static F round_at_random(F r, F e, U h, I on) {
    const U rb = L::bits(r);
    const U step = U(I(rb ^ L::bits(e)) >> (8 * sizeof(T) - 1)) | 1;  // +1, or -1 when e and r differ in sign
    const F toward = L::from_bits(rb + step);
    const F u = L::from_bits((h >> C::unit_shift) | C::one) - T(1);
    return ((u * magnitude(toward - r) < magnitude(e)) & on) ? toward : r;
  }

  BRITTLE_ROUNDING_INLINE static F add(F x, F y, U key, I on = I(-1)) {
    const F s = x + y, z = s - x;
    const F e = (x - (s - z)) + (y - z);  // Knuth's TwoSum
    return round_at_random(s, e, commutative_draw(key, kAdd, x, y), on);
  }
  BRITTLE_ROUNDING_INLINE static F multiply(F x, F y, U key, I on = I(-1)) {
    const F p = x * y;
    return round_at_random(p, L::multiply_subtract(x, y, p), commutative_draw(key, kMultiply, x, y), on);  // x y - p is representable
  }
  BRITTLE_ROUNDING_INLINE static F divide(F x, F y, U key, I on = I(-1)) {
    const F q = x / y;
    const F remainder = -L::multiply_subtract(q, y, x);  // x - q y, representable
    return round_at_random(q, remainder / y, draw(key, kDivide, magnitude_bits(x), magnitude_bits(y)), on);
  }
  BRITTLE_ROUNDING_INLINE static F square_root(F x, U key, I on = I(-1)) {
    const F r = L::square_root(x);
    const F remainder = -L::multiply_subtract(r, r, x);  // x - r r, representable
    return round_at_random(r, remainder / (r + r), draw(key, kSquareRoot, magnitude_bits(x), U{}), on);
  }
};

template <class T> struct ScalarRoundingLanes : RoundingLanes<T, 1> {
  BRITTLE_ROUNDING_INLINE static T multiply_subtract(T a, T b, T c) { return std::fma(a, b, -c); }
  BRITTLE_ROUNDING_INLINE static T square_root(T x) { return std::sqrt(x); }
};

// The calling thread's site: off outside one. One lane's key, and a pack's (kernel/stochastic_pack.hpp):
// its lanes' keys, each folded to T's words, and whether they round at random as a mask of
// all-ones or zero words (so that a pack's operation needs no branch).
struct RoundingStream {
  std::uint64_t key = 0;
  bool active = false;
};
inline thread_local RoundingStream rounding_stream;
struct alignas(64) LaneRoundingStream {
  unsigned char keys[64];
  unsigned char on[64];
};
inline thread_local LaneRoundingStream lane_rounding_stream;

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

  using Rounding = RandomRounding<T, ScalarRoundingLanes<T>>;
  BRITTLE_ROUNDING_INLINE friend Stochastic operator-(const Stochastic& x) { return Stochastic(-x.v); }
  BRITTLE_ROUNDING_INLINE friend Stochastic operator+(const Stochastic& x, const Stochastic& y) {
    const RoundingStream& stream = rounding_stream;
    return Stochastic(stream.active ? Rounding::add(x.v, y.v, fold_key<T>(stream.key)) : x.v + y.v);
  }
  BRITTLE_ROUNDING_INLINE friend Stochastic operator-(const Stochastic& x, const Stochastic& y) { return x + Stochastic(-y.v); }
  BRITTLE_ROUNDING_INLINE friend Stochastic operator*(const Stochastic& x, const Stochastic& y) {
    const RoundingStream& stream = rounding_stream;
    return Stochastic(stream.active ? Rounding::multiply(x.v, y.v, fold_key<T>(stream.key)) : x.v * y.v);
  }
  BRITTLE_ROUNDING_INLINE friend Stochastic operator/(const Stochastic& x, const Stochastic& y) {
    const RoundingStream& stream = rounding_stream;
    return Stochastic(stream.active ? Rounding::divide(x.v, y.v, fold_key<T>(stream.key)) : x.v / y.v);
  }
  BRITTLE_ROUNDING_INLINE friend Stochastic sqrt(const Stochastic& x) {
    const RoundingStream& stream = rounding_stream;
    return Stochastic(stream.active ? Rounding::square_root(x.v, fold_key<T>(stream.key)) : std::sqrt(x.v));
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

// The keys of W lanes' sites (a0 + l, b0 + l), l = 0 .. W - 1, folded to T's words, into `out`:
// the scalar keys of rounding_key, as many lanes at a time as 64-bit words fill the pack's
// register (a wider vector would be passed outside the instruction set's registers).
template <class T, int W>
BRITTLE_ROUNDING_INLINE void lane_rounding_keys_of(const RoundingKind& kind, std::uint64_t a0, std::uint64_t b0, unsigned char* out) {
  constexpr int chunk = W * int(sizeof(T)) / 8 > 1 ? W * int(sizeof(T)) / 8 : 1;
  using K = typename RoundingLanes<double, chunk>::U;  // chunk 64-bit words
  using Folded = typename RoundingLanes<T, chunk>::U;
  const std::uint64_t word0 = rounding_site_word(a0, b0);
  for (int c = 0; c < W; c += chunk) {
    K word;
    for (int l = 0; l < chunk; ++l) word[l] = word0 + std::uint64_t(c + l) * rounding_site_word(1, 1);
    const K key = mix64(word ^ kind.key);
    Folded folded;
    if constexpr (sizeof(T) == 8) folded = key;
    else folded = __builtin_convertvector(key ^ (key >> 32), Folded);
    std::memcpy(out + c * sizeof(T), &folded, sizeof folded);
  }
}

// A site's stream for the scope of this object, then the enclosing one again (a bond's site
// inside its node's): one lane's key (W = 1) or a pack's lanes' keys. For round-to-nearest
// scalars it is nothing.
template <class S, int W = 1> struct RoundingSite {
  RoundingSite(const RoundingKind&, std::uint64_t, std::uint64_t) {}
};
template <class T> struct RoundingSite<Stochastic<T>, 1> {
  BRITTLE_ROUNDING_INLINE RoundingSite(const RoundingKind& kind, std::uint64_t a, std::uint64_t b) : saved_(rounding_stream) {
    rounding_stream = {rounding_key(kind, a, b), true};
  }
  BRITTLE_ROUNDING_INLINE ~RoundingSite() { rounding_stream = saved_; }
  RoundingSite(const RoundingSite&) = delete;
  RoundingSite& operator=(const RoundingSite&) = delete;

 private:
  RoundingStream saved_;
};
template <class T, int W> struct RoundingSite<Stochastic<T>, W> {
  static_assert(W * sizeof(T) <= sizeof(LaneRoundingStream::keys), "a pack's keys fit the lanes' buffer");
  // Lane l is the site (a + l, b + l).
  BRITTLE_ROUNDING_INLINE RoundingSite(const RoundingKind& kind, std::uint64_t a, std::uint64_t b)
      : saved_(lane_rounding_stream) {
    lane_rounding_keys_of<T, W>(kind, a, b, lane_rounding_stream.keys);
    std::memset(lane_rounding_stream.on, 0xff, sizeof lane_rounding_stream.on);
  }
  BRITTLE_ROUNDING_INLINE ~RoundingSite() { lane_rounding_stream = saved_; }
  RoundingSite(const RoundingSite&) = delete;
  RoundingSite& operator=(const RoundingSite&) = delete;

 private:
  LaneRoundingStream saved_;
};

// Round to nearest for the scope of this object (a diagnostic computed inside a site).
template <class S> struct RoundToNearest {
  RoundToNearest() {}
};
template <class T> struct RoundToNearest<Stochastic<T>> {
  BRITTLE_ROUNDING_INLINE RoundToNearest() : saved_(rounding_stream.active) {
    std::memcpy(saved_on_, lane_rounding_stream.on, sizeof saved_on_);
    rounding_stream.active = false;
    std::memset(lane_rounding_stream.on, 0, sizeof lane_rounding_stream.on);
  }
  BRITTLE_ROUNDING_INLINE ~RoundToNearest() {
    rounding_stream.active = saved_;
    std::memcpy(lane_rounding_stream.on, saved_on_, sizeof saved_on_);
  }
  RoundToNearest(const RoundToNearest&) = delete;
  RoundToNearest& operator=(const RoundToNearest&) = delete;

 private:
  bool saved_;
  alignas(64) unsigned char saved_on_[64];
};

// A node's own operations (its sums and a = F / rho, or its kick and drift): the site of the
// node twice (lanes: nodes n .. n + W - 1).
template <class S, int W = 1>
BRITTLE_ROUNDING_INLINE RoundingSite<S, W> node_rounding_site(const RoundingKind& kind, std::int64_t n) {
  return RoundingSite<S, W>(kind, std::uint64_t(n), std::uint64_t(n));
}

// A bond's evaluation (`kind` of RoundingSiteKind::Bond) is the site of its two ends, lower
// first, so that both ends (the reference kernel evaluates it at each) draw the same and get
// negated terms. Lanes: the bonds (n + l, m + l), whose order is the same in every lane.
template <class S, int W = 1>
BRITTLE_ROUNDING_INLINE RoundingSite<S, W> bond_rounding_site(const RoundingKind& kind, std::int64_t n, std::int64_t m) {
  return RoundingSite<S, W>(kind, std::uint64_t(n < m ? n : m), std::uint64_t(n < m ? m : n));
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
