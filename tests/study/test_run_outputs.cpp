// Reading a finished run back: snapshot fields by time, and the strain energy density field of
// Fig. 10 agreeing with the run's own elastic energy (both are eq. 7, summed over the plate).
#include "core/errors.hpp"
#include "run/runner.hpp"
#include "study/run_outputs.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace brittle {
namespace {

// The test scene (41 x 16 nodes, 12 MPa) for 20 steps, with damage and energy density
// snapshots at 0.25 and 0.5 us and the energies sampled at the same times.
RunOutputs tiny_run(const test::TempDir& dir) {
  auto scene = test::small_scene(41, 16, "tiny");
  scene["time"]["end"] = 5e-7;
  scene["outputs"]["snapshots"] = {2.5e-7, 5e-7};
  scene["outputs"]["fields"] = {"damage", "energy_density"};
  scene["outputs"]["energies"]["every"] = 2.5e-7;
  RunOptions options;
  options.out_dir = dir.path();
  options.quiet = true;
  options.threads = 1;
  run_scene(test::load(scene), options);
  return RunOutputs(dir.path(), "tiny");
}

TEST(RunOutputs, EnergyDensityFieldSumsToTheElasticEnergy) {
  test::TempDir dir;
  const RunOutputs run = tiny_run(dir);
  const auto& e = run.summary().at("energies");
  const double area = run.grid().dx * run.grid().dx;  // node volume per unit thickness
  int compared = 0;
  for (size_t k = 0; k < e.at("times").size(); ++k) {
    const double t = e.at("times")[k].get<double>();
    if (!run.snapshot_index(t)) continue;  // t = 0 has no snapshot
    double sum = 0;
    for (double w : run.field("energy_density", t)) {
      EXPECT_GE(w, 0.0);  // c s^2 |xi| / 2 terms only
      sum += w * area;
    }
    const double elastic = e.at("elastic")[k].get<double>();
    ASSERT_GT(elastic, 0.0);  // the load has been on for 10 or 20 steps
    // Same terms, summed in a different order and width: equal to round-off (1e-12 relative).
    EXPECT_NEAR(sum, elastic, 1e-12 * elastic) << "t = " << t;
    ++compared;
  }
  // Energies at 0, 0.25 and 0.5 us; snapshots at the last two: both of those must be compared.
  EXPECT_EQ(compared, 2);
}

TEST(RunOutputs, SnapshotsByTime) {
  test::TempDir dir;
  const RunOutputs run = tiny_run(dir);
  EXPECT_EQ(run.snapshot_index(5e-7), std::optional<int>(1));
  EXPECT_FALSE(run.snapshot_index(3e-7));
  EXPECT_EQ(run.field("damage", 2.5e-7).size(), size_t(41 * 16));
  EXPECT_THROW(run.field("damage", 3e-7), RunFailure);
  EXPECT_THROW(run.field("velocity", 2.5e-7), RunFailure);  // not written by this scene
  EXPECT_THROW(RunOutputs(dir.path(), "missing"), RunFailure);
}

}  // namespace
}  // namespace brittle
