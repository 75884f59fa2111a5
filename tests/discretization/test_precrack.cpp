// The pre-crack removes exactly the bonds whose segment crosses y = 0 at x <= 0, checked
// against an independent floating-point segment test written here.
#include "discretization/family.hpp"
#include "discretization/precrack.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;

// Independent: parametric crossing of segment P-Q with the line y = 0, in symmetric-frame units of dx.
bool crosses_by_geometry(int nx, int ny, int i, int j, int i2, int j2) {
  const double xp = i - 0.5 * (nx - 1), yp = j - 0.5 * (ny - 1);
  const double xq = i2 - 0.5 * (nx - 1), yq = j2 - 0.5 * (ny - 1);
  if (yp * yq >= 0) return false;
  const double t = yp / (yp - yq);        // where y(t) = yp + t (yq - yp) = 0
  const double x_star = xp + t * (xq - xp);
  return x_star <= 1e-9;                  // tip inclusive; the tolerance only absorbs round-off
}

TEST(Precrack, RemovesExactlyTheCrossingBonds) {
  for (auto [nx, ny] : {std::pair{41, 16}, std::pair{40, 16}, std::pair{203, 82}}) {
    const auto stencil = search_order_stencil(4.01);
    std::int64_t expected = 0, found = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& o : stencil) {
          const int i2 = i + o.di, j2 = j + o.dj;
          if (i2 < 0 || i2 >= nx || j2 < 0 || j2 >= ny) continue;
          const bool geometric = crosses_by_geometry(nx, ny, i, j, i2, j2);
          EXPECT_EQ(bond_crosses_precrack(nx, ny, i, j, i2, j2), geometric) << i << "," << j << " -> " << i2 << "," << j2;
          expected += geometric;
        }
    const auto scene = test::load(test::small_scene(nx, ny)).scene;
    const auto grid = make_grid<double>(scene.grid);
    const auto family = make_family<double>(grid, scene.grid.horizon_factor,
        scene.numerics.order, scene.precrack.enabled);
    for (auto c : family.precrack_bonds) found += c;
    EXPECT_EQ(found, expected) << nx << "x" << ny;
    EXPECT_GT(found, 0);
    // No remaining bond crosses the pre-crack.
    for (std::int64_t n = 0; n < grid.shape.nodes(); ++n)
      for (auto e = family.first[n]; e < family.first[n + 1]; ++e) {
        const int m = family.partner[e];
        EXPECT_FALSE(crosses_by_geometry(nx, ny, grid.shape.column(int(n)), grid.shape.row(int(n)),
                                         grid.shape.column(m), grid.shape.row(m)));
      }
  }
}

TEST(Precrack, BondsAheadOfTheTipSurvive) {
  // 203 x 82 has a column at x = 0: the vertical bond through the tip point is cut (x* = 0),
  // the one a column to the right (x* = dx) is not.
  const int nx = 203, ny = 82, tip = 101;  // x_101 = (101 - 101) dx = 0
  EXPECT_TRUE(bond_crosses_precrack(nx, ny, tip, 41, tip, 40));
  EXPECT_FALSE(bond_crosses_precrack(nx, ny, tip + 1, 41, tip + 1, 40));
  EXPECT_TRUE(bond_crosses_precrack(nx, ny, tip + 1, 41, tip - 1, 40));   // crosses at x* = 0
  EXPECT_FALSE(bond_crosses_precrack(nx, ny, tip + 2, 41, tip, 40));      // crosses at x* = +dx
  EXPECT_FALSE(bond_crosses_precrack(nx, ny, 0, 41, 0, 42));              // does not cross y = 0
}

}  // namespace
