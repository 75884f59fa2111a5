// loading.mode = preloaded (run/engine_impl.hpp, run/static_preload.hpp): what the keys accept,
// and that a preload of zero with a step pulse is the sudden load, to the bit.
#include "core/errors.hpp"
#include "observers/energies.hpp"
#include "run/engine.hpp"
#include "stability/stability_support.hpp"  // verlet_correction: (h^2/8) sum_i m_i |a_i|^2
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace brittle {
namespace {

using test::load;
using test::small_scene;

// The small plate preloaded to half its sigma_crit, the rest of 12 MPa rising over 1 us (40
// steps of 25 ns).
nlohmann::json pulse_scene(const char* fracture_model) {
  auto doc = small_scene(41, 16);
  doc["loading"]["mode"] = "preloaded";
  doc["loading"]["preload_fraction"] = 0.5;
  doc["loading"]["rise_time"] = 1e-6;
  doc["fracture"]["model"] = fracture_model;
  return doc;
}

// Preload 0 and rise time 0: the body force is (0 + (sigma - 0) * 1) / dx, the sudden load's
// sigma / dx, and the start is u = 0, v = 0. So every bit of 240 steps (6 us: the wave from the
// loaded rows has reached the tip, 20 mm at ~5.4 km/s) with fracture matches.
TEST(PreloadedRun, ZeroPreloadStepPulseIsTheSuddenLoadBitForBit) {
  auto doc = small_scene(41, 16);
  const Scene sudden = load(doc).scene;
  doc["loading"]["mode"] = "preloaded";
  const Scene preloaded = load(doc).scene;
  Engine<double, PlainSum<double>> a(sudden), b(preloaded);
  ASSERT_EQ(a.preload(), nullptr);
  ASSERT_NE(b.preload(), nullptr);
  for (int k = 0; k < 240; ++k) {
    a.step();
    b.step();
  }
  EXPECT_GT(a.kernel().broken_bonds(), 0);  // 12 MPa on the small plate breaks bonds by then
  EXPECT_EQ(a.kernel().broken_bonds(), b.kernel().broken_bonds());
  for (auto field : {&State<double>::ux, &State<double>::uy, &State<double>::vx, &State<double>::vy}) {
    const auto& x = a.state().*field;
    const auto& y = b.state().*field;
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(double)));
  }
}

// The load rises linearly from the preload to loading.traction over the rise time, then stays.
TEST(PreloadedRun, BodyForceRisesLinearlyOverTheRiseTime) {
  auto doc = pulse_scene("none");
  const Scene scene = load(doc).scene;
  Engine<double, PlainSum<double>> e(scene);
  const GridShape& g = e.grid().shape;
  const int top = g.index(3, g.ny - 1), bottom = g.index(3, 0);
  const double pre = e.preload()->preload, dx = e.grid().dx;
  EXPECT_DOUBLE_EQ(e.body_force()[top] * dx, pre);
  EXPECT_EQ(e.body_force()[bottom], -e.body_force()[top]);
  for (int k = 0; k < 20; ++k) e.step();
  EXPECT_NEAR(e.body_force()[top] * dx, pre + 0.5 * (12e6 - pre), 1e-9 * 12e6);
  for (int k = 0; k < 30; ++k) e.step();
  EXPECT_DOUBLE_EQ(e.body_force()[top] * dx, 12e6);
  EXPECT_EQ(e.body_force()[g.index(3, 5)], 0.0);  // only the outer rows are loaded
}

// perturbation.kind = traction perturbs the load the preloaded run applies, at every stage of
// the pulse: the top row is sigma(t) / dx (1 + epsilon p_i), the bottom row unperturbed. (The
// ramp once rebuilt the body force from sigma alone and dropped the perturbation.)
TEST(PreloadedRun, TractionPerturbationHoldsThroughThePulse) {
  auto doc = pulse_scene("none");
  const Scene plain = load(doc).scene;
  doc["perturbation"]["kind"] = "traction";
  doc["perturbation"]["epsilon"] = 1e-6;  // far above double's resolution of the load
  const Scene pulled = load(doc).scene;
  Engine<double, PlainSum<double>> a(plain), b(pulled);
  const GridShape& g = a.grid().shape;
  for (int stage : {0, 20, 30}) {  // at the preload, half-way up the pulse, past its top
    for (int k = 0; k < stage; ++k) {
      a.step();
      b.step();
    }
    int top_changed = 0, bottom_changed = 0;
    for (int i = 0; i < g.nx; ++i) {
      const int top = g.index(i, g.ny - 1), bottom = g.index(i, 0);
      const double relative = (b.body_force()[top] - a.body_force()[top]) / a.body_force()[top];
      // |p_i| <= 1 (run/perturbation.hpp), plus one rounding of b + b epsilon p.
      EXPECT_LE(std::abs(relative), 1e-6 + 2 * std::numeric_limits<double>::epsilon()) << "stage " << stage;
      top_changed += relative != 0;
      bottom_changed += b.body_force()[bottom] != a.body_force()[bottom];
    }
    EXPECT_GT(top_changed, g.nx / 2) << "stage " << stage;
    EXPECT_EQ(bottom_changed, 0) << "stage " << stage;
  }
}

