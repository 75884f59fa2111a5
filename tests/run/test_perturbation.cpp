// Controlled perturbations: each kind changes only its input, only in the upper half (random_grid:
// every node), by the requested relative size (measured against an unperturbed engine), and leaves the bond
// families (pre-crack included) as they were.
#include "run/perturbation.hpp"
#include "run/engine.hpp"
#include "discretization/stencil.hpp"
#include "scene/derived.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace brittle;

constexpr double kEpsilon = 1e-6;  // a size far above double's resolution of every perturbed input

LoadedScene scene_with(const char* kind, double epsilon = kEpsilon) {
  return test::load(test::small_scene(41, 16), {{"numerics.order", "mirrored"},
                                               {"numerics.kernel", "reference"},
                                               {"perturbation.kind", kind},
                                               {"perturbation.epsilon", std::to_string(epsilon)}});
}

TEST(Perturbation, PatternIsInUnitIntervalWithLargestMagnitudeOne) {
  std::vector<std::uint64_t> keys;
  for (std::uint64_t k = 0; k < 1000; ++k) keys.push_back(3 * k + 7);
  const auto p = perturbation_pattern(keys);
  double largest = 0, mean = 0;
  for (double v : p) {
    ASSERT_LE(std::abs(v), 1.0);
    largest = std::max(largest, std::abs(v));
    mean += v / double(p.size());
  }
  EXPECT_EQ(largest, 1.0) << "normalised by its largest magnitude";
  // Uniform on [-1, 1]: the mean of 1000 values has standard deviation 1 / sqrt(3 * 1000) = 0.018;
  // five of them is a hash that is not centred.
  EXPECT_LT(std::abs(mean), 5 / std::sqrt(3000.0));
  EXPECT_NE(p[0], p[1]);
}

// Largest |a - b| / scale over the nodes n with `select(n)`; and whether every other node is equal.
template <class Select>
std::pair<double, bool> relative_change(const std::vector<double>& a, const std::vector<double>& b, double scale,
                                        Select select) {
  double largest = 0;
  bool others_equal = true;
  for (size_t n = 0; n < a.size(); ++n) {
    if (select(int(n))) largest = std::max(largest, std::abs(a[n] - b[n]) / scale);
    else others_equal = others_equal && a[n] == b[n];
  }
  return {largest, others_equal};
}

TEST(Perturbation, CoordinatesMoveTheUpperHalfByEpsilonDx) {
  const Engine<double, PlainSum<double>> plain(scene_with("none").scene), moved(scene_with("coordinates").scene);
  const GridShape& g = plain.grid().shape;
  const double dx = plain.grid().dx;
  auto upper = [&](int n) { return !g.below_crack_line(n); };
  const auto [x_change, x_rest] = relative_change(moved.grid().x, plain.grid().x, dx, upper);
  const auto [y_change, y_rest] = relative_change(moved.grid().y, plain.grid().y, dx, upper);
  // Each coordinate is x + epsilon dx p rounded once: the error is at most half an ulp of the
  // largest coordinate (|x| <= nx dx / 2), relative to dx.
  const double half_x = 0.5 * g.nx * dx;
  const double tolerance = 0.5 * std::nextafter(half_x, 1.0) - 0.5 * half_x;
  EXPECT_NEAR(std::max(x_change, y_change), kEpsilon, 2 * tolerance / dx);
  EXPECT_TRUE(x_rest && y_rest) << "the lower half keeps its coordinates to the bit";
  // Mirror-asymmetric: upper node n and its mirror m no longer have y(n) = -y(m).
  int asymmetric = 0;
  for (int n = 0; n < g.nodes(); ++n)
    if (upper(n)) asymmetric += moved.grid().y[n] != -moved.grid().y[g.mirror(n)];
  EXPECT_GT(asymmetric, int(g.nodes()) / 4) << "nearly every upper-half node is moved";
  // The families are stencil offsets and the pre-crack is decided on indices: both unchanged,
  // even at the largest allowed epsilon, where tip bonds pass 1 % of dx from y = 0.
  const Engine<double, PlainSum<double>> most(scene_with("coordinates", 1e-2).scene);
  EXPECT_EQ(most.bond_entries(), plain.bond_entries());
}

