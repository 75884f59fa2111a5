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

// Elastic energy sum_i W_i V (eq. 7) at the state's displacement. `density` is scratch for the
// energy density field, kept by the caller from sample to sample (a fresh megabyte per sample
// costs its page faults every time).
template <class S> Wide<S> elastic_energy_of(const std::vector<Wide<S>>& density, const S& volume) {
  Wide<S> elastic(0);
  for (const Wide<S>& w : density) elastic += w * Wide<S>(volume);
  return elastic;
}
template <class S>
Wide<S> elastic_energy(const State<S>& st, const LawConstants<S>& law, const ForceKernel<S>& kernel,
                       std::vector<Wide<S>>& density) {
  kernel.energy_density(st.ux.data(), st.uy.data(), density);
  return elastic_energy_of(density, law.volume);
}

// sum_i b_i . u_i V: the work of a load held constant since u = 0.
template <class S> Wide<S> load_times_displacement(const State<S>& st, const std::vector<S>& body_force_y, const S& volume) {
  Wide<S> work(0);
  for (std::int64_t n = 0; n < st.nodes(); ++n) work += Wide<S>(body_force_y[n]) * Wide<S>(st.uy[n]) * Wide<S>(volume);
  return work;
}

// The work of the load is b . u V - C, where C = the integral of u . db V over the run so far
// (the complementary work; run/engine.hpp keeps it): C = 0 for a load constant from u = 0.
// `density`: the energy density W_i at st's displacement (ForceKernel::energy_density), computed
// by the caller (a run split over processes computes it by rows, run/engine.hpp).
template <class S>
EnergySample energies_of(double time, const State<S>& st, const std::vector<S>& body_force_y, const LawConstants<S>& law,
                         const ForceKernel<S>& kernel, const std::vector<Wide<S>>& density,
                         const Wide<S>& complementary_work = Wide<S>(0)) {
  using W = Wide<S>;
  const W volume(law.volume), rho(law.density);
  W kinetic(0);
  for (std::int64_t n = 0; n < st.nodes(); ++n) {
    const W vx(st.vx[n]), vy(st.vy[n]);
    kinetic += W(0.5) * rho * (vx * vx + vy * vy) * volume;
  }
  const W elastic = elastic_energy_of(density, law.volume);
  // Exact for C = 0: a sudden load's work is b . u V to the bit.
  const W work = load_times_displacement(st, body_force_y, law.volume) - complementary_work;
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

template <class S>
EnergySample sample_energies(double time, const State<S>& st, const std::vector<S>& body_force_y,
                             const LawConstants<S>& law, const ForceKernel<S>& kernel, std::vector<Wide<S>>& density,
                             const Wide<S>& complementary_work = Wide<S>(0)) {
  kernel.energy_density(st.ux.data(), st.uy.data(), density);
  return energies_of(time, st, body_force_y, law, kernel, density, complementary_work);
}

}  // namespace brittle
