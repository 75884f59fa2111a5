#pragma once
// When a loop over nodes is worth a thread team, and how to reduce over nodes in parallel
// without giving up the bits.
#include <omp.h>

#include <cstdint>
#include <vector>

namespace brittle {

// Below this a team's start-up and barrier cost more than the work (and under an
// oversubscribed machine a spinning barrier can cost milliseconds per step). Results do not
// depend on it: every node's update is independent.
constexpr std::int64_t kParallelMinNodes = 4096;

// The team of a parallel region asked to run on `threads` threads: 0 is OpenMP's default (all
// cores unless OMP_NUM_THREADS says otherwise). Passed down as a value (num_threads clauses),
// so that choosing a run's threads does not change the process's OpenMP settings.
inline int team_size(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

// Nodes per chunk of a chunked reduction: fixed, so the chunks (and every partial result) are
// the same whatever the number of threads.
constexpr std::int64_t kReductionChunk = 4096;

// partial(begin, end) for the chunks [0, 4096), [4096, 8192), ... of [0, n), computed in
// parallel (on `threads`, see team_size), returned in chunk order. Combining them in that order gives the same bits for
// any thread count (unlike an OpenMP reduction, whose order depends on the team). Chunks are
// dealt out round-robin: the mirror measures work only on the lower half of the plate, and
// contiguous halves would give one thread all of it.
template <class T, class Partial> std::vector<T> chunk_partials(std::int64_t n, Partial partial, int threads = 0) {
  const std::int64_t chunks = (n + kReductionChunk - 1) / kReductionChunk;
  std::vector<T> out(chunks);
#pragma omp parallel for schedule(static, 1) if (n >= kParallelMinNodes) num_threads(team_size(threads))
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::int64_t begin = c * kReductionChunk, end = begin + kReductionChunk < n ? begin + kReductionChunk : n;
    out[c] = partial(begin, end);
  }
  return out;
}

// share(j) for the rows j in [first, end) of a plate of `rows` rows of `row_nodes` nodes, computed
// in parallel (rows dealt out round-robin, as chunk_partials' chunks), into a vector with one
// element per row (the rows outside [first, end) value-initialized). Rows are the chunks of the
// sums that a run split over processes computes: each process its own rows' shares, whole rows
// as the ranks own them, and rank 0 combines every row's in row order (Engine::row_shares_to_root), so
// the bits depend neither on the threads nor on the split.
template <class T, class Share>
std::vector<T> row_shares(int rows, int first, int end, std::int64_t row_nodes, Share share, int threads = 0) {
  std::vector<T> out(std::size_t(rows > 0 ? rows : 0));
#pragma omp parallel for schedule(static, 1) if (std::int64_t(end - first) * row_nodes >= kParallelMinNodes) \
    num_threads(team_size(threads))
  for (int j = first; j < end; ++j) out[std::size_t(j)] = share(j);
  return out;
}

}  // namespace brittle
