#pragma once
// Lanes for the fast kernel: a pack of W neighbouring nodes of one grid row, computed together.
// With AVX-512 a pack is 8 doubles or 16 floats, with AVX2 (and no AVX-512) 4 doubles or 8
// floats; double-doubles take the double pack's width (as a pack of his and one of los), and
// Stochastic<T> T's (kernel/stochastic_pack.hpp); otherwise (long double, float128, or a build
// for neither) it is one scalar. Only correctly rounded IEEE operations are used (add, sub, mul,
// div, sqrt, compare, select, negate, abs, min as `a < b ? a : b`, and for double-double and
// stochastic rounding the explicit fused a b - p whose result is exact), with integer operations
// on the bits for stochastic rounding's draws: no contracted multiply-add, no reciprocal or
// square-root approximations. (The packs rebuild |xi| from integer steps of its bit pattern,
// exactly: stencil_geometry.hpp.) Every lane therefore computes exactly what the scalar code computes, and
// results do not depend on W (nor on BRITTLE_NATIVE or the instruction set).
#include "core/scalar.hpp"
#include "core/summation.hpp"
#include "model/bond_law.hpp"  // ScalarLanes

#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
#include <immintrin.h>
#define BRITTLE_SIMD_AVX512 1
#elif defined(__AVX2__)
#include <immintrin.h>
#define BRITTLE_SIMD_AVX2 1
#endif

// Keeps the per-bond arithmetic inside the pack loop (GCC otherwise outlines some of it).
#define BRITTLE_ALWAYS_INLINE inline __attribute__((always_inline))

