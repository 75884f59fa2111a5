// Same scene, build and scalar type: the same bits for any thread count and on every rerun.
#include "core/parallel.hpp"
#include "io/state_hash.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <omp.h>

namespace {

using namespace brittle;

template <class S> class Determinism : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double, float128, DoubleDouble>;
TYPED_TEST_SUITE(Determinism, Scalars);

template <class S, class Acc> std::string hash_after(const LoadedScene& scene, int threads, int steps) {
  omp_set_num_threads(threads);
  Engine<S, Acc> engine(scene.scene);
  for (int k = 0; k < steps; ++k) engine.step();
  EXPECT_GT(engine.kernel().broken_bonds(), 0) << "the run should break bonds, so bond bookkeeping is covered";
  return state_sha256(engine.state(), engine.kernel());
}

TYPED_TEST(Determinism, SameHashForOneAndTwoThreadsAndReruns) {
  using S = TypeParam;
  // 101 x 42 = 4242 nodes: above kParallelMinNodes, so the loops really run on two threads.
  // 40 MPa breaks the first bonds near the loaded edges after ~15 steps (202 bonds by step
  // 20, measured); float128 (software arithmetic, ~100x slower) stops soon after that.
  static_assert(101 * 42 >= kParallelMinNodes);
  const int steps = std::is_same_v<S, float128> ? 24 : 200;
  for (const char* model : {"constant", "damage_dependent"}) {
    const auto scene = test::load(test::small_scene(101, 42), {{"loading.traction", "4e7"},
                                                               {"fracture.model", model},
                                                               {"time.end", "5e-6"}});
    const auto one = hash_after<S, PlainSum<S>>(scene, 1, steps);
    EXPECT_EQ(one, (hash_after<S, PlainSum<S>>(scene, 2, steps))) << model;
    EXPECT_EQ(one, (hash_after<S, PlainSum<S>>(scene, 1, steps))) << model << ": rerun";
    const auto kahan = hash_after<S, KahanSum<S>>(scene, 1, steps);
    EXPECT_EQ(kahan, (hash_after<S, KahanSum<S>>(scene, 2, steps))) << model;
    EXPECT_NE(one, kahan) << "plain and Kahan sums round differently, so the states differ";
  }
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
