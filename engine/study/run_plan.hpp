#pragma once
// Which ranks of `mpirun -np N brittle study` make which run, and in what order. A run asks for
// up to `ranks` ranks (its study file's "ranks", 1 unless it says); it gets min(ranks, N). The
// plan is list scheduling on estimated costs: each run in study order takes the ranks that are
// free earliest (the lower rank on a tie) and starts when the last of them is free. Every rank
// computes the same plan from the same inputs, so no rank decides for another; only who makes
// a run depends on it, never the run's bits.
#include <cstddef>
#include <vector>

namespace brittle {

struct PlannedRun {
  std::size_t run = 0;     // index into the runs given to plan_runs
  std::vector<int> ranks;  // ascending; ranks[0] writes the run's outputs
  double start = 0;        // estimated, in the costs' units
};

// `costs[k]`: run k's estimated work (any unit; a run on r ranks takes costs[k] / r);
// `wanted[k]` >= 1. Returns the runs in the order every rank makes its own share: by planned
// start, then study order. A rank that makes its runs in this order never waits for a rank busy
// with a run after the one it waits at, so groups cannot wait on each other in a cycle.
std::vector<PlannedRun> plan_runs(const std::vector<double>& costs, const std::vector<int>& wanted, int ranks);

}  // namespace brittle