namespace brittle::simd {

// One lane (the generic case). Operators +, -, *, / of V are the scalar's own.
template <class S> struct Pack : ScalarLanes<S> {  // V = S, M = bool; minimum, greater, select
  using typename ScalarLanes<S>::V;
  using typename ScalarLanes<S>::M;
  static constexpr int width = 1;
  using Words = std::uint32_t;    // 32 bond bits per lane
  static constexpr const char* isa = "scalar";
  static constexpr bool has_length_steps = false;  // reads |xi| as S (stencil_geometry.hpp)

  static V zero() { return S(0); }
  static V broadcast(const S& x) { return x; }
  static V load(const S* p) { return *p; }
  // Lanes [lo, hi) read from p, the others zero (never read): for rows' ends.
  static V load_lanes(const S* p, int lo, int hi) { return lo <= 0 && hi > 0 ? *p : S(0); }
  static void store(S* p, const V& v) { *p = v; }
  static void store_lanes(S* p, const V& v, int count) {
    if (count > 0) *p = v;
  }
  static V square_root(const V& x) { return sqrt(x); }
  // The rounding error a + b - t of t = a + b, exactly (see LaneSum<P, Kahan>): KahanSum's rule.
  static V addition_error(const V& a, const V& b, const V& t) { return abs(a) >= abs(b) ? (a - t) + b : (b - t) + a; }
  // The rounding error a - b - t of t = a - b (LaneSum<P, Kahan>::add_negated).
  static V subtraction_error(const V& a, const V& b, const V& t) { return addition_error(a, -b, t); }
  static M none() { return false; }
  static M both(M a, M b) { return a && b; }
  static M either(M a, M b) { return a || b; }
  static M but_not(M a, M b) { return a && !b; }
  static bool any(M m) { return m; }
  static unsigned lane_bits(M m) { return m ? 1u : 0u; }
  static Words load_words(const std::uint32_t* p, int count) { return count > 0 ? *p : 0u; }
  static M test_mask(const Words& w, std::uint32_t mask) { return (w & mask) != 0; }
};

#ifdef BRITTLE_SIMD_AVX512
// Whether AVX-512 packs read |xi| as 16-bit steps, as AVX2 packs do (the same bits either way;
// a compile-time switch so bench/ab_builds.py can pair the two builds: bench/notes.md).
#ifndef BRITTLE_AVX512_LENGTH_STEPS
#define BRITTLE_AVX512_LENGTH_STEPS true
#endif
inline unsigned lane_range(int lo, int hi, int width) {
  if (lo < 0) lo = 0;
  if (hi > width) hi = width;
  if (hi <= lo) return 0u;
  return ((hi - lo == 32 ? 0u : (1u << (hi - lo))) - 1u) << lo;
}

template <> struct Pack<double> {
  static constexpr int width = 8;
  using V = __m512d;
  using M = __mmask8;
  using Words = __m256i;
  static constexpr const char* isa = "avx512";
  static constexpr bool has_length_steps = BRITTLE_AVX512_LENGTH_STEPS;

  static V zero() { return _mm512_setzero_pd(); }
  static V broadcast(double x) { return _mm512_set1_pd(x); }
  static V load(const double* p) { return _mm512_loadu_pd(p); }
  // Eight |xi| from their 16-bit steps and the row's base bit pattern (stencil_geometry.hpp).
  static V from_steps(const std::int16_t* steps, std::int64_t base) {
    // The zero-masked form with every lane on is VPMOVSXWQ itself; the plain intrinsic trips GCC
    // 12's -Wmaybe-uninitialized on its internal _mm512_undefined_epi32() (as square_root below).
    const __m512i step = _mm512_maskz_cvtepi16_epi64(__mmask8(0xFF), _mm_loadu_si128(reinterpret_cast<const __m128i*>(steps)));
    return _mm512_castsi512_pd(_mm512_add_epi64(step, _mm512_set1_epi64(base)));
  }
  static V load_lanes(const double* p, int lo, int hi) {
    if (lo <= 0 && hi >= width) return _mm512_loadu_pd(p);
    return _mm512_maskz_loadu_pd(M(lane_range(lo, hi, width)), p);
  }
  static void store(double* p, V v) { _mm512_storeu_pd(p, v); }
  static void store_lanes(double* p, V v, int count) {
    if (count >= width) _mm512_storeu_pd(p, v);
    else _mm512_mask_storeu_pd(p, M(lane_range(0, count, width)), v);
  }
  // The masked form with all lanes on is VSQRTPD itself; the unmasked intrinsic trips GCC 12's
  // -Wmaybe-uninitialized on its internal _mm512_undefined_pd().
  static V square_root(V x) { return _mm512_mask_sqrt_pd(x, M(0xFF), x); }
  static V minimum(V a, V b) { return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ), b, a); }  // a < b ? a : b
  static M greater(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
  static M equal(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
  // a b - c rounded once: the error-free product of double-double (core/double_double.hpp).
  static V multiply_subtract(V a, V b, V c) { return _mm512_fmsub_pd(a, b, c); }
  // Eight pairs p[2k], p[2k + 1] as two packs (a double-double array's hi and lo), and back.
  static void load_pairs(const double* p, V& even, V& odd) {
    const V a = _mm512_loadu_pd(p), b = _mm512_loadu_pd(p + 8);
    even = _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), b);
    odd = _mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), b);
  }
  static void store_pairs(double* p, V even, V odd) {
    _mm512_storeu_pd(p, _mm512_permutex2var_pd(even, _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11), odd));
    _mm512_storeu_pd(p + 8, _mm512_permutex2var_pd(even, _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15), odd));
  }
  // VRANGEPD, "max absolute value" with the chosen operand's own sign (imm 0b0111): an exact
  // selection, no arithmetic.
  static V larger_magnitude(V a, V b) { return _mm512_range_pd(a, b, 7); }
  // `one` is a or b bit for bit (larger_magnitude returns an operand unchanged), so a ^ b ^ one is
  // the other one: a single VPTERNLOGQ (truth table 0x96, three-way exclusive or).
  static V other_of(V a, V b, V one) {
    return _mm512_castsi512_pd(_mm512_ternarylogic_epi64(_mm512_castpd_si512(a), _mm512_castpd_si512(b),
                                                         _mm512_castpd_si512(one), 0x96));
  }
  // Fast2Sum, (big - t) + small, as KahanSum does it but without its branch (LaneSum<P, Kahan>).
  static V addition_error(V a, V b, V t) {
    const V big = larger_magnitude(a, b);
    return (big - t) + other_of(a, b, big);
  }
  static V subtraction_error(V a, V b, V t) { return addition_error(a, -b, t); }
  static V select(M m, V a, V b) { return _mm512_mask_blend_pd(m, b, a); }
  static M none() { return 0; }
  static M both(M a, M b) { return M(a & b); }
  static M either(M a, M b) { return M(a | b); }
  static M but_not(M a, M b) { return M(a & ~b); }
  static bool any(M m) { return m != 0; }
  static unsigned lane_bits(M m) { return m; }
  static Words load_words(const std::uint32_t* p, int count) {
    if (count >= width) return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    return _mm256_maskz_loadu_epi32(M(lane_range(0, count, width)), p);
  }
  static M test_mask(Words w, std::uint32_t mask) { return _mm256_test_epi32_mask(w, _mm256_set1_epi32(int(mask))); }
};

