#pragma once
// Velocity-Verlet (the paper, section 2.1), no damping:
//   v(n+1/2) = v(n) + dt/2 a(n);  u(n+1) = u(n) + dt v(n+1/2);  a(n+1) = F(u(n+1)) / rho;
//   v(n+1) = v(n+1/2) + dt/2 a(n+1).
// Each node updates only itself, so the loops are parallel without any reduction.
#include "core/parallel.hpp"

#include <cstdint>
#include <vector>

namespace brittle {

template <class S> struct State {
  std::vector<S> ux, uy, vx, vy, ax, ay;
  void resize(std::int64_t nodes) {
    for (auto* f : {&ux, &uy, &vx, &vy, &ax, &ay}) f->assign(nodes, S(0));
  }
  std::int64_t nodes() const { return std::int64_t(ux.size()); }
};

// v += dt/2 a, then u += dt v.
template <class S> void kick_drift(State<S>& s, const S& half_dt, const S& dt) {
  const std::int64_t n_nodes = s.nodes();
#pragma omp parallel for schedule(static) if (n_nodes >= kParallelMinNodes)
  for (std::int64_t n = 0; n < n_nodes; ++n) {
    s.vx[n] += half_dt * s.ax[n];
    s.vy[n] += half_dt * s.ay[n];
    s.ux[n] += dt * s.vx[n];
    s.uy[n] += dt * s.vy[n];
  }
}

// v += dt/2 a with the new accelerations.
template <class S> void kick(State<S>& s, const S& half_dt) {
  const std::int64_t n_nodes = s.nodes();
#pragma omp parallel for schedule(static) if (n_nodes >= kParallelMinNodes)
  for (std::int64_t n = 0; n < n_nodes; ++n) {
    s.vx[n] += half_dt * s.ax[n];
    s.vy[n] += half_dt * s.ay[n];
  }
}

}  // namespace brittle
