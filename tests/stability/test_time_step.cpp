// The time step and stability: the bound `brittle check` reports, a run just below
// it, a run above it refused at validation, and a forced unstable run stopped, not written.
#include "scene/derived.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;
using nlohmann::json;

// 41 x 16 grid, elastic: dt_crit (Silling-Askari) = 6.637e-7 s (brittle check).
json elastic_small(double dt_factor, int steps) {
  json s = test::small_scene(41, 16, "dt");
  s["fracture"]["model"] = "none";
  const double bound = stable_time_step(test::load(s).scene);
  s["numerics"]["time_step"] = dt_factor * bound;
  s["numerics"]["allow_unstable_time_step"] = dt_factor > 1;
  s["time"]["end"] = steps * dt_factor * bound;
  s["outputs"]["energies"]["every"] = 100 * dt_factor * bound;
  return s;
}

TEST(TimeStep, CheckReportsTheStableBound) {
  test::TempDir dir;
  const auto scene = test::write_json(dir, "s.json", test::small_scene(41, 16));
  const auto r = test::run_brittle("check " + scene);
  EXPECT_EQ(r.status, 0);
  char expected[64];
  std::snprintf(expected, sizeof expected, "stable bound (Silling-Askari) %g s", stable_time_step(test::load(test::small_scene(41, 16)).scene));
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
}

TEST(TimeStep, NineTenthsOfTheBoundStaysBoundedForTenThousandSteps) {
  test::TempDir dir;
  const auto scene = test::write_json(dir, "s.json", elastic_small(0.9, 10000));
  const auto r = test::run_brittle("run " + scene + " --quiet --out " + dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  const json s = json::parse(test::read_file(dir.file("out/dt.summary.json")));
  // Bounded: energy is conserved to Velocity-Verlet's truncation error, which near the bound
  // is at most the potential energy itself ((w h / 2)^2 < 1), so well under the work done.
  EXPECT_LT(s["energies"]["relative_balance_error"].get<double>(), 0.05);
  for (double k : s["energies"]["kinetic"]) EXPECT_TRUE(std::isfinite(k));
}

TEST(TimeStep, AboveTheBoundIsRefusedUnlessAllowed) {
  test::TempDir dir;
  json scene = elastic_small(1.1, 100);
  scene["numerics"]["allow_unstable_time_step"] = false;
  const auto r = test::run_brittle("run " + test::write_json(dir, "s.json", scene) + " --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("numerics.time_step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allow_unstable_time_step"), std::string::npos) << r.output;
}

TEST(TimeStep, AForcedUnstableRunIsStoppedAtAStepAndWritesNothing) {
  // The Silling-Askari bound is conservative: this grid is still stable at 1.7x it (measured)
  // and unstable at 2x, where the highest mode grows geometrically.
  test::TempDir dir;
  const auto scene = test::write_json(dir, "s.json", elastic_small(2.0, 4000));
  const auto r = test::run_brittle("run " + scene + " --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("unstable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" by step "), std::string::npos) << r.output;
  EXPECT_EQ(test::list_files(dir.file("out")), std::vector<std::string>{});
}

TEST(TimeStep, AShortUnstableRunIsCaughtBeforeItOverflows) {
  // 60 steps at 3x the bound: the values are still finite at the end, so only the energy check
  // can tell that they are garbage.
  test::TempDir dir;
  const auto scene = test::write_json(dir, "s.json", elastic_small(3.0, 60));
  const auto r = test::run_brittle("run " + scene + " --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("kinetic energy exceeded"), std::string::npos) << r.output;
}

}  // namespace