TEST(Perturbation, RandomGridMovesEveryNodeIndependentlyOfItsMirror) {
  const Engine<double, PlainSum<double>> plain(scene_with("none").scene), moved(scene_with("random_grid").scene);
  const GridShape& g = plain.grid().shape;
  const double dx = plain.grid().dx;
  auto every = [](int) { return true; };
  const auto [x_change, x_rest] = relative_change(moved.grid().x, plain.grid().x, dx, every);
  const auto [y_change, y_rest] = relative_change(moved.grid().y, plain.grid().y, dx, every);
  // As CoordinatesMoveTheUpperHalfByEpsilonDx: one rounding of x + epsilon dx p per coordinate.
  const double half_x = 0.5 * g.nx * dx;
  const double tolerance = 0.5 * std::nextafter(half_x, 1.0) - 0.5 * half_x;
  EXPECT_NEAR(std::max(x_change, y_change), kEpsilon, 2 * tolerance / dx);
  // Both halves move, and a node's shift is not its mirror's mirrored shift: the grid itself
  // is not mirror-symmetric (with exact arithmetic y(n) = -y(mirror n) would need p'(n) = -p'(m)).
  int lower_moved = 0, asymmetric = 0;
  for (int n = 0; n < g.nodes(); ++n) {
    if (!g.below_crack_line(n)) continue;
    lower_moved += moved.grid().y[n] != plain.grid().y[n];
    asymmetric += moved.grid().y[n] != -moved.grid().y[g.mirror(n)] || moved.grid().x[n] != moved.grid().x[g.mirror(n)];
  }
  EXPECT_GT(lower_moved, int(g.nodes()) / 4) << "the lower half moves too";
  EXPECT_GT(asymmetric, int(g.nodes()) / 4);
  // The upper half's pattern is keyed as kind coordinates keys it (2n, 2n + 1), so the two kinds
  // move an upper node in the same direction; only the normalisation over more keys may differ.
  const Engine<double, PlainSum<double>> upper(scene_with("coordinates").scene);
  const int n = g.index(g.nx / 2, g.ny - 2);
  EXPECT_EQ(moved.grid().x[n] > plain.grid().x[n], upper.grid().x[n] > plain.grid().x[n]);
  // At the largest epsilon (a quarter spacing) the lattice's bonds are kept.
  const Engine<double, PlainSum<double>> most(scene_with("random_grid", 0.25).scene);
  EXPECT_EQ(most.bond_entries(), plain.bond_entries());
}

TEST(Perturbation, TheStabilityBoundHoldsForTheStiffestMovedNode) {
  // Brute force over the moved grid: every node's linearised stiffness sum_p V c / |xi'_p| over
  // the lattice's offsets, |xi'| from the moved coordinates; the bound of scene/derived.cpp must
  // lie at or below sqrt(2 rho / the largest sum).
  const auto scene = scene_with("random_grid", 0.25);
  const Engine<double, PlainSum<double>> moved(scene.scene);
  const GridShape& g = moved.grid().shape;
  const double dx = moved.grid().dx, delta = 4.01 * dx, c = 9 * 65e9 / (M_PI * delta * delta * delta);
  double stiffest = 0, lattice = 0;
  for (const auto& o : search_order_stencil(4.01)) lattice += dx * dx * c / (dx * std::hypot(o.di, o.dj));
  for (int j = 4; j < g.ny - 4; ++j)
    for (int i = 4; i < g.nx - 4; ++i) {
      const int n = g.index(i, j);
      double sum = 0;
      for (const auto& o : search_order_stencil(4.01)) {
        const int m = g.index(i + o.di, j + o.dj);
        sum += dx * dx * c / std::hypot(moved.grid().x[m] - moved.grid().x[n], moved.grid().y[m] - moved.grid().y[n]);
      }
      stiffest = std::max(stiffest, sum);
    }
  EXPECT_GT(stiffest, lattice) << "moved nodes stiffen some node: the check is not the lattice's";
  EXPECT_LE(stable_time_step(scene.scene), std::sqrt(2 * 2235.0 / stiffest));
}

TEST(Perturbation, TractionChangesTheTopRowByEpsilonOfItself) {
  const Engine<double, PlainSum<double>> plain(scene_with("none").scene), pulled(scene_with("traction").scene);
  const GridShape& g = plain.grid().shape;
  const double b = plain.body_force()[g.index(0, g.ny - 1)];
  ASSERT_GT(b, 0);
  const auto [change, rest] =
      relative_change(pulled.body_force().values(), plain.body_force().values(), b, [&](int n) { return g.row(n) == g.ny - 1; });
  // One rounding of b + b epsilon p: half an ulp of b, relative to b.
  const double tolerance = std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(change, kEpsilon, tolerance);
  EXPECT_TRUE(rest) << "only the top row changes; the bottom row keeps -sigma / dx";
  int asymmetric = 0;
  for (int i = 0; i < g.nx; ++i)
    asymmetric += pulled.body_force()[g.index(i, g.ny - 1)] != -pulled.body_force()[g.index(i, 0)];
  EXPECT_GT(asymmetric, g.nx / 2);
}

TEST(Perturbation, VelocityStartsTheUpperHalfAtEpsilonVref) {
  const auto scene = scene_with("velocity");
  const Engine<double, PlainSum<double>> engine(scene.scene);
  const GridShape& g = engine.grid().shape;
  const Scene& s = scene.scene;
  const double v_ref = s.loading.traction / std::sqrt(s.material.density * s.material.youngs_modulus);
  const std::vector<double> zero(g.nodes(), 0.0);
  auto upper = [&](int n) { return !g.below_crack_line(n); };
  const auto [vx, x_rest] = relative_change(engine.state().vx.values(), zero, v_ref, upper);
  const auto [vy, y_rest] = relative_change(engine.state().vy.values(), zero, v_ref, upper);
  // epsilon v_ref p is one product in double, stored as it is: a relative error of one rounding.
  EXPECT_NEAR(std::max(vx, vy), kEpsilon, 2 * kEpsilon * std::numeric_limits<double>::epsilon());
  EXPECT_TRUE(x_rest && y_rest) << "the lower half starts at rest";
  for (double u : engine.state().ux) ASSERT_EQ(u, 0.0) << "displacements start at zero";
}

}  // namespace
