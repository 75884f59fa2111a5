#pragma once
// The PMB law of one bond (paper Sec. 2, docs/problem.md "Model"): its stretch in either form
// (numerics.stretch, model/stretch_form.hpp), force coefficient, energy and break test, written
// once for a scalar and for a pack of lanes, so that the reference kernel, the fast kernel and
// the static solve compute the same bits. V is S or simd::Pack<S>::V, whose +, -, *, / are the
// lanes' IEEE operations; L gives the comparisons and selections of V (ScalarLanes<S> below, or
// simd::Pack<S>). |r| = sqrt(rx rx + ry ry) is computed by the caller (its square root is the
// scalar's or the pack's; the fast kernel starts several before their divisions).
//
// difference: s = (|r| - |xi|) / |xi|, then the force coefficient c V s / |r|: two divisions.
//
// stable:
//   num = (d + d) + (ex ex + ey ey),  d = xi_x ex + xi_y ey    (2 xi.eta + eta.eta; d + d = 2 d exactly)
//   den = |xi| (|r| + |xi|)
//   s   = num / den                                             (energies only)
//   the bond breaks if num > s_crit den                         (no division)
//   force coefficient c V s / |r| = (c V num) / (den |r|)       (one division per bond)
//
// From the other end eta, xi and r are exactly negated, so d, num, den and |r| are the same
// bits and the force term is exactly negated (kernel/pack_loop.hpp).
//
// The break test compares num with the rounded product s_crit den instead of the rounded
// quotient num / den with s_crit. Both are monotone roundings of the same real comparison
// num / den > s_crit, so they can disagree only when num / den lies within 2 u s_crit of s_crit
// (u = 2^-p, p the scalar's mantissa bits): the quotient's rounding moves it by at most u s,
// the product's by at most u s_crit den. The real stretch there is already uncertain by more than
// that (the stable form's own error is a few u), so neither decision is the more correct one;
// both kernels make the same one (tests/model/test_bond_law.cpp checks the window).
#include "model/stretch_form.hpp"

#define BRITTLE_LAW_INLINE inline __attribute__((always_inline))

namespace brittle {

// The comparisons and selections of one scalar lane (simd::Pack<S> has the same for packs).
template <class S> struct ScalarLanes {
  using V = S;
  using M = bool;  // a predicate per lane
  static V minimum(const V& a, const V& b) { return a < b ? a : b; }
  static M greater(const V& a, const V& b) { return a > b; }
  static V select(M m, const V& a, const V& b) { return m ? a : b; }
};

template <class V> BRITTLE_LAW_INLINE V difference_stretch(const V& length, const V& xi_length) {
  return (length - xi_length) / xi_length;
}

template <class V> BRITTLE_LAW_INLINE V stable_numerator(const V& xi_x, const V& xi_y, const V& ex, const V& ey) {
  const V d = xi_x * ex + xi_y * ey;
  return (d + d) + (ex * ex + ey * ey);
}

template <class V> BRITTLE_LAW_INLINE V stable_denominator(const V& xi_length, const V& length) {
  return xi_length * (length + xi_length);
}

// A bond's stretch in the form F, in the lanes L: s itself (difference), or the quotient's two
// parts (stable), whose force and break test need no s.
template <class L, StretchForm F> struct BondStretch;
template <class L> struct BondStretch<L, StretchForm::Difference> {
  typename L::V s;
  BRITTLE_LAW_INLINE typename L::V value() const { return s; }
};
template <class L> struct BondStretch<L, StretchForm::Stable> {
  typename L::V num, den;
  BRITTLE_LAW_INLINE typename L::V value() const { return num / den; }
};

// The stretch of the bond xi with end displacements differing by eta = (ex, ey), |r| = length.
template <StretchForm F, class L, class V = typename L::V>
BRITTLE_LAW_INLINE BondStretch<L, F> bond_stretch(const V& xi_x, const V& xi_y, const V& xi_length, const V& ex,
                                                  const V& ey, const V& length) {
  if constexpr (F == StretchForm::Stable)
    return {stable_numerator(xi_x, xi_y, ex, ey), stable_denominator(xi_length, length)};
  else
    return {difference_stretch(length, xi_length)};
}

// c V s / |r|, the factor of r in the bond's force term (eq. 2).
template <class L, class V = typename L::V>
BRITTLE_LAW_INLINE V force_coefficient(const BondStretch<L, StretchForm::Difference>& b, const V& c_volume,
                                       const V& length) {
  return (c_volume * b.s) / length;
}
template <class L, class V = typename L::V>
BRITTLE_LAW_INLINE V force_coefficient(const BondStretch<L, StretchForm::Stable>& b, const V& c_volume,
                                       const V& length) {
  return (c_volume * b.num) / (b.den * length);  // one division
}

// Whether the stretch exceeds `critical`: the bond breaks (eq. 3).
template <class L, class V = typename L::V>
BRITTLE_LAW_INLINE typename L::M exceeds(const BondStretch<L, StretchForm::Difference>& b, const V& critical) {
  return L::greater(b.s, critical);
}
template <class L, class V = typename L::V>
BRITTLE_LAW_INLINE typename L::M exceeds(const BondStretch<L, StretchForm::Stable>& b, const V& critical) {
  return L::greater(b.num, critical * b.den);  // no division
}

// Twice the bond's micropotential times its partner's volume, c s^2 |xi| V_j (eq. 4: w = c s^2
// |xi| / 2): the caller halves it (a division by 2 or a product with 0.5, the same bits).
template <class V> BRITTLE_LAW_INLINE V doubled_bond_energy(const V& c_volume, const V& s, const V& xi_length) {
  return c_volume * s * s * xi_length;
}

// One end's half of a broken bond's energy, c s^2 |xi| / 2 V_i V_j / 2.
template <class S>
BRITTLE_LAW_INLINE S broken_end_energy(const S& c_volume, const S& volume, const S& s, const S& xi_length) {
  return c_volume * volume * s * s * xi_length / S(4);
}

}  // namespace brittle
