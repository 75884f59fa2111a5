// The engine's side of the controlled single-precision runs (run/engine_impl.hpp): constants
// rounded where they are made, displacements stored in float after every drift, coordinates in
// float, and the default untouched.
#include "io/state_hash.hpp"
#include "model/material.hpp"
#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace brittle;
using DoubleEngine = Engine<double, PlainSum<double>>;

double f(double x) { return double(float(x)); }

TEST(SinglePrecisionEngine, ConstantsAreRoundedToFloatWhereTheyAreMade) {
  const nlohmann::json scene = test::small_scene(16, 12);
  const DoubleEngine exact(test::load(scene).scene, 1);
  const double dx = exact.grid().dx, V = dx * dx, E = 65e9, G = 204;
  const double delta = 4.01 * dx;  // law_constants' delta: S(m) * dx
  ASSERT_EQ(exact.law().c_volume, micromodulus(E, delta) * V);
  ASSERT_EQ(exact.law().s0, critical_stretch(G, E, delta));
  auto with = [&](const std::string& list) {
    return DoubleEngine(test::load(scene, {{"numerics.single_precision_constants", list}}).scene, 1);
  };
  const DoubleEngine d = with("[\"delta\"]");
  EXPECT_EQ(d.law().c_volume, micromodulus(E, f(delta)) * V);
  EXPECT_EQ(d.law().s0, critical_stretch(G, E, f(delta)));
  const DoubleEngine c = with("[\"micromodulus\"]");
  EXPECT_EQ(c.law().c_volume, f(micromodulus(E, delta)) * V);
  EXPECT_EQ(c.law().s0, exact.law().s0);
  EXPECT_EQ(with("[\"critical_stretch\"]").law().s0, f(exact.law().s0));
  EXPECT_EQ(with("[\"time_step\"]").time_step(), f(2.5e-8));
  EXPECT_NE(f(2.5e-8), 2.5e-8);
  const DoubleEngine t = with("[\"traction\"]");
  const int top = t.grid().shape.index(3, t.grid().shape.ny - 1);
  EXPECT_EQ(t.body_force()[top], f(12e6) / dx);
  EXPECT_EQ(exact.body_force()[top], 12e6 / dx);
  // all five together
  const DoubleEngine all = with("[\"delta\",\"micromodulus\",\"critical_stretch\",\"time_step\",\"traction\"]");
  EXPECT_EQ(all.law().c_volume, f(micromodulus(E, f(delta))) * V);
  EXPECT_EQ(all.law().s0, f(critical_stretch(G, E, f(delta))));
}

TEST(SinglePrecisionEngine, DisplacementsAreStoredInFloatAfterEveryDrift) {
  // From rest the first drift gives u = dt (dt/2 a(0)) on the loaded rows: the float run holds exactly
  // float of the double run's value; every later u is a float too, and the runs part.
  const nlohmann::json scene = test::small_scene(16, 12);
  DoubleEngine exact(test::load(scene).scene, 1);
  DoubleEngine single(test::load(scene, {{"numerics.single_precision_part", "displacements"}}).scene, 1);
  exact.step();
  single.step();
  int nonzero = 0;
  for (std::int64_t n = 0; n < exact.state().uy.size(); ++n) {
    ASSERT_EQ(single.state().uy[n], f(exact.state().uy[n]));
    nonzero += exact.state().uy[n] != 0;
  }
  EXPECT_GT(nonzero, 0);
  for (int k = 0; k < 20; ++k) exact.step(), single.step();
  int differ = 0;
  for (std::int64_t n = 0; n < exact.state().uy.size(); ++n) {
    ASSERT_EQ(single.state().uy[n], f(single.state().uy[n]));
    ASSERT_EQ(single.state().ux[n], f(single.state().ux[n]));
    differ += single.state().uy[n] != exact.state().uy[n];
  }
  EXPECT_GT(differ, 0);
}

TEST(SinglePrecisionEngine, FloatCoordinatesReachTheBondVectorsAndTheDefaultIsUntouched) {
  // Biased frame: the float coordinates change xi, so the float-coordinate run's state differs
  // from the exact one after a few steps; with the part left at none the reference kernel gives the
  // fast kernel's bits (the default's contract).
  const nlohmann::json scene = test::small_scene(16, 12);
  const Overrides biased = {{"grid.frame", "biased"}};
  Overrides single = biased;
  single.push_back({"numerics.single_precision_part", "coordinates"});
  DoubleEngine exact(test::load(scene, biased).scene, 1);
  DoubleEngine rounded(test::load(scene, single).scene, 1);
  for (size_t n = 0; n < exact.grid().y.size(); ++n) ASSERT_EQ(rounded.grid().y[n], f(exact.grid().y[n]));
  Overrides reference = biased;
  reference.push_back({"numerics.kernel", "reference"});
  DoubleEngine exact_reference(test::load(scene, reference).scene, 1);
  for (int k = 0; k < 40; ++k) exact.step(), rounded.step(), exact_reference.step();
  EXPECT_EQ(state_sha256(exact.state(), exact.kernel()), state_sha256(exact_reference.state(), exact_reference.kernel()));
  EXPECT_NE(state_sha256(exact.state(), exact.kernel()), state_sha256(rounded.state(), rounded.kernel()));
}

}  // namespace
