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
  for (size_t n = 0; n < st.ux.size(); ++n) {
    u.push_back(float128(st.ux[n]));  // widening is exact
    u.push_back(float128(st.uy[n]));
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
// - Numbers. s: the stretch of the loaded plate, sigma / E = 12 MPa / 65 GPa (BENCHMARK.md);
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

}  // namespace
}  // namespace brittle
