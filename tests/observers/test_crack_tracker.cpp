// The crack tracker on synthetic damage fields whose tips, branching points and side-branch
// angles are known by construction, and the tip speed of a crack growing at a known rate.
#include "observers/crack_tracker.hpp"
#include "run/run_series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace brittle {
namespace {

// A 0.1 m x 0.04 m plate at dx = 0.25 mm (the fine grid's spacing is 0.125 mm, the medium's
// 0.25 mm): 400 x 160 nodes, as in the benchmark's medium grid.
GridShape plate() {
  GridShape g;
  g.nx = 400;
  g.ny = 160;
  g.dx = 0.1 / 400;
  return g;
}

// The tracker's options as the scenes set them: threshold 0.35, lasting branches >= 4 mm,
// neighbourhood one horizon delta = 4.01 dx.
CrackOptions options(const GridShape& g) { return {0.35, 0.004, 4.01 * g.dx}; }

struct Segment {
  double x0, y0, x1, y1;  // m, symmetric frame
};

// Damage 0.5 (a crack face's typical value) on every node within 0.8 dx (or `width`) of a
// segment: a band two nodes wide, like a real crack, which damages the rows on both sides of its line.
std::vector<double> draw(const GridShape& g, const std::vector<Segment>& segments, double width = 0) {
  if (width == 0) width = 0.8 * g.dx;
  std::vector<double> d(g.nodes(), 0.0);
  for (int n = 0; n < g.nodes(); ++n) {
    const double x = g.sym_x(g.column(n)), y = g.sym_y(g.row(n));
    for (const auto& s : segments) {
      const double vx = s.x1 - s.x0, vy = s.y1 - s.y0;
      const double t = std::clamp(((x - s.x0) * vx + (y - s.y0) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
      if (std::hypot(x - s.x0 - t * vx, y - s.y0 - t * vy) <= width) d[n] = 0.5;
    }
  }
  return d;
}

constexpr double kPi = 3.14159265358979323846;

TEST(CrackTracker, StraightCrackHasOneTipAtItsEnd) {
  const GridShape g = plate();
  const auto state = find_crack(g, draw(g, {{0, 0, 0.02, 0}}), options(g));
  ASSERT_EQ(state.tips.size(), 1u);
  EXPECT_TRUE(state.branch_points.empty());
  // The band reaches 0.8 dx past the segment's end at x = 20 mm; the rows sit at y = +-dx/2.
  EXPECT_NEAR(state.tips[0].x, 0.02, 0.8 * g.dx);
  EXPECT_NEAR(std::abs(state.tips[0].y), 0.5 * g.dx, 1e-12);
  // Measured from the pre-crack tip (0, 0): 20 mm, to within the band's 0.8 dx overhang.
  EXPECT_NEAR(state.tips[0].path_length, 0.02, 0.8 * g.dx);
  EXPECT_DOUBLE_EQ(state.mirror_symmetry, 1.0);  // the band is symmetric about y = 0 by construction
}

TEST(CrackTracker, ForkGivesTwoTipsAndItsBranchingPoint) {
  const GridShape g = plate();
  // Stem to (10, 0) mm, then two 12 mm branches at +-30 degrees (a typical branching angle).
  const double a = 30 * kPi / 180, len = 0.012;
  const auto state = find_crack(g,
                                draw(g, {{0, 0, 0.01, 0},
                                         {0.01, 0, 0.01 + len * std::cos(a), len * std::sin(a)},
                                         {0.01, 0, 0.01 + len * std::cos(a), -len * std::sin(a)}}),
                                options(g));
  ASSERT_EQ(state.tips.size(), 2u);
  ASSERT_EQ(state.branch_points.size(), 1u);
  const double tip_x = 0.01 + len * std::cos(a), tip_y = len * std::sin(a);
  for (const auto& t : state.tips) {
    EXPECT_NEAR(t.x, tip_x, 1.5 * g.dx);
    EXPECT_NEAR(std::abs(t.y), tip_y, 1.5 * g.dx);
  }
  EXPECT_LT(state.tips[0].y * state.tips[1].y, 0.0);  // one tip on each side of the crack line
  // The side branch leaves the other within a few spacings of the fork at (10, 0) mm: the
  // tracker's junction is where it comes within two spacings of the accepted path.
  EXPECT_NEAR(state.branch_points[0].x, 0.01, 6 * g.dx);
  EXPECT_NEAR(state.branch_points[0].y, 0.0, 4 * g.dx);
  // Its angle to the parent (the stem, where it leaves) is the construction's 30 degrees, to
  // within the staircase of a two-horizon chord.
  EXPECT_NEAR(state.branch_points[0].angle, 30.0, 10.0);
  EXPECT_EQ(secondary_crack_count(state, 60.0), 0);
}

TEST(CrackTracker, PerpendicularOffshootIsASecondaryCrack) {
  const GridShape g = plate();
  // Main crack to 30 mm; an 8 mm crack grows straight up from its face at x = 15 mm.
  const auto state = find_crack(g, draw(g, {{0, 0, 0.03, 0}, {0.015, 0, 0.015, 0.008}}), options(g));
  ASSERT_EQ(state.tips.size(), 2u);
  ASSERT_EQ(state.branch_points.size(), 1u);
  EXPECT_NEAR(state.tips[1].x, 0.015, 1.5 * g.dx);
  EXPECT_NEAR(state.tips[1].y, 0.008, 1.5 * g.dx);
  EXPECT_NEAR(state.branch_points[0].x, 0.015, 3 * g.dx);
  EXPECT_GT(state.branch_points[0].angle, 75.0);  // built at 90 degrees
  EXPECT_EQ(secondary_crack_count(state, 60.0), 1);
  // One-sided, so not mirror symmetric: the offshoot's nodes have no damaged mirror.
  EXPECT_LT(state.mirror_symmetry, 1.0);
}

TEST(CrackTracker, SecondaryCrackOffAnInclinedBranch) {
  const GridShape g = plate();
  // A fork at (10, 0) mm into branches at +-25 degrees (20 mm long), and from the upper branch,
  // 12 mm along it, an 8 mm crack leaning back at 120 degrees from the x axis: 95 degrees from
  // the branch's 25, that is 85 degrees between the two lines.
  const double b = 25 * kPi / 180, s = 120 * kPi / 180;
  const double rx = 0.01 + 0.012 * std::cos(b), ry = 0.012 * std::sin(b);
  const auto state = find_crack(g,
                                draw(g, {{0, 0, 0.01, 0},
                                         {0.01, 0, 0.01 + 0.02 * std::cos(b), 0.02 * std::sin(b)},
                                         {0.01, 0, 0.01 + 0.02 * std::cos(b), -0.02 * std::sin(b)},
                                         {rx, ry, rx + 0.008 * std::cos(s), ry + 0.008 * std::sin(s)}}),
                                options(g));
  ASSERT_EQ(state.branch_points.size(), 2u);
  EXPECT_EQ(secondary_crack_count(state, 60.0), 1);
  for (const auto& p : state.branch_points) {
    if (p.x < 0.015) {
      EXPECT_NEAR(p.angle, 25.0, 10.0);  // the fork: the side branch against the stem
    } else {
      EXPECT_NEAR(p.x, rx, 4 * g.dx);
      EXPECT_NEAR(p.angle, 85.0, 10.0);  // the secondary crack against the branch
    }
  }
}

TEST(CrackTracker, ShortOffshootIsAnAttemptNotABranch) {
  const GridShape g = plate();
  // A 2.5 mm offshoot: longer than the one-horizon neighbourhood (1 mm), shorter than 4 mm.
  const auto state = find_crack(g, draw(g, {{0, 0, 0.03, 0}, {0.015, 0, 0.015, -0.0025}}), options(g));
  EXPECT_EQ(state.tips.size(), 1u);
  ASSERT_EQ(state.attempts.size(), 1u);
  EXPECT_NEAR(state.attempts[0].y, -0.0025, 1.5 * g.dx);
  EXPECT_TRUE(state.branch_points.empty());
}

TEST(CrackTracker, MirrorSymmetryIsTheFractionOfDamagedNodesWithADamagedMirror) {
  const GridShape g = plate();
  std::vector<double> d(g.nodes(), 0.0);
  // 10 nodes on row ny/2 + 5 with their 10 mirrors (row ny/2 - 6): 20 nodes, all mirrored ...
  for (int i = 0; i < 10; ++i) {
    d[g.index(200 + i, g.ny / 2 + 5)] = 1.0;
    d[g.index(200 + i, g.ny / 2 - 6)] = 1.0;
  }
  EXPECT_DOUBLE_EQ(find_crack(g, d, options(g)).mirror_symmetry, 1.0);
  // ... plus 20 nodes above the line only: 20 of 40 mirrored.
  for (int i = 0; i < 20; ++i) d[g.index(100 + i, g.ny / 2 + 20)] = 1.0;
  const auto state = find_crack(g, d, options(g));
  EXPECT_EQ(state.damaged_nodes, 40);
  EXPECT_DOUBLE_EQ(state.mirror_symmetry, 0.5);
}

TEST(CrackTracker, TipSpeedOfACrackGrowingAtAKnownRate) {
  const GridShape g = plate();
  // 1000 m/s sampled every 0.5 us: the tip advances 0.5 mm = 2 spacings per sample, from 2 mm.
  const double speed = 1000, every = 0.5e-6;
  std::vector<double> times, lengths;
  for (int k = 0; k <= 20; ++k) {
    const double t = k * every;
    times.push_back(t);
    lengths.push_back(find_crack(g, draw(g, {{0, 0, 0.002 + speed * t, 0}}), options(g)).tips.at(0).path_length);
  }
  // Smoothed over 1 us as the scenes do; a straight band's path length is exact, so every
  // increment is 0.5 mm per 0.5 us (to round-off in the coordinates).
  const auto v = tip_speed(times, lengths, 1e-6);
  for (size_t k = 0; k < v.size(); ++k) EXPECT_NEAR(v[k], speed, 1e-6 * speed) << "sample " << k;
}

// A vertex grid whose rows are twice as far apart as its columns (the authors' vertex grid has
// dy / dx = 0.997; the exaggeration makes a square-cell assumption fail by whole rows): 49.75 mm x
// 19.5 mm, nodes on the edges, so the plate's half width is (ny - 1) dy / 2 = 9.75 mm.
GridShape tall_cells() {
  GridShape g;
  g.nx = 200;
  g.ny = 40;
  g.dx = 0.25e-3;
  g.dy = 0.5e-3;
  return g;
}

TEST(CrackTracker, ArmsThreeRowsApartOnTallCellsAreTwoBranches) {
  const GridShape g = tall_cells();
  // Stem to (10, 0) mm, then two arms 12 mm long at y = +-0.75 mm: 1.5 mm = 3 rows apart, more
  // than the neighbourhood (4.01 dx = 1.0 mm). Counted as dx per row, 3 rows would be 0.75 mm,
  // inside it, and the second arm would pass for a bump on the first's flank.
  const double y = 0.75e-3;
  const auto state = find_crack(g,
                                draw(g, {{0, 0, 0.01, 0}, {0.01, 0, 0.01, y}, {0.01, y, 0.022, y}, {0.01, 0, 0.01, -y},
                                         {0.01, -y, 0.022, -y}},
                                     1.1 * g.dx),
                                options(g));
  ASSERT_EQ(state.tips.size(), 2u);
  ASSERT_EQ(state.branch_points.size(), 1u);
  for (const auto& t : state.tips) {
    EXPECT_NEAR(t.x, 0.022, 1.1 * g.dx);  // the band's overhang past the arm's end
    EXPECT_NEAR(std::abs(t.y), y, 1e-12);
  }
  EXPECT_LT(state.tips[0].y * state.tips[1].y, 0.0);
  // Where the arms part: at the fork (10, 0) mm, to within the neighbourhood.
  EXPECT_NEAR(state.branch_points[0].x, 0.01, 4.01 * g.dx);
  EXPECT_LE(std::abs(state.branch_points[0].y), y);
}

TEST(CrackTracker, CrackOnTallCellsIsTrackedUpToOneHorizonFromTheEdge) {
  const GridShape g = tall_cells();
  // A straight crack at 45 degrees to (6, 6) mm: inside the tracked band |y| < 9.75 - 1.0 mm.
  // Taking the half width as ny dx / 2 = 5 mm would cut it off at y = 4 mm.
  const double width = 0.6e-3;
  const auto state = find_crack(g, draw(g, {{0, 0, 0.006, 0.006}}, width), options(g));
  ASSERT_EQ(state.tips.size(), 1u);
  EXPECT_LE(std::hypot(state.tips[0].x - 0.006, state.tips[0].y - 0.006), width + g.dy);
  // 6 sqrt(2) mm from the pre-crack tip, to within the band's overhang and a row.
  EXPECT_NEAR(state.tips[0].path_length, 0.006 * std::sqrt(2.0), width + g.dy);
}

// A split run's ranks send rank 0 only their nodes at or above the threshold (damage_field_of):
// the tracker must find the same crack in that field as in the damage itself. A fork (the test
// above) with damage 0.5 on the band, and damage just below the threshold (0.35 = options()) and
// at 1 and 0.35 itself on other nodes: every tip, branching point and count is the same.
TEST(CrackTracker, TheDamagedNodesAloneGiveTheSameCrack) {
  const GridShape g = plate();
  const double a = 30 * kPi / 180, len = 0.012;
  std::vector<double> damage = draw(g, {{0, 0, 0.01, 0},
                                        {0.01, 0, 0.01 + len * std::cos(a), len * std::sin(a)},
                                        {0.01, 0, 0.01 + len * std::cos(a), -len * std::sin(a)},
                                        {0.004, 0, 0.004, 0.003}});  // a short offshoot: an attempt
  const double threshold = options(g).threshold;
  for (int n = 0; n < g.nodes(); n += 7)
    if (damage[n] == 0) damage[n] = n % 2 ? std::nextafter(threshold, 0.0) : 0.2;  // below: not crack
  damage[g.index(300, 30)] = 1.0;        // broken off entirely: crack, alone
  damage[g.index(350, 40)] = threshold;  // at the threshold: crack
  std::vector<int> damaged;
  for (int n = 0; n < g.nodes(); ++n)
    if (damage[n] >= threshold) damaged.push_back(n);
  const CrackState whole = find_crack(g, damage, options(g)), sparse = find_crack(g, damage_field_of(g, damaged), options(g));
  auto same_tips = [](const std::vector<CrackTip>& x, const std::vector<CrackTip>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x[k].x != y[k].x || x[k].y != y[k].y || x[k].path_length != y[k].path_length) return false;
    return true;
  };
  auto same_points = [](const std::vector<CrackBranchPoint>& x, const std::vector<CrackBranchPoint>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x[k].x != y[k].x || x[k].y != y[k].y || x[k].angle != y[k].angle) return false;
    return true;
  };
  ASSERT_EQ(whole.tips.size(), 2u);
  EXPECT_FALSE(whole.attempts.empty());
  EXPECT_TRUE(same_tips(whole.tips, sparse.tips));
  EXPECT_TRUE(same_points(whole.branch_points, sparse.branch_points));
  EXPECT_TRUE(same_tips(whole.attempts, sparse.attempts));
  EXPECT_TRUE(same_points(whole.attempt_points, sparse.attempt_points));
  EXPECT_EQ(whole.damaged_nodes, sparse.damaged_nodes);
  EXPECT_EQ(whole.mirror_symmetry, sparse.mirror_symmetry);
}

TEST(CrackTracker, NoDamageNoTips) {
  const GridShape g = plate();
  const auto state = find_crack(g, std::vector<double>(g.nodes(), 0.0), options(g));
  EXPECT_TRUE(state.tips.empty());
  EXPECT_EQ(state.damaged_nodes, 0);
  EXPECT_DOUBLE_EQ(state.mirror_symmetry, 1.0);  // nothing to break the symmetry
}

}  // namespace
}  // namespace brittle
