// The rank split of rows (parallel/communicator.hpp): contiguous, covering, at least one row a
// rank, and of equal cost once the upper ranks' crossing bonds are counted.
#include "discretization/stencil.hpp"
#include "parallel/communicator.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

TEST(RowStarts, CoverTheRowsInOrderWithOneRowAtLeast) {
  for (int rows : {1, 3, 24, 162, 642})
    for (int ranks = 1; ranks <= std::min(rows, 9); ++ranks) {
      const RowStarts s = balanced_row_starts(rows, ranks, 1.67);
      ASSERT_EQ(int(s.size()), ranks + 1);
      EXPECT_EQ(s.front(), 0);
      EXPECT_EQ(s.back(), rows);
      for (int r = 0; r < ranks; ++r) EXPECT_LT(s[r], s[r + 1]) << rows << " rows, " << ranks << " ranks";
    }
}

TEST(RowStarts, EqualCostCountingTheCrossingBonds) {
  // Without crossing bonds: as even as whole rows allow.
  EXPECT_EQ(balanced_row_starts(162, 2, 0), (RowStarts{0, 81, 162}));
  // m = 4.01's forward slots cross an edge in sum dj / slots rows (computed here from the
  // stencil): the upper rank evaluates them as well, so it gets that many fewer rows.
  double crossing = 0;
  int forward = 0;
  for (const Offset& o : search_order_stencil(4.01))
    if (o.dj > 0 || (o.dj == 0 && o.di > 0)) crossing += o.dj, ++forward;
  crossing /= forward;
  EXPECT_NEAR(crossing, 1.67, 0.01);  // kernel/schedule.hpp's figure for the thread bands
  const RowStarts s = balanced_row_starts(162, 2, crossing);
  // Costs: rank 0 its rows; rank 1 its rows plus the crossing ones; equal to within a row.
  EXPECT_NEAR(double(s[1]), double(s[2] - s[1]) + crossing, 0.5 + 1e-9);
  EXPECT_EQ(s[1], 82);
}

}  // namespace
