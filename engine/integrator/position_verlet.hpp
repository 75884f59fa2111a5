#pragma once
// numerics.integrator. The authors' code runs velocity Verlet (EMUNE's peri_motion.f90,
// peri_motion_velocity_verlet2, called from dynamics.f90), brittle's default. Beside it in the same
// file is the scheme its dynamics loop has commented out, peri_motion_velocity_verlet despite its
// name: position (Stormer) Verlet with a forward-Euler first step,
//   step 1:  u(1) = u(0) + dt v(0)            (the forces of u(0) are computed but not used)
//   step n:  u(n+1) = 2 u(n) - u(n-1) + dt^2 a(n),  a(n) = F(u(n)) / rho,
// with the central-difference velocity (u(n+1) - u(n-1)) / (2 dt). brittle runs it in the
// algebraically equal leapfrog form w(n+1/2) = w(n-1/2) + dt a(n), u(n+1) = u(n) + dt w(n+1/2),
// w(1/2) = v(0), so that the state (u, w, a) and the step count continue a run exactly as velocity
// Verlet's (u, v, a) do (checkpoints, ranks). The velocity the outputs show is w, the mean velocity
// over the step just taken, half a step behind u (the authors' is one step behind).
#include "core/name_table.hpp"
#include "core/state.hpp"
#include "integrator/velocity_verlet.hpp"

#include <cstdint>

namespace brittle {

enum class Integrator { VelocityVerlet, PositionVerlet };
inline const NameTable<Integrator>& integrator_names() {
  static const NameTable<Integrator> table = {{Integrator::VelocityVerlet, "velocity_verlet"},
                                              {Integrator::PositionVerlet, "position_verlet"}};
  return table;
}

// One leapfrog step's kick and drift for nodes [first, end): w += dt a (not at the first step, which
// is the forward-Euler one), u += dt w. The new accelerations are the caller's (and no second kick).
template <class S>
void position_verlet_kick_drift(State<S>& s, std::int64_t steps_done, const S& dt, int threads = 0,
                                std::int64_t first = 0, std::int64_t end = -1, const RoundingClock& clock = {}) {
  kick_drift(s, steps_done == 0 ? S(0) : dt, dt, threads, first, end, clock);
}

}  // namespace brittle
