// NodeField (core/node_field.hpp): a window of the plate's nodes indexed by plate node, as a
// split run's rank holds its rows and halo.
#include "core/node_field.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace {

using brittle::NodeField;

TEST(NodeField, AWindowIsIndexedByPlateNodeAndKeepsTheValuesItStillHolds) {
  std::vector<int> plate(20);
  std::iota(plate.begin(), plate.end(), 100);  // node n holds 100 + n
  NodeField<int> f(plate);
  EXPECT_EQ(f.first_node(), 0);
  EXPECT_EQ(f.size(), 20);
  f.rewindow(6, 14);  // rows 3 to 7 of a plate of 10 rows of 2 nodes, say
  EXPECT_EQ(f.first_node(), 6);
  EXPECT_EQ(f.end_node(), 14);
  EXPECT_EQ(f.size(), 8);
  for (std::int64_t n = 6; n < 14; ++n) EXPECT_EQ(f[n], 100 + n) << n;
  EXPECT_EQ(f.data()[0], 106);  // data() is the window's first node
  // A window that overlaps the old one on [10, 14): those keep their values, the rest are zero.
  f.rewindow(10, 18);
  for (std::int64_t n = 10; n < 14; ++n) EXPECT_EQ(f[n], 100 + n) << n;
  for (std::int64_t n = 14; n < 18; ++n) EXPECT_EQ(f[n], 0) << n;
  // Assigning a plate holds the plate again.
  f = std::vector<int>(plate);
  EXPECT_EQ(f.first_node(), 0);
  EXPECT_EQ(f[19], 119);
}

}  // namespace
