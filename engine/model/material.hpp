#pragma once
// The bond-based PMB law of the paper, as a small value type (CabanaPD's force_models idea):
// the constants of eqs. 8 and 10 and the pairwise force of eq. 6, nothing about loops.
#include "core/scalar.hpp"

#include <boost/math/constants/constants.hpp>

namespace brittle {

template <class S> S pi_of() { return boost::math::constants::pi<S>(); }
// pi rounded to 53 bits, and the rest to 53 more (the double-double nearest pi; QD's as well).
template <> inline DoubleDouble pi_of<DoubleDouble>() { return {0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53}; }

// Eq. 8 with the bond-based plane-stress Poisson ratio 1/3: c = 6E / (pi delta^3 (1 - 1/3)).
template <class S> S micromodulus(const S& youngs_modulus, const S& delta) {
  return S(9) * youngs_modulus / (pi_of<S>() * delta * delta * delta);
}

// Eq. 10: s0 = sqrt(4 pi G0 / (9 E delta)).
template <class S> S critical_stretch(const S& fracture_energy, const S& youngs_modulus, const S& delta) {
  return sqrt(S(4) * pi_of<S>() * fracture_energy / (S(9) * youngs_modulus * delta));
}

// Eq. 11 (Silling's EMU approximation): s_crit(D) = s0 min(gamma, 1 + beta (D - alpha) / (1 - D))
// for D > alpha, else s0. At D = 1 the quotient is infinite and the cap gamma applies.
template <class S> struct DamageDependentCriticalStretch {
  S s0, alpha, beta, gamma;
  S operator()(const S& damage) const {
    if (!(damage > alpha)) return s0;
    if (!(damage < S(1))) return s0 * gamma;
    const S grow = S(1) + beta * (damage - alpha) / (S(1) - damage);
    return s0 * (grow < gamma ? grow : gamma);
  }
};

}  // namespace brittle
