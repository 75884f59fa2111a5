#pragma once
// Which steps record what. Every output time is a whole number of steps (the schema checks);
// sampling intervals round down to whole steps.
#include "scene/derived.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <set>

namespace brittle {

struct RunSchedule {
  std::int64_t total_steps = 0;
  std::set<std::int64_t> snapshot_steps;
  std::set<std::int64_t> mirror_steps;  // every outputs.mirror_pair.every, plus Table 1's 5, 10, 30, 40 us
  std::int64_t crack_every = 0;         // 0: no crack tracking (no fracture)
  std::int64_t energy_every = 0;        // 0: energies not requested

  bool snapshot(std::int64_t step) const { return snapshot_steps.count(step) > 0; }
  bool mirror(std::int64_t step) const { return mirror_steps.count(step) > 0; }
  bool crack(std::int64_t step) const { return crack_every && step > 0 && step % crack_every == 0; }
  bool energies(std::int64_t step) const { return energy_every && step % energy_every == 0; }
};

RunSchedule make_schedule(const Scene& scene, const Derived& derived);

}  // namespace brittle
