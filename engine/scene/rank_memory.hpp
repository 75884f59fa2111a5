#pragma once
// How much memory each process of a run takes (README, "Running under MPI"), counted as if every
// rank held the whole plate's state: the engine's own per-node arrays (u, v, a, the body force,
// C) hold only a rank's rows and halo on ranks other than 0, which this does not count yet, so it
// over-estimates those ranks; the kernels' and the recorder's arrays are the plate's on every
// rank. Rank 0 also keeps the snapshots until the end and builds NAME.h5 in memory before
// writing it once. `brittle check --ranks N` prints these figures.
#include "scene/derived.hpp"
#include "scene/scene.hpp"

#include <cstdint>

namespace brittle {

struct RankMemory {
  std::int64_t output_file = 0;  // NAME.h5's datasets of a plate's size, bytes (grid, snapshots)
  std::int64_t snapshots = 0;    // the snapshots' fields as rank 0 keeps them until the end, bytes
  std::int64_t root = 0;         // rank 0 (or the one process), bytes
  std::int64_t other = 0;        // every other rank, bytes
};

// `ranks`: the processes of the run (1: a plain run; `other` is then 0).
RankMemory rank_memory(const Scene& scene, const Derived& derived, int ranks);

}  // namespace brittle