template <> struct Pack<float> {
  static constexpr int width = 16;
  using V = __m512;
  using M = __mmask16;
  using Words = __m512i;
  static constexpr const char* isa = "avx512";
  static constexpr bool has_length_steps = BRITTLE_AVX512_LENGTH_STEPS;

  static V zero() { return _mm512_setzero_ps(); }
  static V broadcast(float x) { return _mm512_set1_ps(x); }
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static V from_steps(const std::int16_t* steps, std::int64_t base) {  // see Pack<double>
    const __m512i step = _mm512_maskz_cvtepi16_epi32(__mmask16(0xFFFF), _mm256_loadu_si256(reinterpret_cast<const __m256i*>(steps)));
    return _mm512_castsi512_ps(_mm512_add_epi32(step, _mm512_set1_epi32(std::int32_t(base))));
  }
  static V load_lanes(const float* p, int lo, int hi) {
    if (lo <= 0 && hi >= width) return _mm512_loadu_ps(p);
    return _mm512_maskz_loadu_ps(M(lane_range(lo, hi, width)), p);
  }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  static void store_lanes(float* p, V v, int count) {
    if (count >= width) _mm512_storeu_ps(p, v);
    else _mm512_mask_storeu_ps(p, M(lane_range(0, count, width)), v);
  }
  static V square_root(V x) { return _mm512_mask_sqrt_ps(x, M(0xFFFF), x); }  // see Pack<double>
  static V minimum(V a, V b) { return _mm512_mask_blend_ps(_mm512_cmp_ps_mask(a, b, _CMP_LT_OQ), b, a); }  // a < b ? a : b
  static M greater(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
  static V multiply_subtract(V a, V b, V c) { return _mm512_fmsub_ps(a, b, c); }  // see Pack<double>
  static V larger_magnitude(V a, V b) { return _mm512_range_ps(a, b, 7); }  // see Pack<double>
  static V other_of(V a, V b, V one) {  // see Pack<double>
    return _mm512_castsi512_ps(_mm512_ternarylogic_epi32(_mm512_castps_si512(a), _mm512_castps_si512(b),
                                                         _mm512_castps_si512(one), 0x96));
  }
  static V addition_error(V a, V b, V t) {  // see Pack<double>
    const V big = larger_magnitude(a, b);
    return (big - t) + other_of(a, b, big);
  }
  static V subtraction_error(V a, V b, V t) { return addition_error(a, -b, t); }
  static V select(M m, V a, V b) { return _mm512_mask_blend_ps(m, b, a); }
  static M none() { return 0; }
  static M both(M a, M b) { return M(a & b); }
  static M either(M a, M b) { return M(a | b); }
  static M but_not(M a, M b) { return M(a & ~b); }
  static bool any(M m) { return m != 0; }
  static unsigned lane_bits(M m) { return m; }
  static Words load_words(const std::uint32_t* p, int count) {
    if (count >= width) return _mm512_loadu_si512(p);
    return _mm512_maskz_loadu_epi32(M(lane_range(0, count, width)), p);
  }
  static M test_mask(Words w, std::uint32_t mask) { return _mm512_test_epi32_mask(w, _mm512_set1_epi32(int(mask))); }
};
#endif

#ifdef BRITTLE_SIMD_AVX2
// AVX2 has no mask registers: a predicate M is a vector whose lanes are all ones (on) or all
// zeros (off), as compares produce them; blends and movemask read each lane's sign bit.
// Lanes [lo, hi) on, for 64-bit and 32-bit lanes.
inline __m256i lanes_on_64(int lo, int hi) {
  const __m256i index = _mm256_setr_epi64x(0, 1, 2, 3);
  return _mm256_andnot_si256(_mm256_cmpgt_epi64(_mm256_set1_epi64x(lo), index),
                             _mm256_cmpgt_epi64(_mm256_set1_epi64x(hi), index));
}
inline __m256i lanes_on_32(int lo, int hi) {
  const __m256i index = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  return _mm256_andnot_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(lo), index),
                             _mm256_cmpgt_epi32(_mm256_set1_epi32(hi), index));
}

