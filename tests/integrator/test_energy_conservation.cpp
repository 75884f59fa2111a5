// No fracture, 10^4 Velocity-Verlet steps: total energy (kinetic + elastic - work of the loads)
// is conserved to a bound derived for each scalar type.
//
// The bound. For a linear system M a = -K y (y = u - u_static) velocity Verlet conserves exactly
// the modified energy  E~ = E - (h^2/8) sum_i m_i |a_i|^2  (the shadow energy of the harmonic
// map; check: v^2/2 + w^2 x^2/2 - F x - h^2 a^2/8 is invariant under one step). Hence
//   (1) |E(t) - E(0)| <= (h^2/8) max_t sum_i m_i |a_i|^2          (truncation, every type), and
//   (2) E~ drifts only by round-off and by the PMB law's geometric nonlinearity.
// Round-off: each step rounds every u and v update (relative error <= eps = machine epsilon),
// changing the energy by at most ~ eps (2 KE + |b.u|) per step; summed over N steps with
// independent signs this grows like eps sqrt(N) E_scale, and we allow 10x that. The
// nonlinearity: the PMB force deviates from its linearisation by O(s) relative, s ~ sigma / E
// here, so E~'s residual is ~ s times the truncation term; we allow 10 sigma / E of it.
// Measured (30 x 12 grid, before the grid was reduced for speed): |E - E0| / W = 2.2e-7 in double, long double and float128 (pure
// truncation), 1.5e-6 in float (round-off on top); |E~ - E~0| / W = 3.7e-10 in the three wide
// types (the nonlinearity), 1.3e-6 in float.
#include "core/summation.hpp"
#include "observers/energies.hpp"
#include "run/engine.hpp"
#include "stability/stability_support.hpp"  // verlet_correction: (h^2/8) sum_i m_i |a_i|^2
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;

template <class S> class EnergyConservation : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double, float128, DoubleDouble>;
TYPED_TEST_SUITE(EnergyConservation, Scalars);

TYPED_TEST(EnergyConservation, TenThousandElasticSteps) {
  using S = TypeParam;
  const int steps = 10000, every = 100;
  // 14 x 10: the smallest grid that holds a complete family (2 floor(m) + 2 = 10 nodes across),
  // so float128 (software arithmetic, ~100x slower than double) runs 10^4 steps in seconds.
  const auto loaded = test::load(test::small_scene(14, 10), {{"fracture.model", "none"}, {"time.end", "2.5e-4"}});
  Engine<S, PlainSum<S>> engine(loaded.scene);
  std::vector<Wide<S>> density;
  auto energy = [&]() {
    return sample_energies(0.0, engine.grid().shape, engine.state(), engine.body_force(), engine.law(), engine.kernel(), density);
  };
  const double e0 = energy().balance, m0 = e0 - test::verlet_correction(engine);
  double worst_plain = 0, worst_modified = 0, max_truncation = test::verlet_correction(engine), scale = 0;
  for (int k = 1; k <= steps; ++k) {
    engine.step();
    if (k % every) continue;
    const EnergySample e = energy();
    const double a_term = test::verlet_correction(engine);
    worst_plain = std::max(worst_plain, std::abs(e.balance - e0));
    worst_modified = std::max(worst_modified, std::abs(e.balance - a_term - m0));
    max_truncation = std::max(max_truncation, a_term);
    scale = std::max({scale, std::abs(e.external_work), e.kinetic + e.elastic});
  }
  const double eps = double(std::numeric_limits<S>::epsilon());
  const double roundoff = 10 * eps * std::sqrt(double(steps)) * scale;
  const double nonlinear = 10 * (12e6 / 65e9) * max_truncation;  // sigma / E of small_scene
  ::testing::Test::RecordProperty("plain_error_relative", std::to_string(worst_plain / scale));
  ::testing::Test::RecordProperty("modified_error_relative", std::to_string(worst_modified / scale));
  std::printf("%s: |E - E0| / scale = %.3e (bound %.3e), |E~ - E~0| / scale = %.3e (bound %.3e)\n",
              scalar_name<S>(), worst_plain / scale, (max_truncation + roundoff) / scale, worst_modified / scale,
              (nonlinear + roundoff) / scale);
  EXPECT_GT(scale, 0);
  EXPECT_LE(worst_plain, max_truncation + roundoff);
  EXPECT_LE(worst_modified, nonlinear + roundoff);
}

}  // namespace
