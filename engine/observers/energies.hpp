#pragma once
// Energies of a run: kinetic, elastic (eq. 7 summed over the plate), work of the external loads,
// and the energy the broken bonds held when they broke. Summed by rows (core/parallel.hpp's
// row_shares): each row's terms node by node in index order in Wide<S>, then the rows' shares
// in row order, so a run split over processes gives the same bits with each rank summing only
// its own rows (no thread- or rank-order reductions).
#include "core/parallel.hpp"
#include "core/scalar.hpp"
#include "core/state.hpp"
#include "discretization/grid.hpp"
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

// One row's share of each sum. load_work is sum b . u V; complementary is the row's share of C,
// the integral of u . db V over the run so far (run/engine.hpp keeps it per node), so that the
// work of the loads is load_work - C: exactly b . u V for a load constant from u = 0.
template <class S> struct EnergyShare {
  Wide<S> kinetic{0}, elastic{0}, load_work{0}, complementary{0}, broken{0};
};

// What the shares read. `density`: W_i at st's displacement (ForceKernel::energy_density, computed
// by the caller: a split run computes it by rows); `complementary_per_node`: empty for a load
// that C does not follow node by node.
template <class S> struct EnergyFields {
  const State<S>& st;
  const NodeField<S>& body_force_y;
  const LawConstants<S>& law;
  const ForceKernel<S>& kernel;
  const std::vector<Wide<S>>& density;  // the plate's
  const NodeField<Wide<S>>& complementary_per_node;
};

template <class S> EnergyShare<S> energy_share_of_row(const GridShape& g, int j, const EnergyFields<S>& f) {
  using W = Wide<S>;
  const W volume(f.law.volume), rho(f.law.density);
  const std::int64_t begin = g.index(0, j), end = begin + g.nx;
  EnergyShare<S> s;
  for (std::int64_t n = begin; n < end; ++n) {
    const W vx(f.st.vx[n]), vy(f.st.vy[n]);
    s.kinetic += W(0.5) * rho * (vx * vx + vy * vy) * volume;
    s.elastic += f.density[n] * volume;
    s.load_work += W(f.body_force_y[n]) * W(f.st.uy[n]) * volume;
    if (!f.complementary_per_node.empty()) s.complementary += f.complementary_per_node[n];
  }
  s.broken = f.kernel.broken_bond_energy_of_nodes(begin, end);
  return s;
}

// The shares of rows [first, end) (a split run's own rows; the others' stay zero).
template <class S>
std::vector<EnergyShare<S>> energy_shares(const GridShape& g, int first, int end, const EnergyFields<S>& f, int threads = 0) {
  return row_shares<EnergyShare<S>>(g.ny, first, end, g.nx, [&](int j) { return energy_share_of_row(g, j, f); }, threads);
}

// Every row's shares added in row order onto `total`.
template <class S> EnergyShare<S> sum_in_row_order(const std::vector<EnergyShare<S>>& rows, EnergyShare<S> total = {}) {
  for (const EnergyShare<S>& s : rows) {
    total.kinetic += s.kinetic;
    total.elastic += s.elastic;
    total.load_work += s.load_work;
    total.complementary += s.complementary;
    total.broken += s.broken;
  }
  return total;
}

// Every row's shares combined in row order; C starts from `complementary` (the preload's share,
// or the whole of C when the shares leave it out).
template <class S>
EnergySample energies_from_shares(double time, const std::vector<EnergyShare<S>>& rows, const Wide<S>& complementary = Wide<S>(0)) {
  using W = Wide<S>;
  EnergyShare<S> start;
  start.complementary = complementary;
  const EnergyShare<S> total = sum_in_row_order(rows, start);
  const W work = total.load_work - total.complementary;
  EnergySample e;
  e.time = time;
  e.kinetic = to_double(total.kinetic);
  e.elastic = to_double(total.elastic);
  e.external_work = to_double(work);
  e.broken = to_double(total.broken);
  e.balance = to_double(W(total.kinetic + total.elastic + total.broken - work));
  return e;
}

// One process's shares of every row at st's u: the energy density first (into `density`, scratch
// kept by the caller from sample to sample: a fresh megabyte per sample costs its page faults
// every time). `complementary_per_node`: as EnergyFields'.
template <class S>
std::vector<EnergyShare<S>> plate_energy_shares(const GridShape& g, const State<S>& st, const NodeField<S>& body_force_y,
                                                const LawConstants<S>& law, const ForceKernel<S>& kernel,
                                                std::vector<Wide<S>>& density,
                                                const NodeField<Wide<S>>& complementary_per_node = {}) {
  kernel.energy_density(st.ux.data(), st.uy.data(), density);
  return energy_shares<S>(g, 0, g.ny, {st, body_force_y, law, kernel, density, complementary_per_node});
}

// One process's sample of the whole plate; C is `initial_complementary` plus the per-node shares.
template <class S>
EnergySample sample_energies(double time, const GridShape& g, const State<S>& st, const NodeField<S>& body_force_y,
                             const LawConstants<S>& law, const ForceKernel<S>& kernel, std::vector<Wide<S>>& density,
                             const Wide<S>& initial_complementary = Wide<S>(0),
                             const NodeField<Wide<S>>& complementary_per_node = {}) {
  return energies_from_shares(time, plate_energy_shares(g, st, body_force_y, law, kernel, density, complementary_per_node),
                              initial_complementary);
}

}  // namespace brittle
