#pragma once
// The five arithmetics a run can use, and what the rest of the code needs to know about each.
#include <boost/multiprecision/float128.hpp>

#include "core/double_double.hpp"
#include "core/name_table.hpp"
#include "core/stochastic_rounding.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace brittle {

using float128 = boost::multiprecision::float128;

enum class ScalarKind { Float, Double, LongDouble, Float128, DoubleDouble };

template <class S> struct ScalarTraits;

template <> struct ScalarTraits<float> {
  static constexpr ScalarKind kind = ScalarKind::Float;
  static constexpr int mantissa_bits = 24;
  static constexpr int significant_bytes = 4;  // bytes that carry the value (hashes use only these)
};
template <> struct ScalarTraits<double> {
  static constexpr ScalarKind kind = ScalarKind::Double;
  static constexpr int mantissa_bits = 53;
  static constexpr int significant_bytes = 8;
};
template <> struct ScalarTraits<long double> {
  static constexpr ScalarKind kind = ScalarKind::LongDouble;
  static constexpr int mantissa_bits = 64;   // x87 extended on x86-64; checked by a test
  static constexpr int significant_bytes = 10;  // the other 6 bytes of the 16 are padding, not data
};
template <> struct ScalarTraits<float128> {
  static constexpr ScalarKind kind = ScalarKind::Float128;
  static constexpr int mantissa_bits = 113;
  static constexpr int significant_bytes = 16;
};

// Double-double (core/double_double.hpp): a value is an unevaluated sum hi + lo of two doubles
// with |lo| <= ulp(hi) / 2, about 106 bits, whose operations are fixed sequences of correctly
// rounded double operations, so its results are as deterministic as double's.
template <> struct ScalarTraits<DoubleDouble> {
  static constexpr ScalarKind kind = ScalarKind::DoubleDouble;
  static constexpr int mantissa_bits = 106;     // 53 + 53; the operations' bounds are 3 to 15 u^2, u = 2^-53
  static constexpr int significant_bytes = 16;  // hi and lo, both hashed: the full bits
};

// numerics.rounding = stochastic (core/stochastic_rounding.hpp): the same kind, bits and names
// as T; only the rounding of the bond law's and the integrator's operations differs.
template <class T> struct ScalarTraits<Stochastic<T>> : ScalarTraits<T> {};

// The type every diagnostic (energies, divergences) of a run is computed in: its own or wider.
template <class S> struct WideOf { using type = long double; };
template <> struct WideOf<long double> { using type = float128; };
template <> struct WideOf<float128> { using type = float128; };
template <> struct WideOf<DoubleDouble> { using type = DoubleDouble; };  // its own 106 bits: wider than long double
template <class S> using Wide = typename WideOf<S>::type;

// numerics.scalar's names, the ones summaries, reports and bench/ use.
const NameTable<ScalarKind>& scalar_names();
const char* scalar_name(ScalarKind kind);
template <class S> const char* scalar_name() { return scalar_name(ScalarTraits<S>::kind); }
// The significand bits of the kind (ScalarTraits<S>::mantissa_bits).
int mantissa_bits(ScalarKind kind);
bool parse_scalar(const std::string& text, ScalarKind& kind);

// f(ScalarType<S>{}) for the kind's type S: the one switch from a run-time kind to the
// compiled arithmetic.
template <class S> struct ScalarType {
  using type = S;
};
template <class F> decltype(auto) visit_scalar(ScalarKind kind, F&& f) {
  switch (kind) {
    case ScalarKind::Float: return f(ScalarType<float>{});
    case ScalarKind::Double: return f(ScalarType<double>{});
    case ScalarKind::LongDouble: return f(ScalarType<long double>{});
    case ScalarKind::Float128: return f(ScalarType<float128>{});
    case ScalarKind::DoubleDouble: return f(ScalarType<DoubleDouble>{});
  }
  throw std::logic_error("a scalar kind missing from visit_scalar");
}

// numerics.rounding: every operation rounded to nearest (IEEE 754's default), or the bond law's
// and the integrator's at random (core/stochastic_rounding.hpp; float and double).
enum class RoundingMode { Nearest, Stochastic };
const NameTable<RoundingMode>& rounding_names();

// f(ScalarType<S>{}) for the run's arithmetic: the kind's type, or its stochastic twin.
template <class F> decltype(auto) visit_arithmetic(ScalarKind kind, RoundingMode rounding, F&& f) {
  if (rounding == RoundingMode::Stochastic) {
    if (kind == ScalarKind::Float) return f(ScalarType<Stochastic<float>>{});
    if (kind == ScalarKind::Double) return f(ScalarType<Stochastic<double>>{});
    throw std::logic_error("stochastic rounding is compiled for float and double only");
  }
  return visit_scalar(kind, std::forward<F>(f));
}

template <class S> double to_double(const S& x) { return static_cast<double>(x); }  // DoubleDouble: hi + lo

// A value in float128, exactly for float, double and long double; a double-double's hi + lo
// rounded once to 113 bits (exact unless lo lies more than 60 bits below hi).
template <class S> float128 to_float128(const S& x) { return float128(x); }
inline float128 to_float128(const DoubleDouble& x) { return float128(x.hi) + float128(x.lo); }
template <class T> float128 to_float128(const Stochastic<T>& x) { return float128(x.v); }

// Raw little-endian bytes that carry the value (no padding), for hashing state.
template <class S> void append_value_bytes(std::vector<std::uint8_t>& out, const S& x) {
  unsigned char raw[sizeof(S)];
  std::memcpy(raw, &x, sizeof(S));
  out.insert(out.end(), raw, raw + ScalarTraits<S>::significant_bytes);
}

// Calls X(S) for every scalar the engine is compiled for: the one list that the explicit
// instantiations (run/, io/) expand, so a new scalar is added here once.
#define BRITTLE_FOR_EACH_SCALAR(X) \
  X(float) X(double) X(long double) X(float128) X(DoubleDouble) X(Stochastic<float>) X(Stochastic<double>)

// sqrt, abs and friends for every scalar (std:: for the built-ins, Boost for float128).
using std::abs;
using std::sqrt;
using boost::multiprecision::abs;
using boost::multiprecision::sqrt;

}  // namespace brittle
