// The authors' code's discretisation (docs/authors-code-conventions.md, conventions 1 and 2): vertex nodes with
// tributary volumes, the strict family, and the linear partial-volume factor against the
// exact area of a partner's cell inside the horizon.
#include "discretization/family.hpp"
#include "discretization/vertex_grid.hpp"
#include "kernel/bond_conventions.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace brittle;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The paper's plate (Fig. 1): 0.1 x 0.04 m.
constexpr double kLength = 0.1, kWidth = 0.04;

TEST(VertexGrid, TributaryVolumesSumToThePlateArea) {
  for (auto [nx, ny] : {std::pair{203, 82}, {404, 162}, {41, 16}}) {
    // The fractions are sums of 1, 1/2 and 1/4, exact in double: (nx-1)(ny-1) cells of dx dy.
    double fractions = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) fractions += vertex_volume_fraction(nx, ny, i, j);
    EXPECT_EQ(fractions, double(nx - 1) * double(ny - 1)) << nx << "x" << ny;
    // dx, dy and the two products round once each: at most 4 ulps of L W apart.
    const double dx = kLength / (nx - 1), dy = kWidth / (ny - 1);
    EXPECT_NEAR(fractions * dx * dy, kLength * kWidth, 4 * kEps * kLength * kWidth) << nx << "x" << ny;
    EXPECT_EQ(vertex_volume_fraction(nx, ny, 0, 0), 0.25);
    EXPECT_EQ(vertex_volume_fraction(nx, ny, 5, 0), 0.5);
    EXPECT_EQ(vertex_volume_fraction(nx, ny, 0, 5), 0.5);
    EXPECT_EQ(vertex_volume_fraction(nx, ny, 5, 5), 1.0);
  }
}

TEST(VertexGrid, NodesRunEdgeToEdgeAndMirrorRowsAreExactlyOpposite) {
  const auto scene = test::load(test::small_scene(41, 16), {{"conventions.node_placement", "vertex"}}).scene;
  const Grid<double> grid = make_grid<double>(scene.grid);
  const GridShape& g = grid.shape;
  // x_0 = -(nx-1)/2 dx with dx = L/(nx-1): -L/2 up to the rounding of dx and the product.
  EXPECT_NEAR(grid.x[g.index(0, 0)], -kLength / 2, 2 * kEps * kLength);
  EXPECT_NEAR(grid.x[g.index(g.nx - 1, 0)], kLength / 2, 2 * kEps * kLength);
  EXPECT_NEAR(grid.y[g.index(0, 0)], -kWidth / 2, 2 * kEps * kWidth);
  EXPECT_NEAR(grid.y[g.index(0, g.ny - 1)], kWidth / 2, 2 * kEps * kWidth);
  for (int j = 0; j < g.ny; ++j) EXPECT_EQ(grid.y[g.index(3, j)], -grid.y[g.index(3, g.mirror_row(j))]);
  EXPECT_EQ(g.sym_y(0), -g.sym_y(g.ny - 1));
}

TEST(VertexGrid, StrictFamilyIsTheIntegerStencilOnThePaperGrids) {
  // docs/authors-code-conventions.md: on all three paper grids the strict test with
  // delta = 4.01 max(dx, dy) keeps the 48 offsets of the cell-centred stencil.
  const auto square = search_order_stencil(4.01);
  ASSERT_EQ(square.size(), 48u);
  for (auto [nx, ny] : {std::pair{203, 82}, {404, 162}, {803, 322}}) {
    const auto v = vertex_stencil(4.01, kLength / (nx - 1), kWidth / (ny - 1));
    ASSERT_EQ(v.size(), square.size()) << nx;
    for (size_t k = 0; k < v.size(); ++k) EXPECT_TRUE(v[k].di == square[k].di && v[k].dj == square[k].dj) << k;
  }
  // Strict: at m = 4 exactly the axial offsets at 4 spacings are on the rim and left out.
  EXPECT_EQ(vertex_stencil(4.0, 1.0, 1.0).size(), search_order_stencil(4.0).size() - 4);
}

