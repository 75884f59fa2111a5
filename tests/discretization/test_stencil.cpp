// The family stencil and the two family orders.
#include "discretization/stencil.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;

TEST(Stencil, SearchOrderIsARowByRowScan) {
  const auto s = search_order_stencil(4.01);
  ASSERT_EQ(s.size(), 48u);  // integer offsets with di^2 + dj^2 <= 4.01^2 (the 48 partners of docs/problem.md's m = 4.01)
  // dj = -4 first (only di = 0 fits: 0 + 16 <= 16.08), then dj = -3 with di = -2..2 (4 + 9 <= 16.08 < 9 + 9).
  EXPECT_EQ(s[0].di, 0);
  EXPECT_EQ(s[0].dj, -4);
  EXPECT_EQ(s[1].di, -2);
  EXPECT_EQ(s[1].dj, -3);
  EXPECT_EQ(s[5].di, 2);
  EXPECT_EQ(s[5].dj, -3);
  EXPECT_EQ(s.back().di, 0);
  EXPECT_EQ(s.back().dj, 4);
  for (size_t k = 1; k < s.size(); ++k)  // dj outer ascending, di inner ascending
    EXPECT_TRUE(s[k - 1].dj < s[k].dj || (s[k - 1].dj == s[k].dj && s[k - 1].di < s[k].di));
}

TEST(Stencil, MembershipIsDecidedOnTheLattice) {
  // m = 6 exactly: (6, 0) is at distance exactly delta and belongs (|xi| <= delta).
  const auto s = search_order_stencil(6.0);
  EXPECT_GE(stencil_index(s, 6, 0), 0);
  EXPECT_EQ(stencil_index(s, 6, 1), -1);
  // Lattice points of the closed disc of radius 6 other than the origin, counted here with
  // integers only (the stencil decides membership its own way): 112.
  size_t in_disc = 0;
  for (int dj = -6; dj <= 6; ++dj)
    for (int di = -6; di <= 6; ++di) in_disc += (di != 0 || dj != 0) && di * di + dj * dj <= 36;
  EXPECT_EQ(in_disc, 112u);
  EXPECT_EQ(s.size(), in_disc);
  EXPECT_EQ(search_order_stencil(1.0).size(), 4u);  // nearest neighbours only
}

TEST(Stencil, MirroredOrderNegatesDj) {
  const auto s = search_order_stencil(4.01);
  const auto m = mirrored_stencil(s);
  ASSERT_EQ(m.size(), s.size());
  for (size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(m[k].di, s[k].di);
    EXPECT_EQ(m[k].dj, -s[k].dj);
  }
}

}  // namespace
