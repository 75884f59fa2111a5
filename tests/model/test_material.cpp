// The PMB constants against the paper's own integrals, evaluated numerically in the test, so
// a wrong factor in eq. 8 or eq. 10 shows up as a mismatch with eq. 7 or eq. 9.
#include "model/material.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;

constexpr double kE = 65e9;       // Duran 50 (paper Sec. 1.2)
constexpr double kG0 = 204.0;     // J/m^2 (paper Sec. 1.2)
constexpr double kDelta = 1e-3;   // a horizon of 1 mm (fig. 4's delta ~ 1 mm)
constexpr double kPi = 3.14159265358979323846;

// Composite Simpson rule on [a, b] with n (even) intervals.
template <class F> double simpson(F f, double a, double b, int n = 2000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

TEST(Material, MicromodulusMatchesClassicalEnergyOfHomogeneousStretch) {
  // Eq. 7: W = 1/2 int_0^delta (c s^2 r / 2) 2 pi r dr for a uniform stretch s. Plane stress,
  // equibiaxial strain eps = s, nu = 1/3: W = E eps^2 / (1 - nu) (classical). Eq. 8 equates them.
  const double c = micromodulus<double>(kE, kDelta);
  const double s = 1e-3;
  const double w_pd = 0.5 * simpson([&](double r) { return c * s * s * r / 2 * 2 * kPi * r; }, 0, kDelta);
  const double nu = 1.0 / 3.0;
  const double w_classical = kE * s * s / (1 - nu);
  EXPECT_NEAR(w_pd / w_classical, 1.0, 1e-12);
  // And the closed form of eq. 7's right-hand side.
  EXPECT_NEAR(w_pd / (kPi / 6 * c * s * s * std::pow(kDelta, 3)), 1.0, 1e-12);
}

TEST(Material, CriticalStretchReproducesFractureEnergy) {
  // Eq. 9: G0 = 2 int_0^delta int_z^delta int_0^acos(z/xi) (c s0^2 xi / 2) xi dtheta dxi dz.
  // The theta integral is acos(z/xi); the rest numerically.
  const double c = micromodulus<double>(kE, kDelta);
  const double s0 = critical_stretch<double>(kG0, kE, kDelta);
  const double g0 = 2 * simpson(
                            [&](double z) {
                              // xi >= z > 0 inside; at z = xi = 0 the integrand's xi^2 factor makes it 0
                              return simpson([&](double xi) { return xi > 0 ? c * s0 * s0 * xi / 2 * xi * std::acos(std::min(1.0, z / xi)) : 0.0; },
                                             z, kDelta, 400);
                            },
                            0, kDelta, 400);
  // acos(z / xi) has a square-root singularity at xi = z, so Simpson's rule converges only like
  // h^1.5 there: with 400 x 400 intervals the quadrature error is ~4e-6.
  EXPECT_NEAR(g0 / kG0, 1.0, 2e-5);
}

TEST(Material, ClosedFormsForTheMediumGrid) {
  // 404 x 162: dx = 0.1/404, delta = 4.01 dx (paper Sec. 2.1, docs/problem.md). c = 9E / (pi delta^3),
  // s0 = sqrt(4 pi G0 / (9 E delta)), typed out here independently of material.hpp.
  const double delta = 4.01 * 0.1 / 404;
  EXPECT_DOUBLE_EQ(micromodulus<double>(kE, delta), 9 * kE / (kPi * delta * delta * delta));
  EXPECT_DOUBLE_EQ(critical_stretch<double>(kG0, kE, delta), std::sqrt(4 * kPi * kG0 / (9 * kE * delta)));
  // Magnitudes as printed by `brittle check studies/scenes/fig4a.json`.
  EXPECT_NEAR(micromodulus<double>(kE, delta), 1.904219e20, 1e14);
  EXPECT_NEAR(critical_stretch<double>(kG0, kE, delta), 2.101167e-3, 1e-9);
}

TEST(Material, ConstantsAgreeAcrossScalarTypes) {
  // Every type computes the same real number to its own precision.
  const double delta = 4.01 * 0.1 / 404;
  const float128 c128 = micromodulus<float128>(float128(kE), float128(delta));
  const double c64 = micromodulus<double>(kE, delta);
  EXPECT_NEAR(static_cast<double>((c128 - float128(c64)) / c128), 0.0, 4e-16);
  const long double s80 = critical_stretch<long double>(kG0, kE, delta);
  EXPECT_NEAR(double((s80 - critical_stretch<double>(kG0, kE, delta)) / s80), 0.0, 4e-16);
}

TEST(Material, DamageDependentCriticalStretchIsEquation11) {
  // Paper values alpha = beta = 0.2, gamma = 1.4 (section 3.3).
  const DamageDependentCriticalStretch<double> f{2e-3, 0.2, 0.2, 1.4};
  EXPECT_EQ(f(0.0), 2e-3);                // undamaged
  EXPECT_EQ(f(0.2), 2e-3);                // D = alpha: not yet above alpha
  EXPECT_DOUBLE_EQ(f(0.5), 2e-3 * (1 + 0.2 * 0.3 / 0.5));  // 1.12 s0
  EXPECT_DOUBLE_EQ(f(0.9), 2e-3 * 1.4);   // 1 + 0.2*0.7/0.1 = 2.4, capped at gamma
  EXPECT_DOUBLE_EQ(f(1.0), 2e-3 * 1.4);   // all bonds broken: the cap, not a division by zero
  // alpha = beta = 0, gamma = 1 recovers the constant model (paper, below eq. 11).
  const DamageDependentCriticalStretch<double> constant{2e-3, 0.0, 0.0, 1.0};
  for (double d : {0.0, 0.3, 0.7, 1.0}) EXPECT_EQ(constant(d), 2e-3);
}

}  // namespace
