// Degenerate grids and horizons: each runs correctly or is refused with a clear message.
#include "core/errors.hpp"
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;
using nlohmann::json;

// Runs an elastic scene for 2000 steps and returns its summary.
json run_elastic(int nx, int ny, double m) {
  json s = test::small_scene(nx, ny, "degenerate");
  s["fracture"]["model"] = "none";
  s["grid"]["horizon_factor"] = m;
  s["time"]["end"] = 2000 * 25e-9;
  s["outputs"]["energies"]["every"] = 2.5e-6;
  test::TempDir dir;
  return run_scene(test::load(s), {dir.path(), 1, true, false});
}

void expect_sound(const json& s, double bound) {
  EXPECT_EQ(s["broken_bonds"], 0);
  for (double k : s["energies"]["kinetic"]) EXPECT_TRUE(std::isfinite(k));
  EXPECT_LT(s["energies"]["relative_balance_error"].get<double>(), bound) << s["energies"].dump();
}

TEST(Degenerate, SmallestGridRuns) {
  // 2 floor(4.01) + 2 = 10 nodes across: one node in each direction has a complete family.
  expect_sound(run_elastic(10, 10, 4.01), 1e-4);
}

TEST(Degenerate, NearestNeighbourHorizonRuns) {
  // m = 1 and 1.01: four bonds per node, a square lattice of springs (no shear stiffness, so
  // floppy, but stable and conservative). The micromodulus calibration assumes a continuum, so
  // the numbers are not glass; the run must still be sound.
  expect_sound(run_elastic(20, 10, 1.0), 1e-3);
  expect_sound(run_elastic(20, 10, 1.01), 1e-3);
}

TEST(Degenerate, LargeHorizonsRun) {
  expect_sound(run_elastic(40, 16, 6.0), 1e-4);  // (6, 0) is exactly at the horizon and belongs
  expect_sound(run_elastic(40, 18, 8.0), 1e-4);  // the largest allowed m
}

TEST(Degenerate, HorizonsOutsideTheAllowedRangeAreRefused) {
  for (const char* m : {"0.99", "8.5", "0"}) {
    try {
      test::load(test::small_scene(41, 16), {{"grid.horizon_factor", m}});
      ADD_FAILURE() << "m = " << m << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "grid.horizon_factor");
      EXPECT_NE(std::string(e.what()).find("allowed: a number >= 1 and <= 8"), std::string::npos) << e.what();
    }
  }
  // m = 6 needs 14 nodes across.
  try {
    test::load(test::small_scene(13, 16), {{"grid.horizon_factor", "6"}});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "grid.nx");
  }
}

}  // namespace
