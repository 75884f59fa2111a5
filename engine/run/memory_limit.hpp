#pragma once
// A run refused before it allocates, when a rank would need more memory than its share of the
// machine it runs on: scene/rank_memory.hpp's figure for the rank against the machine's physical
// memory over the ranks mpirun started on it (OMPI_COMM_WORLD_LOCAL_SIZE; 1 without mpirun).
// The limit follows the layout: every rank holds the plate today, so more ranks do not lift it.
#include "parallel/communicator.hpp"
#include "scene/derived.hpp"
#include "scene/scene.hpp"

#include <cstdint>

namespace brittle {

// Physical memory of this machine, bytes. BRITTLE_TEST_MACHINE_MEMORY (bytes) replaces it, a
// switch for tests only.
std::int64_t machine_memory();
// The ranks mpirun started on this machine (OMPI_COMM_WORLD_LOCAL_SIZE), 1 without mpirun.
int ranks_here();

// Throws InputError (key grid.nx) on every rank of `processes` if any rank's need exceeds its
// share; the message names the rank, both figures and `brittle check --ranks N`.
void check_memory_fits(const Scene& scene, const Derived& derived, Communicator& processes);

}  // namespace brittle
