// The paper's claim turned into a test: with the mirrored family order in the symmetric frame
// every mirror pair stays mirrored to the bit, at every step, through branching; with the
// search order (the paper's Fig. 3) round-off breaks the symmetry. Double-double too: every
// operation of core/double_double.hpp is made of IEEE operations rounded to nearest, which
// commute with negation, so the mirror node's terms, computed from negated y components in the
// same order, are the exact negatives of the node's.
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

template <class S> class MirrorSymmetry : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double, float128, DoubleDouble>;
TYPED_TEST_SUITE(MirrorSymmetry, Scalars);

// float128 and double-double compute in software (~100x and ~10x double per bond update on
// the fast kernel, bench/notes.md).
template <class S> constexpr bool in_software = std::is_same_v<S, float128> || std::is_same_v<S, DoubleDouble>;
template <class S> Overrides with_kernel(Overrides o) { return o; }

// Number of mirror pairs (n, m) with u_x(n) != u_x(m) or u_y(n) != -u_y(m), bit for bit (for
// double-double: both doubles of each value, DoubleDouble's operator==).
template <class S> int asymmetric_pairs(const GridShape& g, const State<S>& st) {
  int count = 0;
  for (int n = 0; n < g.nodes(); ++n) {
    if (g.below_crack_line(n)) continue;
    const int m = g.mirror(n);
    count += !(st.ux[n] == st.ux[m] && st.uy[n] == -st.uy[m] && st.vx[n] == st.vx[m] && st.vy[n] == -st.vy[m]);
  }
  return count;
}

TYPED_TEST(MirrorSymmetry, MirroredOrderIsExactThroughBranching) {
  using S = TypeParam;
  // 12 MPa, constant s0. 101 x 40 branches at ~27 us (measured: branch point (20.8, 0.5) mm,
  // tips (38.6, +-9.4) mm at 40 us). float128 runs in software, ~100x slower: it uses the
  // 51 x 20 grid, which branches at ~27.5 us (measured: branch point (9.8, 2.9) mm, tips
  // (25.5, +-10.8) mm at 40 us), and stops at 28 us, just after; so does double-double.
  const bool quad = in_software<S>;
  const auto scene = test::load(test::small_scene(quad ? 51 : 101, quad ? 20 : 40),
                                with_kernel<S>({{"numerics.order", "mirrored"}, {"time.end", quad ? "2.8e-5" : "4e-5"}}));
  Engine<S, PlainSum<S>> engine(scene.scene);
  const int steps = quad ? 1120 : 1600;
  int first_bad_step = -1;
  for (int k = 1; k <= steps && first_bad_step < 0; ++k) {
    engine.step();
    if (asymmetric_pairs(engine.grid().shape, engine.state())) first_bad_step = k;
  }
  EXPECT_EQ(first_bad_step, -1) << "mirror symmetry broke at step " << first_bad_step;
  // Through branching: bonds broke along two branches (the crack tracker's view is tested elsewhere).
  EXPECT_GT(engine.kernel().broken_bonds(), quad ? 500 : 1000);
}

TYPED_TEST(MirrorSymmetry, MirroredOrderIsExactWithKahanAndDamageDependentToo) {
  using S = TypeParam;
  // float128 stops at 7.5 us, before the crack starts; double-double (about 10 times faster
  // than float128 here) goes on to 30 us, through branching, so that its damage-dependent
  // critical stretch is exercised.
  const bool quad = std::is_same_v<S, float128>;
  const auto scene = test::load(test::small_scene(51, 20), with_kernel<S>({{"numerics.order", "mirrored"},
                                                                           {"numerics.accumulator", "kahan"},
                                                                           {"fracture.model", "damage_dependent"},
                                                                           {"time.end", "3e-5"}}));
  Engine<S, KahanSum<S>> engine(scene.scene);
  const int steps = quad ? 300 : 1200;
  for (int k = 1; k <= steps; ++k) {
    engine.step();
    ASSERT_EQ(asymmetric_pairs(engine.grid().shape, engine.state()), 0) << "step " << k;
  }
  if (!quad) {
    EXPECT_GT(engine.kernel().broken_bonds(), 500) << "bonds broke, so the damage fed back into s_crit";
  }
}

TYPED_TEST(MirrorSymmetry, SearchOrderBreaksIt) {
  using S = TypeParam;
  // The same scene with the paper's search order: the k-th terms of mirror nodes' sums are not
  // mirror images, so their round-off differs within a few steps.
  const auto scene = test::load(test::small_scene(61, 24), with_kernel<S>({{"numerics.order", "search"}, {"time.end", "3e-5"}}));
  Engine<S, PlainSum<S>> engine(scene.scene);
  int pairs = 0;
  for (int k = 1; k <= 100 && !pairs; ++k) {
    engine.step();
    pairs = asymmetric_pairs(engine.grid().shape, engine.state());
  }
  EXPECT_GT(pairs, 0);
}

TYPED_TEST(MirrorSymmetry, BiasedFrameBreaksItEvenWithMirroredOrder) {
  using S = TypeParam;
  // Coordinates alone: in the biased frame y_mirror != -y, so xi of mirror bonds round differently.
  const auto scene = test::load(test::small_scene(61, 24), with_kernel<S>({{"numerics.order", "mirrored"},
                                                                           {"grid.frame", "biased"},
                                                                           {"time.end", "3e-5"}}));
  Engine<S, PlainSum<S>> engine(scene.scene);
  int pairs = 0;
  for (int k = 1; k <= 100 && !pairs; ++k) {
    engine.step();
    pairs = asymmetric_pairs(engine.grid().shape, engine.state());
  }
  EXPECT_GT(pairs, 0);
}

}  // namespace