template <> struct Pack<double> {
  static constexpr int width = 4;
  using V = __m256d;
  using M = __m256d;      // all-ones lanes on (see above)
  using Words = __m256i;  // each lane's 32 bond bits, zero-extended to the lane's 64
  static constexpr const char* isa = "avx2";
  static constexpr bool has_length_steps = true;

  static V zero() { return _mm256_setzero_pd(); }
  static V broadcast(double x) { return _mm256_set1_pd(x); }
  static V load(const double* p) { return _mm256_loadu_pd(p); }
  // Four |xi| from their 16-bit steps and the row's base bit pattern (stencil_geometry.hpp).
  static V from_steps(const std::int16_t* steps, std::int64_t base) {
    const __m256i step = _mm256_cvtepi16_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(steps)));
    return _mm256_castsi256_pd(_mm256_add_epi64(step, _mm256_set1_epi64x(base)));
  }
  // VMASKMOVPD neither reads nor faults on the lanes that are off, and zeroes them.
  static V load_lanes(const double* p, int lo, int hi) {
    if (lo <= 0 && hi >= width) return _mm256_loadu_pd(p);
    return _mm256_maskload_pd(p, lanes_on_64(lo, hi));
  }
  static void store(double* p, V v) { _mm256_storeu_pd(p, v); }
  static void store_lanes(double* p, V v, int count) {
    if (count >= width) _mm256_storeu_pd(p, v);
    else _mm256_maskstore_pd(p, lanes_on_64(0, count), v);
  }
  static V square_root(V x) { return _mm256_sqrt_pd(x); }
  static V minimum(V a, V b) { return _mm256_blendv_pd(b, a, _mm256_cmp_pd(a, b, _CMP_LT_OQ)); }  // a < b ? a : b
  static M greater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static M equal(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
#ifdef __FMA__
  // a b - c rounded once: the error-free product of double-double (core/double_double.hpp).
  static V multiply_subtract(V a, V b, V c) { return _mm256_fmsub_pd(a, b, c); }
#endif
  // Four pairs p[2k], p[2k + 1] as two packs (a double-double array's hi and lo), and back.
  static void load_pairs(const double* p, V& even, V& odd) {
    const V a = _mm256_loadu_pd(p), b = _mm256_loadu_pd(p + 4);     // e0 o0 e1 o1, e2 o2 e3 o3
    even = _mm256_permute4x64_pd(_mm256_unpacklo_pd(a, b), 0xD8);  // e0 e2 e1 e3 -> e0 e1 e2 e3
    odd = _mm256_permute4x64_pd(_mm256_unpackhi_pd(a, b), 0xD8);
  }
  static void store_pairs(double* p, V even, V odd) {
    const V e = _mm256_permute4x64_pd(even, 0xD8), o = _mm256_permute4x64_pd(odd, 0xD8);  // e0 e2 e1 e3
    _mm256_storeu_pd(p, _mm256_unpacklo_pd(e, o));      // e0 o0 e1 o1
    _mm256_storeu_pd(p + 4, _mm256_unpackhi_pd(e, o));  // e2 o2 e3 o3
  }
  // TwoSum (Knuth): five operations, none of them a selection. Without VRANGEPD and VPTERNLOGQ,
  // Fast2Sum takes seven: two magnitudes, a compare, two blends, its subtraction and addition
  // (LaneSum<P, Kahan>).
  static V addition_error(V a, V b, V t) {
    const V z = t - a;
    return (a - (t - z)) + (b - z);
  }
  // TwoSum of a + (-b) without the negation: its last term -b - z is -(b + z), exactly.
  static V subtraction_error(V a, V b, V t) {
    const V z = t - a;
    return (a - (t - z)) - (b + z);
  }
  static V select(M m, V a, V b) { return _mm256_blendv_pd(b, a, m); }
  static M none() { return _mm256_setzero_pd(); }
  static M both(M a, M b) { return _mm256_and_pd(a, b); }
  static M either(M a, M b) { return _mm256_or_pd(a, b); }
  static M but_not(M a, M b) { return _mm256_andnot_pd(b, a); }
  static bool any(M m) { return _mm256_movemask_pd(m) != 0; }
  static unsigned lane_bits(M m) { return unsigned(_mm256_movemask_pd(m)); }
  static Words load_words(const std::uint32_t* p, int count) {
    const __m128i* q = reinterpret_cast<const __m128i*>(p);
    if (count >= width) return _mm256_cvtepu32_epi64(_mm_loadu_si128(q));
    return _mm256_cvtepu32_epi64(_mm_maskload_epi32(reinterpret_cast<const int*>(p), _mm256_castsi256_si128(lanes_on_32(0, count))));
  }
  static M test_mask(Words w, std::uint32_t mask) {  // (w & mask) == mask: the one bit is set
    const __m256i m = _mm256_set1_epi64x(std::int64_t(mask));
    return _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(w, m), m));
  }
};

