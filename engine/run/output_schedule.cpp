#include "run/output_schedule.hpp"

#include <cmath>

namespace brittle {

RunSchedule make_schedule(const Scene& scene, const Derived& derived) {
  RunSchedule s;
  const double dt = scene.numerics.time_step;
  const auto& out = scene.outputs;
  s.total_steps = derived.steps;
  for (double t : out.snapshots) s.snapshot_steps.insert(step_of(t, dt));
  if (out.mirror_pair.enabled) {
    const std::int64_t every = steps_between(out.mirror_pair.every, dt);
    for (std::int64_t k = every; k <= s.total_steps; k += every) s.mirror_steps.insert(k);
    for (double t : {5e-6, 10e-6, 30e-6, 40e-6}) {
      const std::int64_t k = step_of(t, dt);
      if (k <= s.total_steps && std::abs(double(k) * dt - t) < 1e-6 * dt) s.mirror_steps.insert(k);
    }
  }
  s.crack_every = scene.has_fracture() ? steps_between(out.crack.every, dt) : 0;
  s.energy_every = out.energies.every > 0 ? steps_between(out.energies.every, dt) : 0;
  return s;
}

}  // namespace brittle
