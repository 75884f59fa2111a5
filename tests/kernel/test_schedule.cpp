// A process of a split run is one more band (kernel/schedule.hpp, set_rows): kernels that each
// evaluate only their rows, fed the same displacements and each other's s_crit in the rows
// their stencil reaches, give the whole kernel's accelerations, bond states and broken energies
// row for row, at every step of a run that cracks. No MPI here: the kernels share a process.
#include "kernel/fast_kernel.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

namespace brittle {
namespace {

void expect_split_matches_whole(const std::string& model, const std::vector<int>& starts) {
  using S = double;
  using Acc = PlainSum<S>;
  const auto fig4a = test::read_json(std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/fig4a.json");
  const Scene scene = test::load(fig4a, {{"grid.nx", "60"}, {"grid.ny", "24"}, {"fracture.model", model}}).scene;
  Engine<S, Acc> engine(scene, 1);
  const Grid<S> grid = make_grid<S>(scene.grid);
  const LawConstants<S> law = law_constants<S>(scene, grid);
  const std::int64_t nx = grid.shape.nx, n = grid.shape.nodes();
  std::vector<std::unique_ptr<FastKernel<S, Acc>>> parts;
  for (size_t p = 0; p + 1 < starts.size(); ++p) {
    parts.push_back(std::make_unique<FastKernel<S, Acc>>(kernel_setup(scene, 1), grid, law));
    ASSERT_TRUE(parts.back()->set_rows(starts[p], starts[p + 1]));
  }
  std::vector<S> ax(n), ay(n);
  // What the engine's kernel evaluated at step k (the constructor's evaluation, then one per step).
  auto evaluate_parts = [&](int step) {
    const State<S>& st = engine.state();
    for (auto& part : parts) part->accelerations(st.ux.data(), st.uy.data(), engine.body_force().data(), ax.data(), ay.data());
    // The halo: each part's s_crit rows to the others (the damage-dependent model only).
    for (size_t p = 0; p < parts.size(); ++p)
      for (size_t q = 0; q < parts.size(); ++q) {
        if (p == q) continue;
        const auto from = parts[p]->bond_arrays(true), to = parts[q]->bond_arrays(true);
        ASSERT_EQ(from.size(), model == "damage_dependent" ? 1u : 0u);
        for (size_t k = 0; k < from.size(); ++k)
          std::memcpy(static_cast<char*>(to[k].data) + starts[p] * nx * from[k].bytes,
                      static_cast<char*>(from[k].data) + starts[p] * nx * from[k].bytes,
                      (starts[p + 1] - starts[p]) * nx * from[k].bytes);
      }
    ASSERT_EQ(0, std::memcmp(ax.data(), st.ax.data(), n * sizeof(S))) << "a_x at step " << step;
    ASSERT_EQ(0, std::memcmp(ay.data(), st.ay.data(), n * sizeof(S))) << "a_y at step " << step;
  };
  evaluate_parts(0);
  if (::testing::Test::HasFatalFailure()) return;
  constexpr int kSteps = 1200;  // 30 us: the crack runs from about 10 us (fig4a at 60x24)
  for (int k = 1; k <= kSteps; ++k) {
    engine.step();
    evaluate_parts(k);
    if (::testing::Test::HasFatalFailure()) return;
  }
  ASSERT_GT(engine.kernel().broken_bonds(), 100) << "the run should crack";
  std::vector<std::uint8_t> whole;
  engine.kernel().append_bond_state(whole);
  const std::size_t per_node = whole.size() / n;
  const std::vector<S>& whole_energy = engine.kernel().broken_energy_per_node();
  for (size_t p = 0; p < parts.size(); ++p) {
    std::vector<std::uint8_t> bits;
    parts[p]->append_bond_state(bits);
    const std::size_t begin = starts[p] * nx * per_node, end = starts[p + 1] * nx * per_node;
    EXPECT_TRUE(std::equal(bits.begin() + begin, bits.begin() + end, whole.begin() + begin)) << "bond bits of part " << p;
    const std::vector<S>& energy = parts[p]->broken_energy_per_node();
    EXPECT_EQ(0, std::memcmp(energy.data() + starts[p] * nx, whole_energy.data() + starts[p] * nx,
                             (starts[p + 1] - starts[p]) * nx * sizeof(S)))
        << "broken energies of part " << p;
  }
}

// Three parts, the first two rows deep (fewer than the stencil's radius of 4).
TEST(ScheduleRows, SplitKernelsGiveTheWholeKernelsBitsConstant) { expect_split_matches_whole("constant", {0, 2, 13, 24}); }
TEST(ScheduleRows, SplitKernelsGiveTheWholeKernelsBitsDamageDependent) {
  expect_split_matches_whole("damage_dependent", {0, 11, 12, 24});
}

// The rule that moves band and rank edges (move_edges_toward_faster), on hand-made times.
TEST(MoveEdges, EqualTimesOrSmallDifferencesStay) {
  std::vector<int> starts{0, 80, 160};
  EXPECT_FALSE(move_edges_toward_faster(starts, {1.0, 1.0}, 8));
  // 2.5 rows' time of the slower range (1.03 / 80 per row: 0.032) is more than the 0.03 difference.
  EXPECT_FALSE(move_edges_toward_faster(starts, {1.03, 1.0}, 8));
  EXPECT_EQ(starts, (std::vector<int>{0, 80, 160}));
}

TEST(MoveEdges, HalfTheWayTowardTheFasterRangeAtMostMaxRows) {
  // Below 1.2 s for 80 rows (0.015 s a row), above 1.0 s for 80 (0.0125): equal after
  // 0.2 / 0.0275 = 7.3 rows move up; half of that, whole rows: 3.
  std::vector<int> starts{0, 80, 160};
  EXPECT_TRUE(move_edges_toward_faster(starts, {1.2, 1.0}, 8));
  EXPECT_EQ(starts, (std::vector<int>{0, 77, 160}));
  starts = {0, 80, 160};  // at most one row (the thread bands' rule)
  EXPECT_TRUE(move_edges_toward_faster(starts, {1.2, 1.0}, 1));
  EXPECT_EQ(starts, (std::vector<int>{0, 79, 160}));
  starts = {0, 80, 160};  // the other way, capped at max_rows = 2
  EXPECT_TRUE(move_edges_toward_faster(starts, {1.0, 2.0}, 2));
  EXPECT_EQ(starts, (std::vector<int>{0, 82, 160}));
}

// Ranges whose time is their rows times a per-row cost (a core 25 % or 30 % slower than the
// others), the rule applied until it stops: the times end within the rule's tolerance (2.5 rows'
// time of the slower range) of each other, within a few moves, every range with rows.
TEST(MoveEdges, TimesProportionalToRowsSettleEqualWithinTheTolerance) {
  struct Case {
    std::vector<int> starts;
    std::vector<double> cost_per_row;
  };
  for (const Case& c : {Case{{0, 81, 162}, {1.25, 1.0}}, Case{{0, 214, 428, 642}, {1.0, 1.3, 1.0}},
                        Case{{0, 3, 4, 10}, {10.0, 1.0, 1.0}}}) {
    std::vector<int> starts = c.starts;
    auto times = [&] {
      std::vector<double> t;
      for (std::size_t r = 0; r + 1 < starts.size(); ++r) t.push_back((starts[r + 1] - starts[r]) * c.cost_per_row[r]);
      return t;
    };
    int moves = 0;
    while (move_edges_toward_faster(starts, times(), 8)) ASSERT_LT(++moves, 20) << "no end to the moves";
    EXPECT_LE(moves, 6);
    EXPECT_EQ(starts.front(), c.starts.front());
    EXPECT_EQ(starts.back(), c.starts.back());
    const std::vector<double> t = times();
    for (std::size_t r = 0; r + 1 < starts.size(); ++r) {
      EXPECT_GE(starts[r + 1] - starts[r], 1);
      if (r + 2 < starts.size()) {
        const double slower = std::max(t[r] / (starts[r + 1] - starts[r]), t[r + 1] / (starts[r + 2] - starts[r + 1]));
        EXPECT_LE(std::abs(t[r] - t[r + 1]), 2.5 * slower * 1.0000001 + 1e-12) << r;
      }
    }
  }
}

}  // namespace
}  // namespace brittle
