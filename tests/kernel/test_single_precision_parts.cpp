// numerics.single_precision_part = force_sums | stretch on the reference kernel: a double run whose
// running force sums, or whose bond stretches, are stored in float (core/single_precision.hpp).
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;
using DoubleEngine = Engine<double, PlainSum<double>>;

void set_smooth_displacement(DoubleEngine& engine, double amplitude) {
  const Grid<double>& g = engine.grid();
  State<double>& st = engine.mutable_state();
  for (size_t n = 0; n < g.x.size(); ++n) {
    st.ux[n] = amplitude * std::sin(40 * g.x[n] + 10 * g.y[n]);
    st.uy[n] = amplitude * std::cos(25 * g.x[n] - 30 * g.y[n]);
  }
}

TEST(SinglePrecisionParts, ForceSumsAreFloatVariablesAddedInFamilyOrder) {
  // Expected: each node's terms as the kernel forms them (model/bond_law.hpp, difference form:
  // s = (|r| - |xi|) / |xi|, term = (c V s / |r|) r), added in the family's search order (dj outer,
  // di inner) to a sum stored in float after every term; a = (sum + b) / rho.
  nlohmann::json scene = test::small_scene(16, 12);
  scene["fracture"]["model"] = "none";
  DoubleEngine single(test::load(scene, {{"numerics.single_precision_part", "force_sums"}}).scene, 1);
  DoubleEngine plain(test::load(scene, {{"numerics.kernel", "reference"}}).scene, 1);
  set_smooth_displacement(single, 1e-6);
  set_smooth_displacement(plain, 1e-6);
  single.evaluate_accelerations();
  plain.evaluate_accelerations();
  const Grid<double>& g = single.grid();
  const GridShape& s = g.shape;
  const State<double>& st = single.state();
  const double cv = single.law().c_volume, rho = single.law().density;
  int differ_from_double = 0;
  for (int n = 0; n < s.nodes(); ++n) {
    float fx = 0, fy = 0;
    for (const Offset& o : search_order_stencil(4.01)) {
      const int i2 = s.column(n) + o.di, j2 = s.row(n) + o.dj;
      if (i2 < 0 || i2 >= s.nx || j2 < 0 || j2 >= s.ny) continue;
      if (bond_crosses_precrack(s.nx, s.ny, s.column(n), s.row(n), i2, j2)) continue;
      const int m = s.index(i2, j2);
      const double xx = g.x[m] - g.x[n], xy = g.y[m] - g.y[n], xi = std::sqrt(xx * xx + xy * xy);
      const double rx = xx + (st.ux[m] - st.ux[n]), ry = xy + (st.uy[m] - st.uy[n]);
      const double r = std::sqrt(rx * rx + ry * ry);
      const double coefficient = cv * ((r - xi) / xi) / r;
      fx = float(double(fx) + coefficient * rx);
      fy = float(double(fy) + coefficient * ry);
    }
    ASSERT_EQ(st.ax[n], double(fx) / rho) << n;
    ASSERT_EQ(st.ay[n], (double(fy) + single.body_force()[n]) / rho) << n;
    differ_from_double += st.ax[n] != plain.state().ax[n];
  }
  EXPECT_GT(differ_from_double, s.nodes() / 2) << "float sums must change most forces";
}

TEST(SinglePrecisionParts, StretchIsRoundedToFloatBeforeTheBreakTest) {
  // u = eps (x, y) stretches every bond by eps (to round-off, far below float's spacing). Choose eps
  // on the other side of s0 from where float rounds it: then the double run and the float-stretch run
  // disagree about every bond, in a direction the float rounding predicts.
  nlohmann::json scene = test::small_scene(16, 12);
  scene["precrack"]["enabled"] = false;
  scene["loading"]["traction"] = 0.0;
  DoubleEngine single(test::load(scene, {{"numerics.single_precision_part", "stretch"}}).scene, 1);
  DoubleEngine plain(test::load(scene, {{"numerics.kernel", "reference"}}).scene, 1);
  const double s0 = single.law().s0;
  const float nearest = float(s0);
  const float below = double(nearest) > s0 ? std::nextafter(nearest, 0.0f) : nearest;
  const float above = std::nextafter(below, 1.0f);  // the floats around s0: below <= s0 < above
  ASSERT_LE(double(below), s0);
  ASSERT_GT(double(above), s0);
  const double midpoint = (double(below) + double(above)) / 2;
  // s0 below the midpoint: eps in (s0, midpoint) rounds down to `below` <= s0 (holds in float,
  // breaks in double); s0 above it: eps in (midpoint, s0) rounds up to `above` (breaks in float only).
  const bool float_breaks = s0 >= midpoint;
  const double eps = float_breaks ? (midpoint + s0) / 2 : (s0 + midpoint) / 2;
  ASSERT_NE(eps > s0, float_breaks);
  for (DoubleEngine* e : {&single, &plain}) {
    const Grid<double>& g = e->grid();
    State<double>& st = e->mutable_state();
    for (size_t n = 0; n < g.x.size(); ++n) st.ux[n] = eps * g.x[n], st.uy[n] = eps * g.y[n];
    e->evaluate_accelerations();
  }
  EXPECT_EQ(single.kernel().broken_bonds() > 0, float_breaks);
  EXPECT_EQ(plain.kernel().broken_bonds() > 0, !float_breaks);
  EXPECT_GT(single.kernel().broken_bonds() + plain.kernel().broken_bonds(), 100);
}

}  // namespace
