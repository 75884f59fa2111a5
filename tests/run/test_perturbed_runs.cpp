// Perturbed runs: kind none is today's computation to the bit; every kind is bitwise
// reproducible for any thread count and rerun, breaks the mirrored order's exact symmetry, and
// (traction, velocity) gives the same bits on the fast and the reference kernel.
#include "core/parallel.hpp"
#include "io/state_hash.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <omp.h>

namespace {

using namespace brittle;

// 101 x 42 = 4242 nodes: above kParallelMinNodes, so two threads really split the loops. At
// 40 MPa the first bonds near the loaded edges break after about 15 steps (test_determinism).
LoadedScene scene_with(const Overrides& extra) {
  Overrides o = {{"loading.traction", "4e7"}, {"numerics.order", "mirrored"}, {"time.end", "5e-6"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return test::load(test::small_scene(101, 42), o);
}

struct Result {
  std::string hash;
  int asymmetric_pairs = 0;  // mirror pairs not mirrored to the bit at the end
  std::int64_t broken = 0;
};

template <class S> Result run(const LoadedScene& scene, int threads, int steps) {
  omp_set_num_threads(threads);
  Engine<S, PlainSum<S>> engine(scene.scene);
  for (int k = 0; k < steps; ++k) engine.step();
  const GridShape& g = engine.grid().shape;
  const State<S>& st = engine.state();
  Result r{state_sha256(st, engine.kernel()), 0, engine.kernel().broken_bonds()};
  for (int n = 0; n < g.nodes(); ++n) {
    if (g.below_crack_line(n)) continue;
    const int m = g.mirror(n);
    r.asymmetric_pairs += !(st.ux[n] == st.ux[m] && st.uy[n] == -st.uy[m]);
  }
  omp_set_num_threads(omp_get_num_procs());
  return r;
}

constexpr int kSteps = 120;

TEST(PerturbedRuns, KindNoneIsTheSceneWithoutTheKey) {
  static_assert(101 * 42 >= kParallelMinNodes);
  const auto without = run<double>(scene_with({}), 2, kSteps);
  const auto none = run<double>(scene_with({{"perturbation.kind", "none"}, {"perturbation.epsilon", "1e-2"}}), 2, kSteps);
  EXPECT_EQ(none.hash, without.hash);
  EXPECT_EQ(without.asymmetric_pairs, 0) << "the mirrored order in the symmetric frame is exact";
  EXPECT_GT(without.broken, 0) << "bond breaking is covered";
}

TEST(PerturbedRuns, EveryKindIsReproducibleAndBreaksTheMirrorSymmetry) {
  const auto baseline = run<double>(scene_with({}), 1, kSteps);
  for (const char* kind : {"coordinates", "traction", "velocity"}) {
    const auto scene = scene_with({{"perturbation.kind", kind}, {"perturbation.epsilon", "1e-10"}});
    const auto one = run<double>(scene, 1, kSteps);
    EXPECT_EQ(one.hash, run<double>(scene, 2, kSteps).hash) << kind << ": 1 and 2 threads";
    EXPECT_EQ(one.hash, run<double>(scene, 1, kSteps).hash) << kind << ": rerun";
    EXPECT_NE(one.hash, baseline.hash) << kind;
    EXPECT_GT(one.asymmetric_pairs, 0) << kind << ": the perturbation is mirror-asymmetric";
  }
  // float too: the pattern is converted once to the run's type.
  const auto f = scene_with({{"perturbation.kind", "velocity"}, {"perturbation.epsilon", "1e-4"}});
  EXPECT_EQ(run<float>(f, 1, kSteps).hash, run<float>(f, 2, kSteps).hash);
}

TEST(PerturbedRuns, TractionAndVelocityGiveTheSameBitsOnBothKernels) {
  for (const char* kind : {"traction", "velocity"}) {
    const Overrides p = {{"perturbation.kind", kind}, {"perturbation.epsilon", "1e-8"}};
    Overrides fast = p, reference = p;
    fast.push_back({"numerics.kernel", "fast"});
    reference.push_back({"numerics.kernel", "reference"});
    EXPECT_EQ(run<double>(scene_with(fast), 2, kSteps).hash, run<double>(scene_with(reference), 2, kSteps).hash) << kind;
  }
}

TEST(PerturbedRuns, CoordinatesResolveToTheReferenceKernel) {
  const auto scene = scene_with({{"numerics.kernel", "fast"}, {"perturbation.kind", "coordinates"}});
  EXPECT_EQ(scene.scene.numerics.kernel, KernelKind::Reference);
  EXPECT_EQ(scene.resolved["numerics"]["kernel"], "reference") << "the resolved scene records the kernel that runs";
  EXPECT_NE(kernel_reason(scene.scene).find("coordinates"), std::string::npos);
  EXPECT_EQ(kernel_reason(scene_with({}).scene), "");
  EXPECT_EQ(scene_with({}).scene.numerics.kernel, KernelKind::Fast);
}

}  // namespace
