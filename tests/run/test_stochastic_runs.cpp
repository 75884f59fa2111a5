// numerics.rounding = stochastic in whole runs: the bits depend on the seed alone (the same for
// one and two threads and on a rerun, another seed another state), the default stays round to
// nearest, and the scene refuses what it does not define.
#include "io/state_hash.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <omp.h>

namespace {

using namespace brittle;

template <class S> class StochasticRuns : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(StochasticRuns, Types);

template <class S> std::string hash_after(const LoadedScene& scene, int threads, int steps) {
  omp_set_num_threads(threads);
  Engine<S, PlainSum<S>> engine(scene.scene);
  for (int k = 0; k < steps; ++k) engine.step();
  EXPECT_GT(engine.kernel().broken_bonds(), 0) << "the run should break bonds, so the bond state is covered";
  return state_sha256(engine.state(), engine.kernel());
}

// 101 x 42 = 4242 nodes (above kParallelMinNodes: the loops run on two threads); 40 MPa breaks
// the first bonds near the loaded edges after about 15 steps (tests/run/test_determinism.cpp).
LoadedScene stochastic_scene(const char* scalar, const char* seed) {
  static_assert(101 * 42 >= kParallelMinNodes);
  return test::load(test::small_scene(101, 42), {{"loading.traction", "4e7"},
                                                 {"fracture.model", "damage_dependent"},
                                                 {"time.end", "2e-6"},
                                                 {"numerics.scalar", scalar},
                                                 {"numerics.rounding", "stochastic"},
                                                 {"numerics.rounding_seed", seed}});
}

TYPED_TEST(StochasticRuns, TheSeedAloneDecidesTheBits) {
  using T = TypeParam;
  using S = Stochastic<T>;
  const char* scalar = std::is_same_v<T, float> ? "float" : "double";
  const int steps = 40;
  const LoadedScene scene = stochastic_scene(scalar, "1");
  const std::string one = hash_after<S>(scene, 1, steps);
  EXPECT_EQ(one, hash_after<S>(scene, 2, steps)) << "two threads";
  EXPECT_EQ(one, hash_after<S>(scene, 1, steps)) << "rerun";
  EXPECT_NE(one, hash_after<S>(stochastic_scene(scalar, "2"), 1, steps)) << "another seed";
  const LoadedScene nearest = test::load(test::small_scene(101, 42), {{"loading.traction", "4e7"},
                                                                      {"fracture.model", "damage_dependent"},
                                                                      {"time.end", "2e-6"},
                                                                      {"numerics.scalar", scalar},
                                                                      {"numerics.kernel", "reference"}});
  EXPECT_NE(one, hash_after<T>(nearest, 1, steps)) << "round to nearest";
  omp_set_num_threads(omp_get_num_procs());
}

TEST(StochasticRunsScene, NearestIsTheDefault) {
  EXPECT_EQ(test::load(test::small_scene()).scene.numerics.rounding, RoundingMode::Nearest);
  EXPECT_EQ(test::load(test::small_scene()).scene.numerics.kernel, KernelKind::Fast);
}

// Each refusal names its key: "KEY | message" (test::refusal).
TEST(StochasticRunsScene, RefusesWhatItDoesNotDefine) {
  auto key_of = [](const Overrides& set) {
    const std::string r = test::refusal(set);
    return r.substr(0, r.find(" | "));
  };
  EXPECT_EQ(key_of({{"numerics.rounding", "stochastic"}, {"numerics.scalar", "long double"}}), "numerics.rounding");
  EXPECT_EQ(key_of({{"numerics.rounding", "stochastic"}, {"numerics.scalar", "double-double"}}), "numerics.rounding");
  EXPECT_EQ(key_of({{"numerics.rounding", "stochastic"}, {"numerics.single_precision_part", "force_sums"}}),
            "numerics.rounding");
  EXPECT_EQ(key_of({{"numerics.rounding_seed", "-1"}}), "numerics.rounding_seed");
  EXPECT_EQ(key_of({{"numerics.rounding", "upward"}}), "numerics.rounding");
}

}  // namespace
