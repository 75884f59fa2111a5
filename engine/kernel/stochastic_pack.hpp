#pragma once
// The pack of Stochastic<T> (numerics.rounding = stochastic): T's pack, whose lanes round at
// random, each with its own site's key (core/stochastic_rounding.hpp writes the rounding once for
// a scalar and for lanes, so every lane computes the scalar's bits). A pack's site is W sites,
// the nodes' or bonds' of its lanes (RoundingSite<S, W>), whose keys the operations read from
// the thread's lane stream; outside a site they round to nearest, as the scalar's. Needs T's
// exact a b - c (an FMA): AVX-512, or AVX2 with FMA; otherwise Stochastic<T> runs one lane at a
// time. Included by kernel/simd.hpp, so that every user of simd::Pack sees this specialization;
// the compensated sum's increment and the predicates are PackOn's (kernel/simd.hpp).
#include "core/stochastic_rounding.hpp"
#include "kernel/simd.hpp"

#include <cstring>

namespace brittle::simd {

#if defined(BRITTLE_SIMD_AVX512) || (defined(BRITTLE_SIMD_AVX2) && defined(__FMA__))

template <class T, class PT> struct StochasticLanes {
  using D = typename PT::V;
  // The lanes' vectors and the operations of one rounding on them.
  struct Lanes : RoundingLanes<T, PT::width> {
    using F = typename RoundingLanes<T, PT::width>::F;
    BRITTLE_ROUNDING_INLINE static F multiply_subtract(F a, F b, F c) { return (F)PT::multiply_subtract((D)a, (D)b, (D)c); }
    BRITTLE_ROUNDING_INLINE static F square_root(F x) { return (F)PT::square_root((D)x); }
  };
  using F = typename Lanes::F;
  using U = typename Lanes::U;
  using I = typename Lanes::I;
  using Rounding = RandomRounding<T, Lanes>;
  static_assert(sizeof(F) == sizeof(D), "the lanes are T's pack");

  D v;

  // The thread's site: its lanes' keys, and whether they round at random (all ones) or to
  // nearest (zero): no branch per operation.
  BRITTLE_ROUNDING_INLINE static U keys() {
    U k;
    std::memcpy(&k, lane_rounding_stream.keys, sizeof k);
    return k;
  }
  BRITTLE_ROUNDING_INLINE static I on() {
    I m;
    std::memcpy(&m, lane_rounding_stream.on, sizeof m);
    return m;
  }
  BRITTLE_ROUNDING_INLINE static StochasticLanes of(F x) { return {(D)x}; }

  BRITTLE_ROUNDING_INLINE friend StochasticLanes operator-(const StochasticLanes& x) { return of(-(F)x.v); }
  BRITTLE_ROUNDING_INLINE friend StochasticLanes operator+(const StochasticLanes& x, const StochasticLanes& y) {
    return of(Rounding::add((F)x.v, (F)y.v, keys(), on()));
  }
  BRITTLE_ROUNDING_INLINE friend StochasticLanes operator-(const StochasticLanes& x, const StochasticLanes& y) {
    return x + (-y);
  }
  BRITTLE_ROUNDING_INLINE friend StochasticLanes operator*(const StochasticLanes& x, const StochasticLanes& y) {
    return of(Rounding::multiply((F)x.v, (F)y.v, keys(), on()));
  }
  BRITTLE_ROUNDING_INLINE friend StochasticLanes operator/(const StochasticLanes& x, const StochasticLanes& y) {
    return of(Rounding::divide((F)x.v, (F)y.v, keys(), on()));
  }
  BRITTLE_ROUNDING_INLINE static StochasticLanes square_root(const StochasticLanes& x) {
    return of(Rounding::square_root((F)x.v, keys(), on()));
  }
};

// Arrays of Stochastic<T> are arrays of T (one member, no padding).
template <class T, class PT> struct StochasticPack : PackOn<StochasticPack<T, PT>, PT> {
  using S = Stochastic<T>;
  static_assert(sizeof(S) == sizeof(T), "a Stochastic<T> is its T");
  using V = StochasticLanes<T, PT>;
  using M = typename PackOn<StochasticPack<T, PT>, PT>::M;
  static constexpr bool has_length_steps = false;  // reads |xi| as S

  BRITTLE_ALWAYS_INLINE static const T* raw(const S* p) { return reinterpret_cast<const T*>(p); }
  BRITTLE_ALWAYS_INLINE static T* raw(S* p) { return reinterpret_cast<T*>(p); }

  BRITTLE_ALWAYS_INLINE static V zero() { return {PT::zero()}; }
  BRITTLE_ALWAYS_INLINE static V broadcast(const S& x) { return {PT::broadcast(x.v)}; }
  BRITTLE_ALWAYS_INLINE static V load(const S* p) { return {PT::load(raw(p))}; }
  BRITTLE_ALWAYS_INLINE static V load_lanes(const S* p, int lo, int hi) { return {PT::load_lanes(raw(p), lo, hi)}; }
  BRITTLE_ALWAYS_INLINE static void store(S* p, const V& x) { PT::store(raw(p), x.v); }
  BRITTLE_ALWAYS_INLINE static void store_lanes(S* p, const V& x, int count) { PT::store_lanes(raw(p), x.v, count); }
  BRITTLE_ALWAYS_INLINE static V square_root(const V& x) { return V::square_root(x); }
  BRITTLE_ALWAYS_INLINE static M greater(const V& a, const V& b) { return PT::greater(a.v, b.v); }
  BRITTLE_ALWAYS_INLINE static V select(M m, const V& a, const V& b) { return {PT::select(m, a.v, b.v)}; }
  BRITTLE_ALWAYS_INLINE static V minimum(const V& a, const V& b) { return {PT::minimum(a.v, b.v)}; }  // a < b ? a : b
  BRITTLE_ALWAYS_INLINE static V magnitude(const V& a) { return {PT::select(PT::greater(PT::zero(), a.v), -a.v, a.v)}; }
};
template <> struct Pack<Stochastic<float>> : StochasticPack<float, Pack<float>> {};
template <> struct Pack<Stochastic<double>> : StochasticPack<double, Pack<double>> {};
#endif

}  // namespace brittle::simd
