// The reference kernel's conventions of the authors' code (docs/authors-code-conventions.md; kernel/bond_conventions.hpp):
// the in-loop damage update's order dependence, its determinism, and unbreakable edge rows.
#include "io/state_hash.hpp"
#include "kernel/reference_kernel.hpp"
#include "observers/crack_tracker.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <omp.h>

namespace {

using namespace brittle;
using DoubleEngine = Engine<double, PlainSum<double>>;

// Mirror pairs whose displacement, velocity or damage is not exactly mirrored.
int asymmetric_pairs(const DoubleEngine& engine) {
  const GridShape& g = engine.grid().shape;
  const State<double>& st = engine.state();
  std::vector<double> damage;
  engine.kernel().damage(damage);
  int count = 0;
  for (int n = 0; n < g.nodes(); ++n) {
    if (g.below_crack_line(n)) continue;
    const int m = g.mirror(n);
    count += !(st.ux[n] == st.ux[m] && st.uy[n] == -st.uy[m] && st.vx[n] == st.vx[m] && st.vy[n] == -st.vy[m] &&
               damage[n] == damage[m]);
  }
  return count;
}

// 61 x 24, 12 MPa, eq. 11 with the paper's alpha = beta = 0.2, gamma = 1.4; the mirrored
// family order in the symmetric frame, so round-off cannot break the mirror symmetry.
LoadedScene mirrored_damage_dependent(const std::string& update) {
  nlohmann::json j = test::small_scene(61, 24);
  j["fracture"]["model"] = "damage_dependent";
  return test::load(j, {{"numerics.order", "mirrored"}, {"conventions.damage_update", update}});
}

TEST(BondConventions, InLoopUpdateBreaksTheMirrorSymmetryThatTheLaggedOneKeeps) {
  // 600 steps = 15 us: the crack leaves the notch and damage passes alpha = 0.2 near it.
  const int steps = 600;
  DoubleEngine lagged(mirrored_damage_dependent("lagged").scene, 1);
  DoubleEngine in_loop(mirrored_damage_dependent("in_loop").scene, 1);
  int lagged_bad = 0, first_in_loop_bad = -1;
  for (int k = 1; k <= steps; ++k) {
    lagged.step();
    in_loop.step();
    lagged_bad += asymmetric_pairs(lagged);
    if (first_in_loop_bad < 0 && asymmetric_pairs(in_loop) > 0) first_in_loop_bad = k;
  }
  EXPECT_GT(lagged.kernel().broken_bonds(), 100) << "the case must break bonds for the test to mean anything";
  EXPECT_EQ(lagged_bad, 0) << "the lagged update is mirror-symmetric by construction";
  EXPECT_GT(first_in_loop_bad, 0) << "the in-loop update favours the lower-numbered end (bottom half)";
  EXPECT_GT(asymmetric_pairs(in_loop), 0);
}

TEST(BondConventions, InLoopUpdateChangesNothingWithConstantCriticalStretch) {
  // docs/authors-code-conventions.md: with s_crit = s0 both ends compare the same stretch with
  // the same threshold, so refreshing damage inside the loop cannot change a decision.
  std::string hashes[2];
  int k = 0;
  for (const char* update : {"lagged", "in_loop"}) {
    DoubleEngine engine(test::load(test::small_scene(61, 24), {{"conventions.damage_update", update}}).scene, 1);
    for (int step = 0; step < 600; ++step) engine.step();
    EXPECT_GT(engine.kernel().broken_bonds(), 100);
    hashes[k++] = state_sha256(engine.state(), engine.kernel());
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

TEST(BondConventions, InLoopUpdateGivesTheSameBitsForOneAndTwoThreads) {
  // 101 x 42 = 4242 nodes: above kParallelMinNodes, so the parallel parts of the step (the
  // integrator, the damage refresh) really run on two threads. 40 MPa breaks bonds early.
  nlohmann::json j = test::small_scene(101, 42);
  j["fracture"]["model"] = "damage_dependent";
  j["loading"]["traction"] = 40e6;
  std::string hashes[2];
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    DoubleEngine engine(test::load(j, {{"conventions.damage_update", "in_loop"}}).scene, threads);
    for (int step = 0; step < 60; ++step) engine.step();
    EXPECT_GT(engine.kernel().broken_bonds(), 0);
    hashes[threads - 1] = state_sha256(engine.state(), engine.kernel());
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

TEST(BondConventions, UnbreakableEdgeRowsKeepEveryBond) {
  // 60 MPa on 41 x 16: the loaded rows themselves break within 40 steps when they may (measured).
  nlohmann::json j = test::small_scene(41, 16);
  j["loading"]["traction"] = 60e6;
  for (const char* rows : {"breakable", "unbreakable"}) {
    DoubleEngine engine(test::load(j, {{"conventions.edge_rows", rows}}).scene, 1);
    // Until bonds break somewhere (the rows when they may, else the plate from the notch).
    for (int step = 0; step < 400 && engine.kernel().broken_bonds() < 50; ++step) engine.step();
    std::vector<double> damage;
    engine.kernel().damage(damage);
    const GridShape& g = engine.grid().shape;
    double edge_damage = 0;
    for (int i = 0; i < g.nx; ++i) edge_damage += damage[g.index(i, 0)] + damage[g.index(i, g.ny - 1)];
    EXPECT_GT(engine.kernel().broken_bonds(), 0) << rows;
    if (std::string(rows) == "breakable") EXPECT_GT(edge_damage, 0);
    else EXPECT_EQ(edge_damage, 0);
  }
}

}  // namespace

namespace {

// Seven nodes by hand: node 0 has five bonds (one broken: D_0 = 0.2, at alpha, so s_crit = s0),
// node 1 two (one broken: D_1 = 0.5, s_crit = s0 (1 + 0.2 (0.5 - 0.2) / 0.5) = 1.12 s0). The
// bond 0-1 is stretched to 1.06 s0, every other intact bond not at all.
std::vector<double> damage_after_one_evaluation(DamagePair pair) {
  Family<double> f;
  f.stencil.assign(8, Offset{});
  const std::vector<std::vector<int>> partners = {{1, 2, 3, 4, 5}, {0, 6}, {0}, {0}, {0}, {0}, {1}};
  const std::vector<std::pair<double, double>> x = {{0, 0}, {1, 0}, {0, 1}, {0, -1}, {-1, 0}, {-1, -1}, {2, 0}};
  f.first.push_back(0);
  for (size_t n = 0; n < partners.size(); ++n) {
    for (size_t k = 0; k < partners[n].size(); ++k) {
      const int m = partners[n][k];
      f.partner.push_back(m);
      f.slot.push_back(std::uint8_t(k));
      f.xi_x.push_back(x[m].first - x[n].first);
      f.xi_y.push_back(x[m].second - x[n].second);
      f.xi_length.push_back(std::hypot(f.xi_x.back(), f.xi_y.back()));
    }
    f.first.push_back(std::int64_t(f.partner.size()));
    f.initial_bonds.push_back(std::int32_t(partners[n].size()));
    f.precrack_bonds.push_back(0);
  }
  LawConstants<double> law;
  law.c_volume = 1, law.volume = 1, law.density = 1, law.s0 = 1e-3;
  law.damage_dependent = {law.s0, 0.2, 0.2, 1.4};  // the paper's eq. 11 parameters
  law.fracture.model = FractureModel::DamageDependent;
  BondConventions<double> conventions;
  conventions.pair = pair;
  ReferenceKernel<double, PlainSum<double>> kernel(f, law, 1, conventions);
  // Intact bits, one byte per node: 0-5 and 1-6 broken (from both ends).
  kernel.restore_bond_state({0x0F, 0x01, 0x01, 0x01, 0x01, 0x00, 0x00}, std::vector<double>(7, 0.0));
  std::vector<double> ux(7, 0.0), uy(7, 0.0), by(7, 0.0), ax(7), ay(7);
  ux[1] = 1.06e-3;  // |xi_01| = 1, so s = 1.06 s0 (to rounding)
  kernel.accelerations(ux.data(), uy.data(), by.data(), ax.data(), ay.data());
  std::vector<double> damage;
  kernel.damage(damage);
  return damage;
}

TEST(BondConventions, MaxDamagePairingRaisesTheThresholdOfABondToADamagedNode) {
  const std::vector<double> min_pair = damage_after_one_evaluation(DamagePair::MinCritical);
  const std::vector<double> max_pair = damage_after_one_evaluation(DamagePair::MaxDamage);
  // min(s_crit(0.2), s_crit(0.5)) = s0 < 1.06 s0: the bond breaks at both ends (D = 2/5, 2/2).
  EXPECT_DOUBLE_EQ(min_pair[0], 0.4);
  EXPECT_DOUBLE_EQ(min_pair[1], 1.0);
  // s_crit(max(0.2, 0.5)) = 1.12 s0 > 1.06 s0: it holds.
  EXPECT_DOUBLE_EQ(max_pair[0], 0.2);
  EXPECT_DOUBLE_EQ(max_pair[1], 0.5);
}

}  // namespace

namespace {

// Convention 7 (precrack.counts_as_damage) and what the crack tracker reads instead.
std::vector<double> field(const DoubleEngine& engine, bool excluding_precrack) {
  std::vector<double> d;
  if (excluding_precrack) engine.kernel().damage_excluding_precrack(d);
  else engine.kernel().damage(d);
  return d;
}

TEST(BondConventions, PrecutBondsCountedAsDamageLookLikeACrackUnlessLeftOut) {
  for (const char* kernel : {"fast", "reference"}) {
    DoubleEngine engine(
        test::load(test::small_scene(61, 24), {{"precrack.counts_as_damage", "true"}, {"numerics.kernel", kernel}}).scene, 1);
    const GridShape& g = engine.grid().shape;
    const CrackOptions options{0.35, 0.004, 4.01 * g.dx};
    // At t = 0 no bond has broken: the nodes along the pre-crack miss up to 20 of their 48
    // bonds (20/48 = 0.42 >= 0.35), so the convention's own field shows a crack there.
    const std::vector<double> counted = field(engine, false);
    EXPECT_GT(*std::max_element(counted.begin(), counted.end()), options.threshold) << kernel;
    EXPECT_GT(find_crack(g, counted, options).damaged_nodes, 0) << kernel;
    const std::vector<double> tracked = field(engine, true);
    EXPECT_EQ(*std::max_element(tracked.begin(), tracked.end()), 0.0) << kernel;
    EXPECT_EQ(find_crack(g, tracked, options).damaged_nodes, 0) << kernel;
  }
}

TEST(BondConventions, DamageExcludingPrecrackIsTheDamageWithoutConventionSeven) {
  // Constant s_crit: counting the pre-cut bonds changes no decision (no bond reads D), so after
  // 600 steps (bonds broken) both runs have the same bits, and the tracker's field of the run
  // with the convention is, bit for bit, the damage of the run without it.
  for (const char* kernel : {"fast", "reference"}) {
    DoubleEngine with(
        test::load(test::small_scene(61, 24), {{"precrack.counts_as_damage", "true"}, {"numerics.kernel", kernel}}).scene, 1);
    DoubleEngine without(test::load(test::small_scene(61, 24), {{"numerics.kernel", kernel}}).scene, 1);
    for (int step = 0; step < 600; ++step) {
      with.step();
      without.step();
    }
    EXPECT_GT(without.kernel().broken_bonds(), 100) << kernel;
    EXPECT_EQ(state_sha256(with.state(), with.kernel()), state_sha256(without.state(), without.kernel())) << kernel;
    EXPECT_EQ(field(with, true), field(without, false)) << kernel;
    EXPECT_EQ(field(without, true), field(without, false)) << kernel << ": without the convention the two fields agree";
    EXPECT_NE(field(with, false), field(without, false)) << kernel;
  }
}

}  // namespace
