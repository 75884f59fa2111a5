// conventions.horizon = per_node on the reference kernel (kernel/bond_conventions.hpp): node i's
// own delta_i = m h_i (discretization/element_spacing.hpp), with its own c_i, s0_i and family, and
// partner j's partial volume with delta_i and r_j = h_j / 2, as the authors' force loop has them.
#include "discretization/vertex_grid.hpp"
#include "model/material.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;
using DoubleEngine = Engine<double, PlainSum<double>>;

// 21 x 12 on the 0.1 x 0.04 plate: dx = 0.005 > dy = 0.04 / 11. By the hand rule of
// element_spacing.hpp the lower-right and upper-left corners measure a vertical edge (h = dy), every
// other node a horizontal one too (h = max(dx, dy) = dx).
constexpr int kNx = 21, kNy = 12;
constexpr double kDx = 0.1 / (kNx - 1), kDy = 0.04 / (kNy - 1), kM = 4.01;

double hand_spacing(int i, int j) {
  const bool lower_right = i == kNx - 1 && j == 0, upper_left = i == 0 && j == kNy - 1;
  return lower_right || upper_left ? kDy : kDx;
}

nlohmann::json vertex_scene(const std::string& fracture) {
  nlohmann::json j = test::small_scene(kNx, kNy);
  j["fracture"]["model"] = fracture;
  j["loading"]["traction"] = 0.0;
  j["precrack"]["enabled"] = false;
  return j;
}

Overrides per_node(bool partial) {
  Overrides o = {{"conventions.node_placement", "vertex"}, {"conventions.horizon", "per_node"}};
  if (partial) o.push_back({"conventions.partial_volume", "linear"});
  return o;
}

TEST(PerNodeHorizon, AcceleratesAsTheDirectSumWithEachNodesOwnHorizon) {
  // A smooth displacement field of small strain, then a_i from the definition: the sum over every
  // node j != i with |xi| < delta_i of c_i s (r / |r|) V_j beta(|xi|, delta_i, h_j / 2), over rho;
  // c_i = 9 E / (pi delta_i^3) (eq. 8), V_j the vertex tributary area.
  const LoadedScene l = test::load(vertex_scene("none"), per_node(true));
  DoubleEngine engine(l.scene, 1);
  const Grid<double>& g = engine.grid();
  const GridShape& s = g.shape;
  State<double>& st = engine.mutable_state();
  for (int n = 0; n < s.nodes(); ++n) {
    st.ux[n] = 1e-5 * std::sin(40 * g.x[n] + 10 * g.y[n]);
    st.uy[n] = 1e-5 * std::cos(25 * g.x[n] - 30 * g.y[n]);
  }
  engine.evaluate_accelerations();
  const double E = l.scene.material.youngs_modulus, rho = l.scene.material.density;
  double worst = 0;
  std::int64_t entries = 0, entries_uniform = 0;
  for (int j = 0; j < kNy; ++j)
    for (int i = 0; i < kNx; ++i) {
      const int n = s.index(i, j);
      const double delta = kM * hand_spacing(i, j), c = 9 * E / (M_PI * delta * delta * delta);
      double fx = 0, fy = 0, scale = 0;
      for (int m = 0; m < s.nodes(); ++m) {
        if (m == n) continue;
        const double xx = g.x[m] - g.x[n], xy = g.y[m] - g.y[n], xi = std::hypot(xx, xy);
        entries_uniform += xi < kM * kDx;
        if (!(xi < delta)) continue;
        ++entries;
        const double rx = xx + st.ux[m] - st.ux[n], ry = xy + st.uy[m] - st.uy[n], r = std::hypot(rx, ry);
        const double volume = vertex_volume_fraction(kNx, kNy, s.column(m), s.row(m)) * kDx * kDy;
        const double beta = partial_volume_factor(xi, delta, hand_spacing(s.column(m), s.row(m)) / 2);
        const double f = c * (r - xi) / xi * volume * beta / r;
        fx += f * rx, fy += f * ry;
        scale += c * volume * beta * xi;  // the term at unit stretch: s = (r - xi) / xi loses
                                          // eps / s of its digits to cancellation in either code
      }
      worst = std::max({worst, std::abs(st.ax[n] - fx / rho) / (scale / rho), std::abs(st.ay[n] - fy / rho) / (scale / rho)});
    }
  // The kernel forms each term with other roundings and the ratio (delta / delta_i)^3: the stretch's
  // cancellation makes each term's error a few eps of its unit-stretch value, so 1e-13 of the sum
  // of those is round-off; a wrong c_i (4e-3 at a corner), r_j or family would be 4e-3 of the
  // strain (about 4e-4 here), 1e-6 or more.
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(engine.bond_entries(), entries) << "each node's family is the nodes inside its own horizon";
  EXPECT_LT(entries, entries_uniform) << "the two corners with delta = m dy lose partners (3 dx = 0.015 > 4.01 dy)";
}

TEST(PerNodeHorizon, EachEndBreaksAtItsOwnCriticalStretchSoMirrorCornersDiffer) {
  // u = eps (x, y): every bond stretched by eps (to round-off). s0 ~ delta^-1/2, so the two corners
  // with delta = m dy have s0 larger by sqrt(dx / dy) = 1.173 than every other node. With eps
  // halfway between, every node breaks all its bonds at its own end except those two corners,
  // whose mirror images (upper-right, lower-left, h = dx) break theirs.
  const LoadedScene l = test::load(vertex_scene("constant"), per_node(false));
  DoubleEngine engine(l.scene, 1);
  const Grid<double>& g = engine.grid();
  const GridShape& s = g.shape;
  const double s0 = engine.law().s0;  // of delta = m max(dx, dy) = m dx
  const double eps = s0 * (1 + std::sqrt(kDx / kDy)) / 2;
  State<double>& st = engine.mutable_state();
  for (int n = 0; n < s.nodes(); ++n) st.ux[n] = eps * g.x[n], st.uy[n] = eps * g.y[n];
  engine.evaluate_accelerations();
  std::vector<double> damage;
  engine.kernel().damage(damage);
  for (int j = 0; j < kNy; ++j)
    for (int i = 0; i < kNx; ++i)
      EXPECT_EQ(damage[s.index(i, j)], hand_spacing(i, j) == kDy ? 0.0 : 1.0) << i << ", " << j;
  EXPECT_NE(damage[s.index(kNx - 1, 0)], damage[s.mirror(s.index(kNx - 1, 0))]);
  // The uniform horizon breaks every bond at both ends.
  DoubleEngine uniform(test::load(vertex_scene("constant"), {{"conventions.node_placement", "vertex"}}).scene, 1);
  State<double>& su = uniform.mutable_state();
  for (int n = 0; n < s.nodes(); ++n) su.ux[n] = eps * g.x[n], su.uy[n] = eps * g.y[n];
  uniform.evaluate_accelerations();
  uniform.kernel().damage(damage);
  for (double d : damage) EXPECT_EQ(d, 1.0);
}

}  // namespace
