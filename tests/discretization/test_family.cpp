// Families: full two-sided lists, reference geometry, and the mirrored order's promise.
#include "discretization/family.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

TEST(Family, EveryBondIsListedAtBothEnds) {
  const auto scene = test::load(test::small_scene(41, 16)).scene;
  const auto grid = make_grid<double>(scene.grid);
  const auto f = make_family<double>(grid, scene.grid.horizon_factor, scene.numerics.order, scene.precrack.enabled);
  for (std::int64_t n = 0; n < grid.shape.nodes(); ++n)
    for (auto e = f.first[n]; e < f.first[n + 1]; ++e) {
      const int m = f.partner[e];
      bool back = false;
      for (auto e2 = f.first[m]; e2 < f.first[m + 1]; ++e2)
        if (f.partner[e2] == n) {
          back = true;
          // The reference bond seen from the other end is exactly the negation.
          EXPECT_EQ(f.xi_x[e2], -f.xi_x[e]);
          EXPECT_EQ(f.xi_y[e2], -f.xi_y[e]);
          EXPECT_EQ(f.xi_length[e2], f.xi_length[e]);
        }
      EXPECT_TRUE(back) << n << " -> " << m;
    }
}

TEST(Family, MirroredOrderListsMirrorImages) {
  for (auto order : {"mirrored", "search"}) {
    const auto scene = test::load(test::small_scene(41, 16), {{"numerics.order", order}}).scene;
    const auto grid = make_grid<double>(scene.grid);
    const auto f = make_family<double>(grid, scene.grid.horizon_factor, scene.numerics.order, scene.precrack.enabled);
    const GridShape& g = grid.shape;
    int mismatches = 0;
    for (int n = 0; n < g.nodes(); ++n) {
      if (g.below_crack_line(n)) continue;
      const int m = g.mirror(n);
      ASSERT_EQ(f.first[n + 1] - f.first[n], f.first[m + 1] - f.first[m]);
      for (auto k = 0; k < f.first[n + 1] - f.first[n]; ++k)
        mismatches += f.partner[f.first[m] + k] != g.mirror(f.partner[f.first[n] + k]);
    }
    if (std::string(order) == "mirrored") EXPECT_EQ(mismatches, 0);
    else EXPECT_GT(mismatches, 0) << "the search order is the same for every node, so it is not mirrored";
  }
}

TEST(Family, SymmetricFrameHasExactlyOppositeMirrorCoordinates) {
  for (auto frame : {"symmetric", "biased"}) {
    const auto scene = test::load(test::small_scene(41, 16), {{"grid.frame", frame}}).scene;
    const auto grid = make_grid<double>(scene.grid);
    int exact = 0;
    for (int n = 0; n < grid.shape.nodes(); ++n) exact += grid.y[grid.shape.mirror(n)] == -grid.y[n];
    if (std::string(frame) == "symmetric") EXPECT_EQ(exact, grid.shape.nodes());
    else EXPECT_EQ(exact, 0);  // the origin is at the corner: every y is positive
  }
}

}  // namespace
