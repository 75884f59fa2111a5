#pragma once
// Shared by the stability tests: run an engine step by step and account for its energy.
#include "core/summation.hpp"
#include "observers/energies.hpp"
#include "run/engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace brittle::test {

// Velocity-Verlet's exactly conserved "shadow" correction for a linear system:
// E~ = E - (h^2/8) sum_i m_i |a_i|^2 (see tests/integrator/test_energy_conservation.cpp).
template <class S, class Acc> double verlet_correction(const Engine<S, Acc>& engine) {
  using W = Wide<S>;
  const auto& st = engine.state();
  W sum(0);
  for (std::int64_t n = 0; n < st.nodes(); ++n) sum += W(st.ax[n]) * W(st.ax[n]) + W(st.ay[n]) * W(st.ay[n]);
  const W h(engine.time_step());
  return to_double(W(h * h / W(8) * W(engine.law().density) * W(engine.law().volume) * sum));
}

struct EnergyAudit {
  double worst_balance = 0;    // max |KE + elastic + broken - work|
  double worst_excess = 0;     // max of |balance| - bound(t): <= 0 when the bound holds everywhere
  double max_correction = 0;   // max over the samples t > 0 of (h^2/8) sum m |a|^2
  double scale = 0;            // max |work of the loads|
  double final_broken = 0;
  double worst_shadow_drift = 0;  // max |(E - C)(t) - (E - C)(0)|, C(t) = (h^2/8) sum m|a|^2
  double worst_shadow_excess = 0; // the same against its own bound: <= 0 when it holds
  bool finite = true;
};

// Steps `steps` times, sampling every `every` steps, and checks |E(t) - E(0)| (E = kinetic +
// elastic + broken - work) against
//   bound(t) = C(0) + max_{s<=t} C(s)                 truncation, C = (h^2/8) sum m|a|^2
//            + 10 (sigma / E) max(C)                   nonlinearity
//            + kappa * broken(t)                       bond removal (see test_energy.cpp)
//            + roundoff_factor eps sqrt(k) scale       round-off, independent signs.
// Truncation: for a linear system Velocity-Verlet conserves the shadow energy E - C exactly, so
// E(t) - E(0) = C(t) - C(0), at most C(0) + C(t); under a sudden traction C(0) (the whole load
// on the edge rows) is the largest term. Nonlinearity: the PMB force is linear in the stretch
// but not in the displacement (it acts along the deformed bond); the departure is of the size
// of the strain, sigma / E (1.8e-4 at 12 MPa), so the shadow energy drifts by that fraction of
// C at most (10x margin). The shadow drift itself is recorded and checked (elastic runs) against
// the last three terms alone, without the truncation terms: about 500x tighter than the bound on
// E in double.
template <class S, class Acc>
EnergyAudit audit_energy(Engine<S, Acc>& engine, int steps, int every, double kappa, double roundoff_factor) {
  EnergyAudit a;
  const double eps = double(std::numeric_limits<S>::epsilon());
  const double strain = engine.scene().loading.traction / engine.scene().material.youngs_modulus;
  const double initial_correction = verlet_correction(engine);
  std::vector<Wide<S>> density;
  for (int k = 1; k <= steps; ++k) {
    engine.step();
    if (k % every && k != steps) continue;
    const EnergySample e = sample_energies(0.0, engine.grid().shape, engine.state(), engine.body_force(), engine.law(), engine.kernel(), density);
    a.finite = a.finite && std::isfinite(e.balance) && std::isfinite(e.kinetic);
    const double correction = verlet_correction(engine);
    a.max_correction = std::max(a.max_correction, correction);
    a.scale = std::max({a.scale, std::abs(e.external_work), e.kinetic + e.elastic});
    const double nonlinear = 10 * strain * std::max(initial_correction, a.max_correction);
    const double removal_and_roundoff = kappa * e.broken + roundoff_factor * eps * std::sqrt(double(k)) * a.scale;
    const double bound = initial_correction + a.max_correction + nonlinear + removal_and_roundoff;
    a.worst_balance = std::max(a.worst_balance, std::abs(e.balance));
    a.worst_excess = std::max(a.worst_excess, std::abs(e.balance) - bound);
    const double shadow_drift = std::abs(e.balance - correction + initial_correction);
    a.worst_shadow_drift = std::max(a.worst_shadow_drift, shadow_drift);
    a.worst_shadow_excess = std::max(a.worst_shadow_excess, shadow_drift - (nonlinear + removal_and_roundoff));
    a.final_broken = e.broken;
  }
  return a;
}

}  // namespace brittle::test
