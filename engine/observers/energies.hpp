#pragma once
// Energies of a run, summed node by node in index order in Wide<S> (no thread-order
// reductions): kinetic, elastic (eq. 7 summed over the plate), work of the external loads,
// and the energy the broken bonds held when they broke.
#include "core/scalar.hpp"
#include "core/state.hpp"
#include "kernel/force_kernel.hpp"

#include <vector>

namespace brittle {

struct EnergySample {
  double time = 0;
  double kinetic = 0;
  double elastic = 0;
  double external_work = 0;
  double broken = 0;
  // kinetic + elastic + broken - external work: zero for an exact integrator; its size
  // relative to the external work is the energy-balance error.
  double balance = 0;
};

// `density` is scratch for the energy density field, kept by the caller from sample to sample
// (a fresh megabyte per sample costs its page faults every time).
template <class S>
EnergySample sample_energies(double time, const State<S>& st, const std::vector<S>& body_force_y,
                             const LawConstants<S>& law, const ForceKernel<S>& kernel, std::vector<Wide<S>>& density) {
  using W = Wide<S>;
  kernel.energy_density(st.ux.data(), st.uy.data(), density);
  const W volume(law.volume), rho(law.density);
  W kinetic(0), elastic(0), work(0);
  for (std::int64_t n = 0; n < st.nodes(); ++n) {
    const W vx(st.vx[n]), vy(st.vy[n]);
    kinetic += W(0.5) * rho * (vx * vx + vy * vy) * volume;
    elastic += density[n] * volume;
    // The load is constant from t = 0 and u(0) = 0, so its work is b . u V exactly.
    work += W(body_force_y[n]) * W(st.uy[n]) * volume;
  }
  const W broken = kernel.broken_bond_energy();
  EnergySample e;
  e.time = time;
  e.kinetic = to_double(kinetic);
  e.elastic = to_double(elastic);
  e.external_work = to_double(work);
  e.broken = to_double(broken);
  e.balance = to_double(W(kinetic + elastic + broken - work));
  return e;
}

}  // namespace brittle
