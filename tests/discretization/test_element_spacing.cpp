// The authors' per-node spacing (discretization/element_spacing.hpp, EMUNE's cal_interval), checked
// against a derivation by hand: each element's vertex k measures only its edge to vertex k + 1
// (counter-clockwise from the lower left), so corners measure one edge.
#include "discretization/element_spacing.hpp"
#include "discretization/stored_coordinates.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

Grid<double> vertex_grid(int nx, int ny, double length, double width, Frame frame = Frame::Symmetric) {
  GridSpec spec;
  spec.nx = nx, spec.ny = ny, spec.length = length, spec.width = width, spec.frame = frame, spec.vertex = true;
  return make_grid<double>(spec);
}

TEST(ElementSpacing, CornersMeasureOneEdgeEdgesTwoInteriorFour) {
  // 7 x 6 on 0.06 x 0.04: dx = 0.01 > dy = 0.008. Hand derivation (element vertices BL, BR, TR, TL,
  // each measuring the edge to the next): BL corner: its lower edge (dx) -> h = dx; BR corner: its
  // right edge (dy) -> h = dy; TR corner: its upper edge -> dx; TL corner: its left edge -> dy.
  // Every other node measures at least one horizontal and one vertical edge -> max(dx, dy) = dx.
  const Grid<double> g = vertex_grid(7, 6, 0.06, 0.04);
  const GridShape& s = g.shape;
  const double dx = 0.06 / 6, dy = 0.04 / 5;
  const std::vector<double> h = element_spacing(g);
  // The spacings are differences of coordinates, exact to a few ulps of the coordinates.
  const double tol = 1e-15;
  EXPECT_NEAR(h[s.index(0, 0)], dx, tol);
  EXPECT_NEAR(h[s.index(6, 0)], dy, tol);
  EXPECT_NEAR(h[s.index(6, 5)], dx, tol);
  EXPECT_NEAR(h[s.index(0, 5)], dy, tol);
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const bool corner = (i == 0 || i == s.nx - 1) && (j == 0 || j == s.ny - 1);
      if (!corner) {
        EXPECT_NEAR(h[s.index(i, j)], dx, tol) << i << ", " << j;
      }
    }
  // Not mirror-symmetric: the lower-left corner's mirror image is the upper-left one.
  EXPECT_NE(h[s.index(0, 0)], h[s.mirror(s.index(0, 0))]);
  EXPECT_NE(h[s.index(6, 0)], h[s.mirror(s.index(6, 0))]);
}

TEST(ElementSpacing, SquareCellsGiveOneSpacingAndTheStartValueIsAFloor) {
  // dx = dy: every node, corners included, gets the one spacing (so on brittle's cell-centred grid
  // the rule changes nothing but the 1e-6 m floor, which a 1e-7 m grid shows).
  const Grid<double> g = vertex_grid(5, 4, 0.04, 0.03);
  for (double h : element_spacing(g)) EXPECT_NEAR(h, 0.01, 1e-15);
  const Grid<double> tiny = vertex_grid(5, 4, 4e-7, 3e-7);
  for (double h : element_spacing(tiny)) EXPECT_EQ(h, 1e-6);
}

TEST(ElementSpacing, RoundedCoordinatesMakeLeftAndRightEdgeNodesDifferFromTheirMirrors) {
  // 404 x 162 vertex grid, symmetric frame, coordinates printed to 8 decimals: mirror nodes keep
  // exactly opposite y, but a left-edge node measures the edge below itself (as the upper-left
  // vertex of the element below) where its mirror image measures the edge above, and the rounded
  // rows are not evenly spaced. dy > dx there, so h is the vertical edge: the two differ wherever
  // the rounded spacings below and above differ.
  Grid<double> g = vertex_grid(404, 162, 0.1, 0.04);
  store_coordinates(g, 8, false);
  const GridShape& s = g.shape;
  for (int n = 0; n < s.nodes(); ++n) ASSERT_EQ(g.y[n], -g.y[s.mirror(n)]);
  const std::vector<double> h = element_spacing(g);
  int edge_differ = 0, interior_differ = 0;
  for (int j = 1; j < s.ny / 2; ++j) {
    for (int i : {0, s.nx - 1}) {
      const int n = s.index(i, j);
      const double below = g.y[n] - g.y[s.index(i, j - 1)], above = g.y[s.index(i, j + 1)] - g.y[n];
      // right edge: the node measures the edge above itself (as lower-right vertex), left edge below
      EXPECT_EQ(h[n], i == 0 ? below : above) << i << ", " << j;
      edge_differ += h[n] != h[s.mirror(n)];
    }
    for (int i = 1; i + 1 < s.nx; ++i) interior_differ += h[s.index(i, j)] != h[s.mirror(s.index(i, j))];
  }
  EXPECT_GT(edge_differ, 10) << "the rounded spacings differ on most rows";
  EXPECT_EQ(interior_differ, 0) << "interior nodes measure both vertical edges, as their mirrors do";
}

}  // namespace