template <> struct Pack<float> {
  static constexpr int width = 8;
  using V = __m256;
  using M = __m256;       // all-ones lanes on (see above)
  using Words = __m256i;  // each lane's 32 bond bits
  static constexpr const char* isa = "avx2";
  static constexpr bool has_length_steps = true;

  static V zero() { return _mm256_setzero_ps(); }
  static V broadcast(float x) { return _mm256_set1_ps(x); }
  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static V from_steps(const std::int16_t* steps, std::int64_t base) {  // see Pack<double>
    const __m256i step = _mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(steps)));
    return _mm256_castsi256_ps(_mm256_add_epi32(step, _mm256_set1_epi32(std::int32_t(base))));
  }
  static V load_lanes(const float* p, int lo, int hi) {  // see Pack<double>
    if (lo <= 0 && hi >= width) return _mm256_loadu_ps(p);
    return _mm256_maskload_ps(p, lanes_on_32(lo, hi));
  }
  static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
  static void store_lanes(float* p, V v, int count) {
    if (count >= width) _mm256_storeu_ps(p, v);
    else _mm256_maskstore_ps(p, lanes_on_32(0, count), v);
  }
  static V square_root(V x) { return _mm256_sqrt_ps(x); }
  static V minimum(V a, V b) { return _mm256_blendv_ps(b, a, _mm256_cmp_ps(a, b, _CMP_LT_OQ)); }  // a < b ? a : b
  static M greater(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
#ifdef __FMA__
  static V multiply_subtract(V a, V b, V c) { return _mm256_fmsub_ps(a, b, c); }  // see Pack<double>
#endif
  static V addition_error(V a, V b, V t) {  // see Pack<double>
    const V z = t - a;
    return (a - (t - z)) + (b - z);
  }
  static V subtraction_error(V a, V b, V t) {  // see Pack<double>
    const V z = t - a;
    return (a - (t - z)) - (b + z);
  }
  static V select(M m, V a, V b) { return _mm256_blendv_ps(b, a, m); }
  static M none() { return _mm256_setzero_ps(); }
  static M both(M a, M b) { return _mm256_and_ps(a, b); }
  static M either(M a, M b) { return _mm256_or_ps(a, b); }
  static M but_not(M a, M b) { return _mm256_andnot_ps(b, a); }
  static bool any(M m) { return _mm256_movemask_ps(m) != 0; }
  static unsigned lane_bits(M m) { return unsigned(_mm256_movemask_ps(m)); }
  static Words load_words(const std::uint32_t* p, int count) {
    if (count >= width) return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    return _mm256_maskload_epi32(reinterpret_cast<const int*>(p), lanes_on_32(0, count));
  }
  static M test_mask(Words w, std::uint32_t mask) {  // see Pack<double>
    const __m256i m = _mm256_set1_epi32(int(mask));
    return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(w, m), m));
  }
};
#endif

