// The authors' segment test for the pre-crack (discretization/precrack_segment.hpp) against
// brittle's exact lattice test (precrack.hpp), on the paper's 404 x 162 grid, both placements,
// both frames, with and without 8-decimal coordinates.
#include "discretization/family.hpp"
#include "discretization/stored_coordinates.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace {

using namespace brittle;

Grid<double> paper_grid(Frame frame, bool vertex, int decimals) {
  GridSpec spec;
  spec.nx = 404, spec.ny = 162, spec.length = 0.1, spec.width = 0.04, spec.frame = frame, spec.vertex = vertex;
  Grid<double> g = make_grid<double>(spec);
  store_coordinates(g, decimals, false);
  return g;
}

// The lattice's cross value (precrack.hpp) is 0 exactly when the bond passes through the crack tip
// (bonds through the other end, on the left edge, are vertical and decided exactly by both tests).
bool touches_the_tip(const GridShape& g, int i, int j, int i2, int j2) {
  const std::int64_t xp = 2 * std::int64_t(i) - (g.nx - 1), yp = 2 * std::int64_t(j) - (g.ny - 1);
  const std::int64_t xq = 2 * std::int64_t(i2) - (g.nx - 1), yq = 2 * std::int64_t(j2) - (g.ny - 1);
  if ((yp > 0) == (yq > 0)) return false;
  return xq * yp - xp * yq == 0;
}

// Counted per family entry, so every bond twice (once from each end).
struct Comparison {
  int cut_lattice = 0, differ = 0, differ_away_from_ends = 0, mirror_mismatch = 0;
};

Comparison compare(const Grid<double>& grid) {
  const GridShape& g = grid.shape;
  const std::vector<Offset> stencil =
      grid.vertex ? vertex_stencil(4.01, g.dx, g.dy) : search_order_stencil(4.01);
  const Segment crack = precrack_segment(grid);
  Comparison c;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      for (const Offset& o : stencil) {
        const int i2 = i + o.di, j2 = j + o.dj;
        if (i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
        const int n = g.index(i, j), m = g.index(i2, j2);
        const bool lattice = bond_crosses_precrack(g.nx, g.ny, i, j, i2, j2);
        const bool segment = segments_meet(grid.x[n], grid.y[n], grid.x[m], grid.y[m], crack);
        c.cut_lattice += lattice;
        if (lattice != segment) {
          ++c.differ;
          c.differ_away_from_ends += !touches_the_tip(g, i, j, i2, j2);
        }
        // the mirror image of this bond, by the segment test
        const int mn = g.mirror(n), mm = g.mirror(m);
        c.mirror_mismatch += segment != segments_meet(grid.x[mn], grid.y[mn], grid.x[mm], grid.y[mm], crack);
      }
  return c;
}

TEST(PrecrackSegment, SymmetricFrameIsMirroredAndWithExactCoordinatesTheLattice) {
  // Mirror-exact coordinates: a bond and its mirror image get negated cross products, so the same
  // decision. With exact coordinates a bond through the tip has two products that are the same
  // real number rounded alike (AB = 2 AD or 3 AD exactly), so its cross product is exactly 0
  // (touching: cut), as the lattice decides. With 8-decimal coordinates a bond through the tip
  // whose ends are not opposite (offset (2, -2) from (-dx/2, dy/2)) no longer passes exactly
  // through it, and is decided by the rounding; no other bond comes near enough to change.
  for (bool vertex : {false, true})
    for (int decimals : {0, 8}) {
      const Comparison c = compare(paper_grid(Frame::Symmetric, vertex, decimals));
      EXPECT_GT(c.cut_lattice, 1000);
      EXPECT_EQ(c.mirror_mismatch, 0) << "vertex " << vertex << ", decimals " << decimals;
      EXPECT_EQ(c.differ_away_from_ends, 0) << "vertex " << vertex << ", decimals " << decimals;
      if (decimals == 0) {
        EXPECT_EQ(c.differ, 0) << "vertex " << vertex;
      }
      std::printf("symmetric, vertex %d, decimals %d: %d of %d lattice-cut entries differ\n", int(vertex), decimals, c.differ,
                  c.cut_lattice);
    }
}

TEST(PrecrackSegment, BiasedFrameDiffersOnlyAtBondsThroughTheTip) {
  // In the biased frame the coordinates carry their own rounding, so a bond through the tip can
  // be kept although it touches, and its mirror image cut; no other bond is near enough to the
  // segment to change. (Measured on these grids: with exact coordinates no bond changes; with 8
  // decimals some tip bonds do, and on the cell-centred grid some unlike their mirror images.)
  int differ_total = 0;
  for (bool vertex : {false, true})
    for (int decimals : {0, 8}) {
      const Comparison c = compare(paper_grid(Frame::Biased, vertex, decimals));
      EXPECT_EQ(c.differ_away_from_ends, 0) << "vertex " << vertex << ", decimals " << decimals;
      differ_total += c.differ;
      std::printf("biased, vertex %d, decimals %d: %d of %d lattice-cut entries differ, %d entries decided unlike their mirror\n",
                  int(vertex), decimals, c.differ, c.cut_lattice, c.mirror_mismatch);
    }
  EXPECT_GT(differ_total, 0) << "some tip bond is decided by rounding in the biased frame";
}

TEST(PrecrackSegment, TheSinglePrecisionCrossProductKeepsEverySign) {
  // CrossProduct returns a float: a nonzero double keeps its sign (and stays nonzero) unless it is
  // below float's smallest subnormal, 2^-149.
  const double tiny = std::numeric_limits<float>::denorm_min();
  for (double v : {1e-30, -1e-30, 3e-40, -3e-40, 2 * tiny, -2 * tiny, 0.0}) {
    const double r = single_precision_cross(v, 0.0, 0.0, -1.0) * -1.0;  // v*(-1) - 0 = -v, times -1
    EXPECT_EQ(r > 0, v > 0) << v;
    EXPECT_EQ(r < 0, v < 0) << v;
  }
  EXPECT_EQ(single_precision_cross(tiny / 4, 0.0, 0.0, 1.0), 0.0) << "below 2^-149 it is lost";
}

}  // namespace
