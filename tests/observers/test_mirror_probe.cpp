// The first time the damage fields of mirror nodes differ: exact comparison of D(i, j) with
// D(i, ny-1-j), sampled with the mirror pair. Known cases: the mirrored order in the symmetric
// frame never differs; a bond broken by hand on one side differs at once.
#include "discretization/stencil.hpp"
#include "observers/mirror_probe.hpp"
#include "run/engine.hpp"
#include "run/recorder.hpp"
#include "run/runner.hpp"
#include "scene/derived.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

namespace brittle {
namespace {

TEST(DamageIsMirrored, ComparesMirrorRowsExactly) {
  GridShape g;
  g.nx = 3;
  g.ny = 4;
  g.dx = 1;
  std::vector<double> d(12, 0.0);
  EXPECT_TRUE(damage_is_mirrored(g, d));
  d[g.index(1, 0)] = 0.25;
  d[g.index(1, 3)] = 0.25;  // its mirror: row ny-1-0
  EXPECT_TRUE(damage_is_mirrored(g, d));
  d[g.index(1, 3)] = std::nextafter(0.25, 1.0);  // one ulp: an exact comparison must see it
  EXPECT_FALSE(damage_is_mirrored(g, d));
}

// The whole-field measure and the damage comparison run over chunks of nodes in parallel.
// Against a plain serial scan (the definition) on a grid of several chunks, for 1-3 threads:
// the same bits, and a one-ulp asymmetry in the last chunk is still seen.
TEST(WholeFieldDivergence, ChunkedScanEqualsTheSerialScanForAnyThreadCount) {
  GridShape g;
  g.nx = 203;  // 203 x 82: 16646 nodes, five chunks of kReductionChunk
  g.ny = 82;
  g.dx = 1;
  State<double> st;
  st.resize(g.nodes());
  std::uint64_t bits = 0x9E3779B97F4A7C15ull;  // a fixed pseudo-random state (xorshift64)
  auto next = [&] {
    bits ^= bits << 13, bits ^= bits >> 7, bits ^= bits << 17;
    return double(bits >> 11) * 0x1.0p-53 - 0.5;
  };
  for (std::int64_t n = 0; n < g.nodes(); ++n) st.ux[n] = next(), st.uy[n] = next();
  using W = Wide<double>;
  W worst(0), largest(0);
  for (int n = 0; n < g.nodes(); ++n) {
    const W ux(st.ux[n]), uy(st.uy[n]);
    largest = std::max(largest, W(sqrt(ux * ux + uy * uy)));
    if (!g.below_crack_line(n)) continue;
    worst = std::max({worst, W(abs(uy + W(st.uy[g.mirror(n)]))), W(abs(ux - W(st.ux[g.mirror(n)])))});
  }
  const double serial = to_double(W(worst / largest));
  std::vector<double> damage(g.nodes(), 0.5);
  const int last = g.index(g.nx - 1, g.ny - 1);  // in the last chunk; its mirror is in the first
  damage[last] = std::nextafter(0.5, 1.0);
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    EXPECT_EQ(whole_field_divergence(g, st), serial) << threads << " threads";
    EXPECT_FALSE(damage_is_mirrored(g, damage)) << threads << " threads";
  }
  damage[last] = 0.5;
  EXPECT_TRUE(damage_is_mirrored(g, damage));
  omp_set_num_threads(1);
}

// One bond above the crack line broken by hand: the bond (0, 1) of a node in the upper half,
// its intact bit cleared at both ends (canonical bits: one per search-order stencil slot).
template <class S, class Acc> void break_one_bond(Engine<S, Acc>& engine, double horizon_factor) {
  std::vector<std::uint8_t> bits;
  engine.kernel().append_bond_state(bits);
  const GridShape& g = engine.grid().shape;
  const size_t per_node = bits.size() / size_t(g.nodes());
  const auto stencil = search_order_stencil(horizon_factor);
  const int n = g.index(g.nx / 2, g.ny - 4), m = g.index(g.nx / 2, g.ny - 3);  // upper half, away from the pre-crack
  auto clear = [&](int node, int slot) { bits[node * per_node + slot / 8] &= std::uint8_t(~(1u << (slot % 8))); };
  clear(n, stencil_index(stencil, 0, 1));
  clear(m, stencil_index(stencil, 0, -1));
  engine.kernel().restore_bond_state(bits, engine.kernel().broken_energy_per_node());
}

TEST(MirrorDamage, ABondBrokenByHandDiffersAtTheNextSample) {
  const auto loaded = test::load(test::small_scene(41, 16), {{"numerics.order", "mirrored"}, {"time.end", "2e-6"}});
  Engine<double, PlainSum<double>> engine(loaded.scene);
  Recorder<double, PlainSum<double>> recorder(loaded.scene, derive(loaded.scene), engine);
  Recording<double> rec;
  const std::int64_t every = *recorder.schedule().mirror_steps.begin();  // the first mirror sample
  for (std::int64_t k = 1; k <= every; ++k) {
    engine.step();
    recorder.record(k, rec);
  }
  ASSERT_EQ(rec.series.mirror.size(), 1u);
  EXPECT_TRUE(rec.series.mirror.back().damage_mirrored) << "mirrored order, symmetric frame, elastic so far";
  EXPECT_FALSE(mirror_damage_first_difference(rec.series).has_value());

  break_one_bond(engine, loaded.scene.grid.horizon_factor);
  for (std::int64_t k = every + 1; k <= 2 * every; ++k) {
    engine.step();
    recorder.record(k, rec);
  }
  ASSERT_EQ(rec.series.mirror.size(), 2u);
  EXPECT_FALSE(rec.series.mirror.back().damage_mirrored);
  const auto first = mirror_damage_first_difference(rec.series);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(*first, rec.series.mirror.back().time);
}

TEST(MirrorDamage, MirroredOrderNeverDiffersThroughBranching) {
  // 101 x 40, 12 MPa, constant s0, mirrored order, symmetric frame: branches at ~27 us
  // (tests/run/test_mirror_symmetry.cpp); to 30 us the damage stays mirrored at every sample.
  test::TempDir dir;
  const auto loaded = test::load(test::small_scene(101, 40), {{"numerics.order", "mirrored"}, {"time.end", "3e-5"}});
  RunOptions options;
  options.out_dir = dir.path();
  options.quiet = true;
  const auto summary = run_scene(loaded, options);
  EXPECT_TRUE(summary.at("mirror_damage_first_difference").is_null());
  EXPECT_GT(summary.at("broken_bonds").get<long long>(), 1000) << "bonds broke: the comparison saw damage";
  for (const auto& m : summary.at("mirror_pair").at("damage_mirrored")) EXPECT_TRUE(m.get<bool>());
}

}  // namespace
}  // namespace brittle