// Area of the square [cx - h/2, cx + h/2] x [cy - h/2, cy + h/2] inside the disk of radius R
// about the origin, over h^2: the chord length in y at each x, exact, integrated by the
// midpoint rule with `steps` points. The chord is smooth except for a square-root end where
// the disk's rim leaves the column band (x = R), so the error falls like steps^-1.5.
double exact_area_fraction(double cx, double cy, double h, double R, int steps) {
  double sum = 0;
  const double w = h / steps;
  for (int k = 0; k < steps; ++k) {
    const double x = cx - h / 2 + (k + 0.5) * w;
    if (std::abs(x) >= R) continue;
    const double half = std::sqrt(R * R - x * x);
    const double lo = std::max(cy - h / 2, -half), hi = std::min(cy + h / 2, half);
    if (hi > lo) sum += (hi - lo) * w;
  }
  return sum / (h * h);
}

TEST(PartialVolume, LinearFactorAgainstTheExactCellArea) {
  const double h = 1, m = 4.01, delta = m * h, r = h / 2;
  // The quadrature itself: a cell wholly inside gives 1 (up to the rounding of 2e5 additions,
  // 2e5 x 1.1e-16 = 2.2e-11), one wholly outside 0.
  EXPECT_NEAR(exact_area_fraction(1, 1, h, delta, 200000), 1.0, 2.5e-11);
  EXPECT_EQ(exact_area_fraction(5, 5, h, delta, 1000), 0.0);
  for (const Offset& o : search_order_stencil(m)) {
    const double length = std::hypot(o.di * h, o.dj * h);
    const double beta = partial_volume_factor(length, delta, r);
    const double exact = exact_area_fraction(o.di * h, o.dj * h, h, delta, 200000);
    // The linear factor is the exact fraction of a cell cut by a straight rim perpendicular to
    // xi. For an axial cell the true rim x = sqrt(delta^2 - y^2) lies inside that straight line
    // by y^2 / (2 delta) + y^4 / (8 delta^3) + ..., which over the cell (|y| <= h/2) removes
    // h / (24 delta) + h^3 / (640 delta^3) of it: 0.010392 + 0.000024 at m = 4.01 (the next
    // term is ~1e-8). That bounds every in-family partner here (the (3, 2) cells are off by 0.003).
    const double axial = h / (24 * delta) + std::pow(h / delta, 3) / 640;
    EXPECT_LE(std::abs(beta - exact), axial + 1e-6) << o.di << "," << o.dj << " beta " << beta << " exact " << exact;
    if ((o.dj == 0 && std::abs(o.di) == 4) || (o.di == 0 && std::abs(o.dj) == 4)) {
      // Axial: beta = 0.51 exactly, and the rim's bulge is its whole error (the quadrature's
      // error is < 1e-7 at 2e5 points: a square-root end, steps^-1.5).
      EXPECT_NEAR(beta, 0.51, 1e-12);
      EXPECT_NEAR(beta - exact, axial, 1e-6);
    }
  }
  // The factor's own shape: 1 up to delta - r, 1/2 at the rim, 0 beyond delta + r.
  EXPECT_EQ(partial_volume_factor(delta - r, delta, r), 1.0);
  EXPECT_NEAR(partial_volume_factor(delta, delta, r), 0.5, 1e-15);
  EXPECT_EQ(partial_volume_factor(delta + 2 * r, delta, r), 0.0);
}

TEST(PartialVolume, InteriorPartnerVolumeIsTheCodesSum) {
  // 36 whole cells, 4 axial at 4.51 - 4 and 8 at (3, 2)/(2, 3) at 4.51 - sqrt(13) (the beta
  // formula at r = h/2, delta = 4.01 h): 45.28 h^2, docs/authors-code-conventions.md.
  const auto scene = test::load(test::small_scene(41, 16), {{"conventions.partial_volume", "linear"}}).scene;
  const Grid<double> grid = make_grid<double>(scene.grid);
  const Family<double> family = make_family<double>(grid, 4.01, FamilyOrder::Search, false);
  const BondConventions<double> c = make_bond_conventions(scene.conventions, grid, family, 4.01);
  const int n = grid.shape.index(20, 8);
  double sum = 0;
  for (auto e = family.first[n]; e < family.first[n + 1]; ++e) sum += c.partner_weight[e];
  EXPECT_NEAR(sum, 36 + 4 * 0.51 + 8 * (4.51 - std::sqrt(13.0)), 1e-12);
}

}  // namespace
