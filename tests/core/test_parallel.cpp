// chunk_partials: fixed chunks of kReductionChunk nodes, returned in chunk order, the same
// partition whatever the number of threads (which is what keeps reductions built on it
// bit-identical across thread counts).
#include "core/parallel.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <utility>

namespace brittle {
namespace {

TEST(ChunkPartials, FixedChunksInOrderForAnyThreadCount) {
  const std::int64_t n = 3 * kReductionChunk + 5;  // three full chunks and a short one
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const auto chunks = chunk_partials<std::pair<std::int64_t, std::int64_t>>(
        n, [](std::int64_t begin, std::int64_t end) { return std::make_pair(begin, end); });
    ASSERT_EQ(chunks.size(), 4u) << threads << " threads";
    for (size_t c = 0; c < chunks.size(); ++c) {
      EXPECT_EQ(chunks[c].first, std::int64_t(c) * kReductionChunk);
      EXPECT_EQ(chunks[c].second, c + 1 < chunks.size() ? std::int64_t(c + 1) * kReductionChunk : n);
    }
  }
  omp_set_num_threads(1);
}

TEST(ChunkPartials, EmptyRangeHasNoChunks) {
  EXPECT_TRUE(chunk_partials<int>(0, [](std::int64_t, std::int64_t) { return 1; }).empty());
}

}  // namespace
}  // namespace brittle