// What a pack built on another pack PD of the same lanes (double-double's on double's,
// Stochastic<T>'s on T's) takes from it unchanged: the width, the predicates and the bond bits.
// And KahanSum's increment with its branch as a selection, |a| >= |b| ? (a - t) + b : (b - t) + a,
// in the derived pack's own operations (its select, greater and magnitude, and V's + and -).
template <class Derived, class PD> struct PackOn {
  static constexpr int width = PD::width;
  using M = typename PD::M;
  using Words = typename PD::Words;
  static constexpr const char* isa = PD::isa;
  BRITTLE_ALWAYS_INLINE static M none() { return PD::none(); }
  BRITTLE_ALWAYS_INLINE static M both(M a, M b) { return PD::both(a, b); }
  BRITTLE_ALWAYS_INLINE static M either(M a, M b) { return PD::either(a, b); }
  BRITTLE_ALWAYS_INLINE static M but_not(M a, M b) { return PD::but_not(a, b); }
  BRITTLE_ALWAYS_INLINE static bool any(M m) { return PD::any(m); }
  BRITTLE_ALWAYS_INLINE static unsigned lane_bits(M m) { return PD::lane_bits(m); }
  BRITTLE_ALWAYS_INLINE static Words load_words(const std::uint32_t* p, int count) { return PD::load_words(p, count); }
  BRITTLE_ALWAYS_INLINE static M test_mask(const Words& w, std::uint32_t mask) { return PD::test_mask(w, mask); }
  template <class V> BRITTLE_ALWAYS_INLINE static V addition_error(const V& a, const V& b, const V& t) {
    return Derived::select(Derived::greater(Derived::magnitude(b), Derived::magnitude(a)), (b - t) + a, (a - t) + b);
  }
  template <class V> BRITTLE_ALWAYS_INLINE static V subtraction_error(const V& a, const V& b, const V& t) {
    return addition_error(a, -b, t);
  }
};

#if defined(BRITTLE_SIMD_AVX512) || (defined(BRITTLE_SIMD_AVX2) && defined(__FMA__))
#define BRITTLE_SIMD_DOUBLE_DOUBLE 1
// Double-double lanes: a pack of his and a pack of los, on which core/double_double.hpp's
// algorithms run with the double pack's operations, so every lane computes the scalar's bits.
template <class PD> struct DoubleDoubleLanes : DoubleWordOperators<DoubleDoubleLanes<PD>, PD> {
  using D = typename PD::V;
  D hi, lo;
  DoubleDoubleLanes() = default;
  DoubleDoubleLanes(D h, D l) : hi(h), lo(l) {}
  static DoubleDoubleLanes from(const DoubleWord<D>& w) { return {w.hi, w.lo}; }
  DoubleWord<D> word() const { return {hi, lo}; }
};

// The pack of double-doubles over the double pack PD. Arrays of DoubleDouble are pairs hi, lo in
// memory, split into the two packs on load and joined on store.
template <class PD> struct DoubleDoublePack : PackOn<DoubleDoublePack<PD>, PD> {
  using Base = PackOn<DoubleDoublePack<PD>, PD>;
  using Base::width;
  using V = DoubleDoubleLanes<PD>;
  using M = typename Base::M;
  static constexpr bool has_length_steps = false;  // reads |xi| as DoubleDouble
  static_assert(sizeof(DoubleDouble) == 2 * sizeof(double), "a DoubleDouble is its two doubles");

  static V zero() { return {PD::zero(), PD::zero()}; }
  static V broadcast(const DoubleDouble& x) { return {PD::broadcast(x.hi), PD::broadcast(x.lo)}; }
  static V load(const DoubleDouble* p) {
    V v;
    PD::load_pairs(reinterpret_cast<const double*>(p), v.hi, v.lo);
    return v;
  }
  static V load_lanes(const DoubleDouble* p, int lo, int hi) {  // only lanes [lo, hi) are read
    if (lo <= 0 && hi >= width) return load(p);
    DoubleDouble part[width];
    for (int l = lo < 0 ? 0 : lo; l < (hi > width ? width : hi); ++l) part[l] = p[l];
    return load(part);
  }
  static void store(DoubleDouble* p, const V& v) { PD::store_pairs(reinterpret_cast<double*>(p), v.hi, v.lo); }
  static void store_lanes(DoubleDouble* p, const V& v, int count) {
    if (count >= width) return store(p, v);
    DoubleDouble part[width];
    store(part, v);
    for (int l = 0; l < count; ++l) p[l] = part[l];
  }
  static V square_root(const V& x) { return V::from(V::Arithmetic::square_root(x.word())); }
  // DoubleDouble's order: by hi, then lo.
  static M greater(const V& a, const V& b) {
    return PD::either(PD::greater(a.hi, b.hi), PD::both(PD::equal(a.hi, b.hi), PD::greater(a.lo, b.lo)));
  }
  static V select(M m, const V& a, const V& b) { return {PD::select(m, a.hi, b.hi), PD::select(m, a.lo, b.lo)}; }
  static V minimum(const V& a, const V& b) { return select(greater(b, a), a, b); }  // a < b ? a : b
  static V magnitude(const V& a) { return select(PD::greater(PD::zero(), a.hi), -a, a); }  // abs(DoubleDouble)
};
template <> struct Pack<DoubleDouble> : DoubleDoublePack<Pack<double>> {};
#endif

