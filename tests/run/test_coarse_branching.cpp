// The paper's coarse case (Fig. 7a's grid, docs/problem.md): 203 x 82, 12 MPa, constant s0, symmetric frame,
// 46 us. The crack runs from the notch tip toward the right edge and branches once into two
// lasting branches. Reference numbers: the LAMMPS deck (bench/lammps/README.md) finds on
// 404 x 162 a single branching, tips at (41.21, +-15.47) mm at 46 us.
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

TEST(CoarseBranching, BranchesOnceIntoTwoLastingBranches) {
  test::TempDir dir;
  auto scene = test::load(test::read_json(std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/fig4a.json"),
                          {{"grid.nx", "203"}, {"grid.ny", "82"}, {"name", "coarse"}, {"outputs.energies.every", "0"}});
  const auto s = run_scene(scene, {dir.path(), 0, true, false});
  const auto& crack = s["crack"];
  ASSERT_EQ(crack["lasting_branches"], 2) << crack.dump();
  ASSERT_EQ(crack["branch_points"].size(), 1u) << crack.dump();
  const double bx = crack["branch_points"][0]["x"], by = crack["branch_points"][0]["y"];
  const double bt = crack["branch_points"][0]["time"];
  // Branching ahead of the notch tip (x = 0), near the crack line, after the crack started.
  EXPECT_GT(bx, 0.010);
  EXPECT_LT(bx, 0.030);
  EXPECT_LT(std::abs(by), 0.002);
  EXPECT_GT(bt, 15e-6);
  EXPECT_LT(bt, 35e-6);
  for (const auto& tip : crack["tips"]) {
    const double x = tip[0], y = tip[1];
    EXPECT_GT(x, bx + 0.01) << "each branch runs on toward the right edge";
    EXPECT_GT(std::abs(y), 0.005) << "the branches open away from the crack line";
  }
  // One branch above and one below, nearly mirror images (constant s0 keeps it almost symmetric).
  const double y0 = crack["tips"][0][1], y1 = crack["tips"][1][1];
  EXPECT_LT(y0 * y1, 0);
  EXPECT_NEAR(crack["tips"][0][0].get<double>(), crack["tips"][1][0].get<double>(), 0.002);
  EXPECT_GT(crack["mirror_symmetry"].get<double>(), 0.95);
  std::printf("coarse: branch point (%.2f, %.2f) mm at %.1f us; tips", bx * 1e3, by * 1e3, bt * 1e6);
  for (const auto& tip : crack["tips"]) std::printf(" (%.2f, %.2f) mm", tip[0].get<double>() * 1e3, tip[1].get<double>() * 1e3);
  std::printf("\n");
}

}  // namespace
