// Coordinates as a node file stores them (grid.coordinate_decimals) and in float
// (numerics.single_precision_part = coordinates): discretization/stored_coordinates.hpp.
#include "discretization/stored_coordinates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace brittle;

Grid<double> grid_of(Frame frame, bool vertex) {
  GridSpec spec;
  spec.nx = 404, spec.ny = 162, spec.length = 0.1, spec.width = 0.04, spec.frame = frame, spec.vertex = vertex;
  return make_grid<double>(spec);
}

// The decimal with 8 places nearest to x, read as a double, by a different route than printf: the
// integer k nearest to x 10^8 (in long double, 64 bits: x 10^8 < 10^7 here, so k is exact) and
// strtod of "k e-8", which is the correctly rounded double of k 10^-8, as strtod of printf's
// "%.8f" is (both are the same decimal; ties, x 10^8 within 2^-40 of a half, are checked absent).
double nearest_8_decimals(double x) {
  const long double scaled = static_cast<long double>(x) * 100000000.0L;
  const long double k = std::nearbyint(scaled);
  EXPECT_GT(std::abs(std::abs(scaled - k) - 0.5L), 1e-12L) << "a tie: the two routes could differ";
  return std::strtod((std::to_string(static_cast<long long>(k)) + "e-8").c_str(), nullptr);
}

TEST(StoredCoordinates, EightDecimalsRoundTripAsPrintfAndStrtod) {
  for (Frame frame : {Frame::Symmetric, Frame::Biased})
    for (bool vertex : {false, true}) {
      const Grid<double> exact = grid_of(frame, vertex);
      Grid<double> stored = exact;
      store_coordinates(stored, 8, false);
      int moved = 0;
      for (size_t n = 0; n < exact.x.size(); ++n) {
        ASSERT_EQ(stored.x[n], nearest_8_decimals(exact.x[n])) << n;
        ASSERT_EQ(stored.y[n], nearest_8_decimals(exact.y[n])) << n;
        EXPECT_LE(std::abs(stored.y[n] - exact.y[n]), 0.5e-8 * (1 + 1e-9));
        moved += stored.y[n] != exact.y[n];
      }
      EXPECT_GT(moved, int(exact.y.size()) / 2) << "lattice rows are not 8-decimal numbers";
    }
}

TEST(StoredCoordinates, DecimalsKeepTheSymmetricFrameMirroredAndMoveTheBiasedFramesMirrorPairs) {
  // Symmetric frame: the decimal of -y is minus the decimal of y, so mirror rows stay exactly
  // opposite. Biased frame: mirror nodes sit at y and W - y. On the authors' vertex grid W = 0.04
  // is an 8-decimal number, so rounding to 8 decimals commutes with y -> W - y and the pairs stay
  // mirrored up to the doubles' own rounding. On brittle's cell-centred grid W = 162 dx =
  // 0.040099009900990... lies 9.9e-11 m from the 8-decimal 0.04009901, so the decimals of y and W - y
  // still add up to 0.04009901 except where y lies within 1e-10 m of a rounding tie, and those pairs
  // move apart by 1e-8 m (4e-5 dx).
  for (bool vertex : {false, true}) {
    Grid<double> sym = grid_of(Frame::Symmetric, vertex), biased = grid_of(Frame::Biased, vertex);
    const Grid<double> biased_exact = biased;
    store_coordinates(sym, 8, false);
    store_coordinates(biased, 8, false);
    const GridShape& g = sym.shape;
    const double width = vertex ? (g.ny - 1) * g.row_spacing() : g.ny * g.dx;  // y_n + y_mirror in exact arithmetic
    const double decimal_width = printed_and_read_back(width, 8);
    int moved_apart = 0;
    for (int n = 0; n < g.nodes(); ++n) {
      ASSERT_EQ(sym.y[n], -sym.y[g.mirror(n)]);
      // exact coordinates: off only by the rounding of the products (j + 1/2) dx, < 1e-16 m here
      ASSERT_LT(std::abs(biased_exact.y[n] + biased_exact.y[g.mirror(n)] - width), 1e-16);
      const double sum = biased.y[n] + biased.y[g.mirror(n)];
      ASSERT_LE(std::abs(sum - width), 1e-8 + 1e-10);
      moved_apart += std::abs(sum - decimal_width) > 1e-15;
    }
    if (vertex) EXPECT_EQ(moved_apart, 0);
    else {
      EXPECT_GT(moved_apart, 0);
      EXPECT_LT(moved_apart, g.nodes() / 20);
      EXPECT_NEAR(decimal_width - width, 9.9e-11, 1e-12);
    }
  }
}

TEST(StoredCoordinates, FloatCoordinatesAreExactlyTheFloatRoundedDoubles) {
  for (Frame frame : {Frame::Symmetric, Frame::Biased}) {
    const Grid<double> exact = grid_of(frame, false);
    Grid<double> single = exact;
    store_coordinates(single, 0, true);
    int changed = 0;
    for (size_t n = 0; n < exact.x.size(); ++n) {
      ASSERT_EQ(single.x[n], double(float(exact.x[n])));
      ASSERT_EQ(single.y[n], double(float(exact.y[n])));
      changed += single.y[n] != exact.y[n];
    }
    EXPECT_GT(changed, int(exact.x.size()) / 2);
  }
  // Nothing asked: the grid is untouched (the default's bits).
  const Grid<double> exact = grid_of(Frame::Biased, false);
  Grid<double> same = exact;
  store_coordinates(same, 0, false);
  EXPECT_EQ(same.x, exact.x);
  EXPECT_EQ(same.y, exact.y);
}

}  // namespace