// The energy balance of a preloaded run through a rising pulse (no fracture): kinetic + elastic -
// (b . u V - C) starts at 0 and stays within the bound the sudden load's energy test derives
// (tests/integrator/test_energy_conservation.cpp): the Verlet truncation (h^2/8) sum m |a|^2
// plus 10 eps sqrt(N) of the energy scale, and the shadow energy E~ = E - (h^2/8) sum m |a|^2
// to 10 sigma/E of the truncation (the PMB law's nonlinearity) plus the same round-off. Without C the work would be b . u V, twice the
// static field's elastic energy, and the balance would start at minus that energy.
TEST(PreloadedRun, EnergyBalanceHoldsThroughThePulse) {
  auto doc = pulse_scene("none");
  Engine<double, PlainSum<double>> e(load(doc).scene);
  std::vector<Wide<double>> density;
  auto sample = [&] {
    return sample_energies(0.0, e.grid().shape, e.state(), e.body_force(), e.law(), e.kernel(), density,
                           e.initial_complementary_work(), e.complementary_work_per_node());
  };
  const EnergySample start = sample();
  ASSERT_GT(start.elastic, 0);
  const double naive_start = start.balance - double(e.initial_complementary_work());  // C left out (at rest, all of it is the preload's)
  EXPECT_LE(std::abs(start.balance), 16 * std::numeric_limits<double>::epsilon() * start.elastic);
  const int steps = 400;  // 10 us: the pulse has risen and its wave crossed the plate
  const double m0 = start.balance - test::verlet_correction(e);
  double worst = 0, worst_modified = 0, truncation = test::verlet_correction(e), scale = start.elastic;
  for (int k = 1; k <= steps; ++k) {
    e.step();
    if (k % 5) continue;
    const EnergySample s = sample();
    const double a_term = test::verlet_correction(e);
    worst = std::max(worst, std::abs(s.balance));
    worst_modified = std::max(worst_modified, std::abs(s.balance - a_term - m0));
    truncation = std::max(truncation, a_term);
    scale = std::max({scale, std::abs(s.external_work), s.kinetic + s.elastic});
  }
  const double roundoff = 10 * std::numeric_limits<double>::epsilon() * std::sqrt(double(steps)) * scale;
  const double nonlinear = 10 * (12e6 / 65e9) * truncation;  // sigma / E of small_scene
  std::printf("preloaded: |E - E0| / scale = %.3e (bound %.3e), |E~ - E~0| / scale = %.3e (bound %.3e); "
              "without C the balance starts at %.3e\n",
              worst / scale, (truncation + roundoff) / scale, worst_modified / scale, (nonlinear + roundoff) / scale,
              naive_start / scale);
  EXPECT_LE(worst, truncation + roundoff);
  EXPECT_LE(worst_modified, nonlinear + roundoff);
  EXPECT_GT(std::abs(naive_start), 100 * (truncation + roundoff)) << "the test would pass without C";
}

// A run restored half-way up the pulse (state, step, complementary work: what a checkpoint
// keeps) samples the same energies, to the bit, as the run never stopped.
TEST(PreloadedRun, RestoredMidPulseKeepsTheEnergyBalance) {
  auto doc = pulse_scene("constant");
  const Scene scene = load(doc).scene;
  Engine<double, PlainSum<double>> a(scene), b(scene);
  for (int k = 0; k < 20; ++k) a.step();
  std::vector<std::uint8_t> bits;
  a.kernel().append_bond_state(bits);
  b.kernel().restore_bond_state(bits, a.kernel().broken_energy_per_node());
  b.restore(a.state(), a.steps_done(), a.complementary_work_per_node());
  for (int k = 0; k < 60; ++k) {
    a.step();
    b.step();
  }
  std::vector<Wide<double>> density;
  auto sample = [&](const Engine<double, PlainSum<double>>& e) {
    return sample_energies(0.0, e.grid().shape, e.state(), e.body_force(), e.law(), e.kernel(), density,
                           e.initial_complementary_work(), e.complementary_work_per_node());
  };
  const EnergySample ea = sample(a), eb = sample(b);
  EXPECT_EQ(ea.external_work, eb.external_work);
  EXPECT_EQ(ea.balance, eb.balance);
  const auto& pulse = a.complementary_work_per_node();  // the pulse's shares, which b took from a
  EXPECT_TRUE(std::any_of(pulse.begin(), pulse.end(), [](const Wide<double>& c) { return c > Wide<double>(0); }));
}

// A sudden scene that names a preload or a rise time asks for something it would not get.
TEST(PreloadedRun, PreloadKeysNeedThePreloadedMode) {
  for (const char* key : {"preload_fraction", "rise_time"}) {
    auto doc = small_scene(41, 16);
    doc["loading"][key] = 0.5;
    try {
      load(doc);
      FAIL() << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), std::string("loading.") + key);
    }
  }
}

// A preload above the final traction would be an unloading pulse: refused, naming the key.
TEST(PreloadedRun, PreloadAboveTheTractionIsRefused) {
  auto doc = small_scene(41, 16);
  doc["loading"]["mode"] = "preloaded";
  doc["loading"]["preload_fraction"] = 0.9;
  doc["loading"]["traction"] = 1e3;  // Pa: far below sigma_crit of any grid here (~1 MPa)
  const Scene scene = load(doc).scene;
  try {
    Engine<double, PlainSum<double>> e(scene);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "loading.traction");
  }
}

}  // namespace
}  // namespace brittle