// A node's force sum over a pack: the lane-wise twin of PlainSum / KahanSum (core/summation.hpp),
// the same operations in the same order, so each lane holds exactly the scalar accumulator's bits.
template <class P, AccumulatorKind kind> struct LaneSum;

template <class P> struct LaneSum<P, AccumulatorKind::Plain> {
  using V = typename P::V;
  V sum = P::zero();
  void add(const V& x) { sum = sum + x; }
  // sum + (-x) and sum - x are the same IEEE operation.
  void add_negated(const V& x) { sum = sum - x; }
  V value() const { return sum; }
};

template <class P> struct LaneSum<P, AccumulatorKind::Kahan> {
  using V = typename P::V;
  V sum = P::zero();
  V comp = P::zero();
  // KahanSum::add is comp += |sum| >= |x| ? (sum - t) + x : (x - t) + sum with t = sum + x: the
  // increment is Fast2Sum's e = (big - t) + small, big the operand of larger magnitude. For finite
  // t, e is exactly the rounding error sum + x - t (Dekker), a representable number, so every exact
  // way of computing it gives the same bits when it is not zero. P::addition_error is Fast2Sum
  // (the scalar pack with KahanSum's branch, AVX-512 without it) or TwoSum (AVX2), which is exact
  // for any finite operands (Knuth; Boldo, Graillat and Muller 2017). A zero error is +0 in every
  // form: in TwoSum (a - (t - z)) + (b - z) both parts -0 (x - y is -0 only for x = -0, y = +0)
  // would need a = b = -0 and t - z = +0, but then t - z = -0 - (+0); in Fast2Sum both parts -0
  // would need big = small = -0 and t = +0, but then t = -0. On a tie |sum| == |x| AVX-512 may
  // pick x as big where KahanSum picks sum, with the same increment: the same bits if sum and x
  // are, and +0 if x == -sum (t = +0). Only a non-finite sum may give other bits, in a run that is
  // stopped as non-finite anyway. A test compares every lane with KahanSum, ties and zeros included.
  void add(const V& x) {
    const V t = sum + x;
    comp = comp + P::addition_error(sum, x, t);
    sum = t;
  }
  // add(-x) without the negation: t = sum - x is sum + (-x), and P::subtraction_error is the
  // same error, except that it may be -0 where addition_error(sum, -x, t) is +0 (x = -z in
  // TwoSum). That leaves comp as it is: comp is never -0 (it starts at +0, and x + y is -0 only
  // when both are), so comp + (-0) == comp + (+0) == comp.
  void add_negated(const V& x) {
    const V t = sum - x;
    comp = comp + P::subtraction_error(sum, x, t);
    sum = t;
  }
  V value() const { return sum + comp; }
};

}  // namespace brittle::simd

// Stochastic<T>'s packs: here, so that every user of Pack sees them.
#include "kernel/stochastic_pack.hpp"
