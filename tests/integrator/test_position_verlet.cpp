// numerics.integrator = position_verlet (integrator/position_verlet.hpp): the scheme the authors'
// code has commented out, u(1) = u(0) + dt v(0), then u(n+1) = 2 u(n) - u(n-1) + dt^2 a(n).
#include "observers/energies.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;
using DoubleEngine = Engine<double, PlainSum<double>>;

// a(u) from the definition, independently of the kernels: for every node j != i with
// di^2 + dj^2 <= m^2 whose bond does not cross the pre-crack, c s (r / |r|) dx^2, plus b_i, over rho.
void direct_accelerations(const DoubleEngine& e, const std::vector<double>& ux, const std::vector<double>& uy,
                          std::vector<double>& ax, std::vector<double>& ay) {
  const Grid<double>& g = e.grid();
  const GridShape& s = g.shape;
  const double m = e.scene().grid.horizon_factor, cv = e.law().c_volume, rho = e.law().density;
  ax.assign(ux.size(), 0), ay.assign(ux.size(), 0);
  for (int n = 0; n < s.nodes(); ++n) {
    double fx = 0, fy = 0;
    for (int k = 0; k < s.nodes(); ++k) {
      const int di = s.column(k) - s.column(n), dj = s.row(k) - s.row(n);
      if (k == n || di * di + dj * dj > m * m) continue;
      if (bond_crosses_precrack(s.nx, s.ny, s.column(n), s.row(n), s.column(k), s.row(k))) continue;
      const double xx = g.x[k] - g.x[n], xy = g.y[k] - g.y[n], xi = std::hypot(xx, xy);
      const double rx = xx + ux[k] - ux[n], ry = xy + uy[k] - uy[n], r = std::hypot(rx, ry);
      fx += cv * (r - xi) / xi * rx / r;
      fy += cv * (r - xi) / xi * ry / r;
    }
    ax[n] = fx / rho;
    ay[n] = (fy + e.body_force()[n]) / rho;
  }
}

TEST(PositionVerlet, TwoStepsByHand) {
  // A velocity at t = 0 (the velocity perturbation of the upper half, 1e-3 of sigma / sqrt(rho E))
  // so that the forward-Euler first step shows: u(1) = dt v(0), the loads' a(0) = b / rho unused
  // (velocity Verlet would add dt^2 a(0) / 2 on the loaded rows). Then
  // u(2) = 2 u(1) - u(0) + dt^2 a(u(1)), with a(u(1)) summed directly.
  const LoadedScene l = test::load(test::small_scene(16, 12), {{"numerics.integrator", "position_verlet"},
                                                               {"perturbation.kind", "velocity"},
                                                               {"perturbation.epsilon", "1e-3"}});
  DoubleEngine e(l.scene, 1);
  const double dt = e.time_step();
  const std::vector<double> vx0 = e.state().vx.values(), vy0 = e.state().vy.values();
  e.step();
  int moved = 0;
  for (size_t n = 0; n < vx0.size(); ++n) {
    ASSERT_EQ(e.state().ux[n], dt * vx0[n]) << n;
    ASSERT_EQ(e.state().uy[n], dt * vy0[n]) << n;
    ASSERT_EQ(e.state().vx[n], vx0[n]) << "the Euler step keeps v";
    moved += vy0[n] != 0;
  }
  EXPECT_GT(moved, 50);
  const std::vector<double> ux1 = e.state().ux.values(), uy1 = e.state().uy.values();
  std::vector<double> ax1, ay1;
  direct_accelerations(e, ux1, uy1, ax1, ay1);
  e.step();
  double worst = 0, scale = 0;
  for (size_t n = 0; n < ux1.size(); ++n) {
    const double ex = 2 * ux1[n] - 0 + dt * dt * ax1[n], ey = 2 * uy1[n] - 0 + dt * dt * ay1[n];
    worst = std::max({worst, std::abs(e.state().ux[n] - ex), std::abs(e.state().uy[n] - ey)});
    scale = std::max({scale, std::abs(ex), std::abs(ey)});
    // the velocity shown is the step's mean velocity (u(2) - u(1)) / dt, to round-off
    EXPECT_NEAR(e.state().vy[n], (e.state().uy[n] - uy1[n]) / dt, 1e-9 * std::abs(e.state().vy[n]) + 1e-18);
  }
  // round-off of the two sums (48 terms each, in other orders): far below 1e-12 of the largest u
  EXPECT_LT(worst, 1e-12 * scale);
}

TEST(PositionVerlet, ConservesTheDiscreteEnergyOfTheStormerScheme) {
  // For a linear system M a = -K u + B, Stormer's recurrence M (u(n+1) - 2 u(n) + u(n-1)) = dt^2
  // (-K u(n) + B) conserves exactly
  //   H(n) = (u(n+1) - u(n))^T M (u(n+1) - u(n)) / (2 dt^2) + u(n)^T K u(n+1) / 2 - B^T (u(n) + u(n+1)) / 2
  // (multiply the recurrence by (u(n+1) - u(n-1)) / 2 and use K = K^T: H(n) - H(n-1) = 0). From rest
  // with the Euler start, u(0) = u(1) = 0, so H = 0 for ever. Here K u(n+1) = -F(u(n+1)) =
  // B - M a(n+1) from the kernel, and the PMB force departs from its linearisation by O(strain),
  // sigma / E = 1.8e-4 at 12 MPa, which bounds the drift at that fraction of the energy scale (10x
  // margin, as tests/integrator/test_energy_conservation.cpp allows velocity Verlet's shadow energy);
  // round-off adds ~ eps sqrt(N) of it. Velocity Verlet's start u(1) = dt^2 a(0) / 2 gives H != 0.
  const LoadedScene l = test::load(test::small_scene(14, 10), {{"fracture.model", "none"},
                                                               {"numerics.integrator", "position_verlet"},
                                                               {"time.end", "5e-5"}});
  DoubleEngine e(l.scene, 1);
  const double dt = e.time_step(), rho = e.law().density, V = e.law().volume;
  const std::vector<double>& b = e.body_force().values();
  const int steps = 2000;
  double worst = 0, scale = 0;
  std::vector<double> ux = e.state().ux.values(), uy = e.state().uy.values();  // u(n)
  for (int k = 1; k <= steps; ++k) {
    e.step();
    const State<double>& st = e.state();  // u(n+1), a(n+1)
    using LD = long double;
    LD h = 0, work = 0;
    for (size_t n = 0; n < ux.size(); ++n) {
      const LD wx = LD(st.ux[n]) - ux[n], wy = LD(st.uy[n]) - uy[n];
      h += 0.5L * rho * V * (wx * wx + wy * wy) / (LD(dt) * dt);
      h -= 0.5L * V * (ux[n] * (LD(rho) * st.ax[n]) + uy[n] * (LD(rho) * st.ay[n] - b[n]));
      h -= 0.5L * V * b[n] * (LD(uy[n]) + st.uy[n]);
      work += LD(V) * b[n] * st.uy[n];
    }
    worst = std::max(worst, double(std::abs(h)));
    scale = std::max(scale, double(std::abs(work)));
    ux = st.ux.values(), uy = st.uy.values();
  }
  const double strain = 12e6 / 65e9;  // sigma / E of small_scene
  const double bound = 10 * strain * scale + 10 * 2.2e-16 * std::sqrt(double(steps)) * scale;
  std::printf("position Verlet: max |H| / max |B.u| = %.3e (bound %.3e)\n", worst / scale, bound / scale);
  EXPECT_GT(scale, 0);
  EXPECT_LE(worst, bound);
}

}  // namespace
