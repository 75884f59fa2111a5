// A double run of the elastic phase agrees with a float128 run of the same scene and order to
// the bound that double's unit round-off and the step count predict; a float run does not.
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace brittle {
namespace {

template <class S> std::vector<float128> displacement_after(const LoadedScene& loaded, int steps) {
  Engine<S, PlainSum<S>> engine(loaded.scene);
  for (int k = 0; k < steps; ++k) engine.step();
  const auto& st = engine.state();
  std::vector<float128> u;
  for (std::int64_t n = 0; n < st.ux.size(); ++n) {
    u.push_back(to_float128(st.ux[n]));  // exact but for double-double (rounded to 113 bits)
    u.push_back(to_float128(st.uy[n]));
  }
  return u;
}

double relative_l2(const std::vector<float128>& u, const std::vector<float128>& ref) {
  float128 diff(0), norm(0);
  for (size_t i = 0; i < u.size(); ++i) {
    diff += (u[i] - ref[i]) * (u[i] - ref[i]);
    norm += ref[i] * ref[i];
  }
  return static_cast<double>(sqrt(diff / norm));
}

// The bound, derived:
// - One force evaluation. A bond's stretch s = (|xi + eta| - |xi|) / |xi| is formed from
//   eta (1 rounding), xi + eta (1), its length (2 products, 1 sum, 1 sqrt) and the difference
//   and quotient: about 4 roundings of relative size u = eps/2 on quantities of size |xi|, so an
//   absolute error of at most ~4u in s, a relative error of 4u / |s|. Multiplying by c and the
//   unit vector adds ~3u. Summing K terms with plain += adds at most (K - 1) u of the sum of
//   magnitudes. Per step, relative to the force: (4 / s + 3 + K) u.
// - Accumulation. The scheme is linear and stable below the time-step bound (Velocity-Verlet's
//   amplification matrix has unit-modulus eigenvalues), so an error made at one step is carried
//   along, not amplified; at worst N steps add up: N (4 / s + 3 + K) u.
// - Numbers. s: the stretch of the loaded plate, sigma / E = 12 MPa / 65 GPa (paper Secs. 1.2 and 3.1);
//   K: the family size, pi m^2 with m = 4.01, about 50; u = 2^-53.
// The estimate is worst-case (every rounding aligned); measured errors are far below it.
double predicted_bound(double unit_roundoff, int steps) {
  const double s = 12e6 / 65e9;
  const double family = 3.14159265358979 * 4.01 * 4.01;
  return steps * (4 / s + 3 + family) * unit_roundoff;
}

TEST(PrecisionBound, DoubleAgreesWithFloat128ToTheRoundOffBound) {
  // 41 x 16, elastic only (no fracture: pure round-off), 5 us = 200 steps of 25 ns.
  const int steps = 200;
  const auto scene = test::load(test::small_scene(41, 16), {{"fracture.model", "none"}, {"time.end", "5e-6"}});
  const auto reference = displacement_after<float128>(scene, steps);
  const double error = relative_l2(displacement_after<double>(scene, steps), reference);
  const double bound = predicted_bound(std::numeric_limits<double>::epsilon() / 2, steps);
  EXPECT_LE(error, bound);
  EXPECT_GT(error, 0.0) << "double and float128 cannot agree to the bit over 200 steps";
  // The test can fail: float's round-off is 2^29 times larger and exceeds double's bound.
  const double float_error = relative_l2(displacement_after<float>(scene, steps), reference);
  EXPECT_GT(float_error, bound);
  EXPECT_LE(float_error, predicted_bound(std::numeric_limits<float>::epsilon() / 2, steps));
  std::printf("error vs float128 after %d steps: double %.3g, float %.3g; double's bound %.3g\n", steps, error, float_error,
              bound);
}

// Double-double (about 106 bits) against float128 (113), both with the stable stretch, which
// removes the difference form's 4 / s: per bond a few units of round-off
// (tests/model/test_bond_law.cpp derives ~11 u), so the bound above becomes N (11 + 3 + K) u with
// u = 2^-104 (DoubleDouble's epsilon; its operations keep 3 to 15 u^2 = 0.75 to 3.75 2^-104,
// core/double_double.hpp): about 6e-28 over 200 steps.
// float128's own share of the difference is the same sum with 2^-113, 500 times smaller. A
// double run (u = 2^-53) with the same stretch cannot pass it.
double stable_bound(double unit_roundoff, int steps) {
  const double family = 3.14159265358979 * 4.01 * 4.01;
  return steps * (11 + 3 + family) * unit_roundoff;
}

TEST(PrecisionBound, DoubleDoubleAgreesWithFloat128ToItsRoundOffBound) {
  const int steps = 200;
  const auto scene = test::load(test::small_scene(41, 16),
                                {{"fracture.model", "none"}, {"time.end", "5e-6"}, {"numerics.stretch", "stable"},
                                 {"numerics.kernel", "reference"}});  // the same bits on the fast kernel
  const auto reference = displacement_after<float128>(scene, steps);
  const double error = relative_l2(displacement_after<DoubleDouble>(scene, steps), reference);
  const double bound = stable_bound(double(std::numeric_limits<DoubleDouble>::epsilon()), steps);
  EXPECT_LE(error, bound);
  EXPECT_GT(error, 0.0) << "106 and 113 bits cannot agree to the bit over 200 steps";
  const double double_error = relative_l2(displacement_after<double>(scene, steps), reference);
  EXPECT_GT(double_error, bound);
  std::printf("stable stretch, error vs float128 after %d steps: double-double %.3g, double %.3g; double-double's bound %.3g\n",
              steps, error, double_error, bound);
}

}  // namespace
}  // namespace brittle
