// What follows from a scene: spacing, horizon, the stable time step, node and bond counts.
#include "scene/derived.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;

TEST(Derived, StableTimeStepIsSillingAskari) {
  // dt_crit = sqrt(2 rho / sum_p V c / |xi_p|) with V = dx^2, |xi_p| = |offset| dx:
  // = sqrt(2 rho / (c dx sum_p 1/|offset_p|)). For m = 4.01 the sum runs over the 48 integer
  // offsets with di^2 + dj^2 <= 4.01^2, found here by brute force: 20.90230569748789.
  double inverse_lengths = 0;
  int offsets = 0;
  for (int dj = -4; dj <= 4; ++dj)
    for (int di = -4; di <= 4; ++di)
      if ((di != 0 || dj != 0) && di * di + dj * dj <= 4.01 * 4.01) {
        inverse_lengths += 1 / std::sqrt(double(di * di + dj * dj));
        ++offsets;
      }
  ASSERT_EQ(offsets, 48);
  EXPECT_NEAR(inverse_lengths, 20.90230569748789, 1e-13);
  const auto s = test::load(test::small_scene(404, 162)).scene;
  const double dx = 0.1 / 404, delta = 4.01 * dx;
  const double c = 9 * 65e9 / (M_PI * delta * delta * delta);
  const double expected = std::sqrt(2 * 2235.0 / (c * dx * inverse_lengths));
  EXPECT_NEAR(stable_time_step(s) / expected, 1.0, 1e-14);
  // The paper's 25 ns is stable on every grid it uses, the finest (803 x 322) included.
  EXPECT_LT(25e-9, stable_time_step(test::load(test::small_scene(803, 322)).scene));
}

TEST(Derived, BondCountsMatchTheLammpsDeck) {
  // Family entries (each bond at both ends) with the exact pre-crack, counted independently of
  // brittle by the LAMMPS deck's generator (`bench/lammps/make_plate.py --nx NX --ny NY`, which
  // walks every pair within the horizon) and reported by LAMMPS itself on 404x162:
  // 203x82: 768,236; 404x162: 3,080,216; 803x322: 12,289,196.
  EXPECT_EQ(derive(test::load(test::small_scene(203, 82)).scene).bonds, 768236);
  EXPECT_EQ(derive(test::load(test::small_scene(404, 162)).scene).bonds, 3080216);
  EXPECT_EQ(derive(test::load(test::small_scene(803, 322)).scene).bonds, 12289196);
}

TEST(Derived, SpacingHorizonAndSteps) {
  const auto s = test::load(test::small_scene(404, 162), {{"time.end", "4.6e-5"}}).scene;
  const Derived d = derive(s);
  EXPECT_DOUBLE_EQ(d.dx, 0.1 / 404);
  EXPECT_DOUBLE_EQ(d.delta, 4.01 * 0.1 / 404);
  EXPECT_EQ(d.stencil_size, 48);       // offsets with di^2 + dj^2 <= 4.01^2
  EXPECT_EQ(d.steps, 1840);            // 46 us / 25 ns (paper Sec. 2.1; t = step dt, docs/problem.md)
  EXPECT_EQ(d.nodes, 404 * 162);
  EXPECT_DOUBLE_EQ(d.body_force, 12e6 / (0.1 / 404));  // b = sigma / dx
}

}  // namespace

namespace {

using namespace brittle;

TEST(Derived, MovedNodesShortenEveryBondInTheBound) {
  // A node moved by at most epsilon dx in x and y brings a bond's ends at most 2 sqrt(2) epsilon
  // dx closer (|xi' - xi| <= sqrt((2 epsilon dx)^2 + (2 epsilon dx)^2)); the bound takes every
  // one of the 48 offsets (m = 4.01) that much shorter: dt = sqrt(2 rho / (c dx sum 1/(|o| - s))).
  auto bound = [](double epsilon) {
    const double shift = 2 * std::sqrt(2.0) * epsilon;
    double sum = 0;
    for (int dj = -4; dj <= 4; ++dj)
      for (int di = -4; di <= 4; ++di)
        if ((di != 0 || dj != 0) && di * di + dj * dj <= 4.01 * 4.01) sum += 1 / (std::sqrt(double(di * di + dj * dj)) - shift);
    const double dx = 0.1 / 404, delta = 4.01 * dx, c = 9 * 65e9 / (M_PI * delta * delta * delta);
    return std::sqrt(2 * 2235.0 / (c * dx * sum));
  };
  const auto scene = [](const char* kind, const char* epsilon) {
    return test::load(test::small_scene(404, 162), {{"perturbation.kind", kind}, {"perturbation.epsilon", epsilon}}).scene;
  };
  EXPECT_EQ(stable_time_step(scene("none", "0.25")), stable_time_step(test::load(test::small_scene(404, 162)).scene))
      << "no perturbation, no shift: the bits of the unperturbed bound";
  EXPECT_EQ(stable_time_step(scene("traction", "0.25")), stable_time_step(scene("none", "0.25"))) << "traction moves no node";
  EXPECT_NEAR(stable_time_step(scene("random_grid", "0.25")) / bound(0.25), 1.0, 1e-14);
  EXPECT_NEAR(stable_time_step(scene("coordinates", "0.1")) / bound(0.1), 1.0, 1e-14);
  // Fig. 4's grid keeps the paper's 25 ns stable at a quarter spacing (the bound falls from
  // 67.4 ns to about 49.6 ns); 803 x 322 would not (33.9 ns x 0.737 = 24.97 ns), and is refused.
  EXPECT_LT(25e-9, bound(0.25));
  EXPECT_GT(25e-9, stable_time_step(test::load(test::small_scene(803, 322), {{"perturbation.kind", "random_grid"},
                                                                            {"perturbation.epsilon", "0.25"},
                                                                            {"numerics.allow_unstable_time_step", "true"}})
                                        .scene));
}

}  // namespace
