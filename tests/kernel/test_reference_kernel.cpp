// The reference bond loop against sums written here from the model's definition.
#include "core/summation.hpp"
#include "io/state_hash.hpp"
#include "run/engine.hpp"
#include "scene/derived.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace brittle;

// Seeded random displacement of amplitude `amplitude` (m) on every node.
template <class S> void randomize(State<S>& st, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (std::int64_t n = 0; n < st.nodes(); ++n) {
    st.ux[n] = S(u(rng));
    st.uy[n] = S(u(rng));
  }
}

TEST(ReferenceKernel, ForceEqualsBruteForceDoubleLoop) {
  // Every pair of nodes within the horizon (decided by distance here, not by the stencil), not
  // separated by the pre-crack, summed in long double: sum_j c s (xi + eta)/|xi + eta| V + b.
  const auto loaded = test::load(test::small_scene(30, 12), {{"fracture.model", "none"}});
  Engine<double, PlainSum<double>> engine(loaded.scene);
  const auto& g = engine.grid();
  const double dx = 0.1 / 30, delta = 4.01 * dx;
  randomize(engine.mutable_state(), 1e-3 * dx, 12345);
  engine.evaluate_accelerations();
  const auto& st = engine.state();
  const long double c = 9.0L * 65e9L / (3.14159265358979323846264338327950288L * delta * delta * delta);
  const long double volume = (long double)dx * dx;
  double worst = 0, scale = 0;
  for (int n = 0; n < g.shape.nodes(); ++n) {
    long double fx = 0, fy = 0;
    for (int m = 0; m < g.shape.nodes(); ++m) {
      if (m == n) continue;
      const long double xx = (long double)g.x[m] - g.x[n], xy = (long double)g.y[m] - g.y[n];
      const long double length = std::sqrt(xx * xx + xy * xy);
      if (length > delta * (1 + 1e-9)) continue;
      // pre-crack: the segment crosses y = 0 left of (or at) the plate centre
      if ((g.y[n] > 0) != (g.y[m] > 0)) {
        const long double t = (long double)g.y[n] / ((long double)g.y[n] - g.y[m]);
        if (g.x[n] + t * ((long double)g.x[m] - g.x[n]) <= 1e-9 * dx) continue;
      }
      const long double rx = xx + ((long double)st.ux[m] - st.ux[n]);
      const long double ry = xy + ((long double)st.uy[m] - st.uy[n]);
      const long double r = std::sqrt(rx * rx + ry * ry);
      const long double s = (r - length) / length;
      fx += c * s * rx / r * volume;
      fy += c * s * ry / r * volume;
    }
    fy += engine.body_force()[n];
    const double ex = double(st.ax[n] * 2235.0 - fx), ey = double(st.ay[n] * 2235.0 - fy);
    worst = std::max({worst, std::abs(ex), std::abs(ey)});
    scale = std::max({scale, double(std::abs(fx)), double(std::abs(fy))});
  }
  // 48 terms rounded in double plus a division by rho: a few hundred ulps of the largest force.
  EXPECT_LT(worst, 1e-12 * scale) << "worst " << worst << " scale " << scale;
}

template <class S> class KernelTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double, float128, DoubleDouble>;
TYPED_TEST_SUITE(KernelTyped, Scalars);

TYPED_TEST(KernelTyped, InternalForcesSumToZero) {
  // Newton's third law: each bond's two ends get exactly opposite terms, so the total internal
  // force vanishes up to the rounding of the per-node sums.
  using S = TypeParam;
  const auto loaded = test::load(test::small_scene(30, 12), {{"loading.traction", "0"}});
  Engine<S, PlainSum<S>> engine(loaded.scene);
  randomize(engine.mutable_state(), 1e-3 * 0.1 / 30, 7);
  engine.evaluate_accelerations();
  const auto& st = engine.state();
  Wide<S> total_x(0), total_y(0), magnitude(0);
  for (std::int64_t n = 0; n < st.nodes(); ++n) {
    total_x += Wide<S>(st.ax[n]);
    total_y += Wide<S>(st.ay[n]);
    magnitude += Wide<S>(abs(st.ax[n]) + abs(st.ay[n]));
  }
  // Each node's sum of 48 terms errs by at most ~48 eps of its terms' magnitudes (terms are
  // larger than the sum, so allow a factor 100 on the magnitude of the results).
  const double eps = double(std::numeric_limits<S>::epsilon());
  EXPECT_LT(to_double(Wide<S>(abs(total_x) + abs(total_y))), 100 * 48 * eps * to_double(magnitude));
}

