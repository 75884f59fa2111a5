// loading.mode = preloaded (run/engine_impl.hpp, run/static_preload.hpp): what the keys accept,
// and that a preload of zero with a step pulse is the sudden load, to the bit.
#include "core/errors.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace brittle {
namespace {

using test::load;
using test::small_scene;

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
  auto doc = small_scene(41, 16);
  doc["loading"]["mode"] = "preloaded";
  doc["loading"]["preload_fraction"] = 0.5;
  doc["loading"]["rise_time"] = 1e-6;  // 40 steps of 25 ns
  doc["fracture"]["model"] = "none";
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
  auto doc = small_scene(41, 16);
  doc["loading"]["mode"] = "preloaded";
  doc["outputs"]["energies"]["every"] = 1e-7;
  EXPECT_THROW(load(doc), InputError);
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
