#pragma once
// Velocity-Verlet (the paper, section 2.1), no damping:
//   v(n+1/2) = v(n) + dt/2 a(n);  u(n+1) = u(n) + dt v(n+1/2);  a(n+1) = F(u(n+1)) / rho;
//   v(n+1) = v(n+1/2) + dt/2 a(n+1).
// Each node updates only itself, so the loops are parallel without any reduction.
#include "core/parallel.hpp"
#include "core/stochastic_rounding.hpp"
#include "core/state.hpp"

#include <cstdint>

namespace brittle {

// v += dt/2 a, then u += dt v. Raw restrict pointers and the step sizes in locals: through
// the vectors the compiler must assume a store to vx may change ax or half_dt, and runs the
// loop one scalar at a time, reloading everything (8 % of a step). Each element's operations
// are the same either way, so the bits are too. Nodes [first, end) only (end < 0: all that s
// holds), for a process that owns part of the plate (run/engine.hpp); the pointers are to
// s's first node, so node n is element n - o. `clock`: each node's operations are
// one site of stochastic rounding (core/stochastic_rounding.hpp); nothing for other scalars.
template <class S>
void kick_drift(State<S>& s, const S& half_dt, const S& dt, int threads = 0, std::int64_t first = 0, std::int64_t end = -1,
                const RoundingClock& clock = {}) {
  const std::int64_t n_nodes = end < 0 ? s.end_node() : end, o = s.first_node();
  const S h = half_dt, d = dt;
  const RoundingKind kind(clock, RoundingSiteKind::KickDrift);
  S* __restrict ux = s.ux.data();
  S* __restrict uy = s.uy.data();
  S* __restrict vx = s.vx.data();
  S* __restrict vy = s.vy.data();
  const S* __restrict ax = s.ax.data();
  const S* __restrict ay = s.ay.data();
#pragma omp parallel for simd schedule(static) if (n_nodes - first >= kParallelMinNodes) num_threads(team_size(threads))
  for (std::int64_t n = first; n < n_nodes; ++n) {
    [[maybe_unused]] const RoundingSite<S> site = node_rounding_site<S>(kind, n);
    const std::int64_t k = n - o;
    const S wx = vx[k] + h * ax[k], wy = vy[k] + h * ay[k];
    vx[k] = wx;
    vy[k] = wy;
    ux[k] += d * wx;
    uy[k] += d * wy;
  }
}

// v += dt/2 a with the new accelerations (restrict pointers: see kick_drift).
template <class S>
void kick(State<S>& s, const S& half_dt, int threads = 0, std::int64_t first = 0, std::int64_t end = -1,
          const RoundingClock& clock = {}) {
  const std::int64_t n_nodes = end < 0 ? s.end_node() : end, o = s.first_node();
  const S h = half_dt;
  const RoundingKind kind(clock, RoundingSiteKind::Kick);
  S* __restrict vx = s.vx.data();
  S* __restrict vy = s.vy.data();
  const S* __restrict ax = s.ax.data();
  const S* __restrict ay = s.ay.data();
#pragma omp parallel for simd schedule(static) if (n_nodes - first >= kParallelMinNodes) num_threads(team_size(threads))
  for (std::int64_t n = first; n < n_nodes; ++n) {
    [[maybe_unused]] const RoundingSite<S> site = node_rounding_site<S>(kind, n);
    vx[n - o] += h * ax[n - o];
    vy[n - o] += h * ay[n - o];
  }
}

}  // namespace brittle