TYPED_TEST(KernelTyped, BreakDecisionsAreTheSameFromBothEnds) {
  // After a run that breaks many bonds, bond (n, k) is intact exactly when its twin (m, -k) is:
  // the stretch is computed from negated operands at the other end, so it is the same bits.
  using S = TypeParam;
  const auto loaded = test::load(test::small_scene(30, 12), {{"loading.traction", "4e7"}, {"time.end", "3e-6"}});
  Engine<S, PlainSum<S>> engine(loaded.scene);
  const int steps = 120;
  for (int k = 0; k < steps; ++k) engine.step();
  ASSERT_GT(engine.kernel().broken_bonds(), 20);
  std::vector<std::uint8_t> bits;
  engine.kernel().append_bond_state(bits);
  const auto stencil = search_order_stencil(4.01);
  const GridShape& g = engine.grid().shape;
  const size_t per_node = (stencil.size() + 7) / 8;
  auto intact = [&](int n, int slot) { return (bits[n * per_node + slot / 8] >> (slot % 8)) & 1; };
  int checked = 0;
  for (int n = 0; n < g.nodes(); ++n)
    for (size_t k = 0; k < stencil.size(); ++k) {
      const int i2 = g.column(n) + stencil[k].di, j2 = g.row(n) + stencil[k].dj;
      if (i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
      const int twin = stencil_index(stencil, -stencil[k].di, -stencil[k].dj);
      EXPECT_EQ(intact(n, int(k)), intact(g.index(i2, j2), twin));
      ++checked;
    }
  EXPECT_EQ(checked, 2 * (engine.bond_entries() / 2 + derive(loaded.scene).precrack_bonds));
}

TEST(ReferenceKernel, EnergyDensityOfHomogeneousStretch) {
  // u = eps x stretches every bond by s = eps. For an interior node eq. 7's discrete form is
  // W = 1/2 sum_j c eps^2 |xi_j| / 2 V = c eps^2 V / 4 sum_j |xi_j|.
  const auto loaded = test::load(test::small_scene(30, 20), {{"fracture.model", "none"}});
  Engine<double, PlainSum<double>> engine(loaded.scene);
  const double eps = 1e-4, dx = 0.1 / 30, delta = 4.01 * dx;
  auto& st = engine.mutable_state();
  for (std::int64_t n = 0; n < st.nodes(); ++n) {
    st.ux[n] = eps * engine.grid().x[n];
    st.uy[n] = eps * engine.grid().y[n];
  }
  std::vector<long double> w;
  engine.kernel().energy_density(st.ux.data(), st.uy.data(), w);
  double sum_length = 0;
  for (const auto& o : search_order_stencil(4.01)) sum_length += std::sqrt(double(o.di * o.di + o.dj * o.dj)) * dx;
  const double c = 9 * 65e9 / (M_PI * delta * delta * delta);
  const double expected = c * eps * eps * dx * dx / 4 * sum_length;
  const int interior = engine.grid().shape.index(24, 14);  // its whole family (rows 10..18) is above the crack line
  EXPECT_NEAR(double(w[interior]) / expected, 1.0, 1e-9);  // s = eps up to the rounding of u and |xi + eta|
  // A boundary node misses bonds, so it stores less (the paper's "skin effect").
  EXPECT_LT(double(w[engine.grid().shape.index(0, 14)]), 0.7 * expected);
}

}  // namespace
