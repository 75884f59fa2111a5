// `brittle run` end to end through run_scene: what it writes, and when it stops.
#include "core/errors.hpp"
#include "io/hdf5_file.hpp"
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace brittle;
using nlohmann::json;

TEST(Runner, WritesTheThreeOutputsAndNothingElse) {
  test::TempDir dir;
  auto scene = test::small_scene(41, 16, "tiny");
  scene["time"]["end"] = 1.1e-5;
  scene["outputs"]["snapshots"] = {5e-6, 1.1e-5};
  const auto summary = run_scene(test::load(scene), {dir.path(), 1, true, false});
  EXPECT_EQ(test::list_files(dir.path()), (std::vector<std::string>{"tiny.h5", "tiny.summary.json", "tiny.xmf"}));
  EXPECT_EQ(test::read_json(dir.file("tiny.summary.json")), summary);
}

TEST(Runner, CrackOfARunCountingPrecutBondsIsTheCrackWithoutThem) {
  // Constant s_crit: counting the pre-cut bonds as damage (convention 7) changes no bit of the
  // state, so the tracker, which reads the damage without them, must record the crack of the
  // run without the convention, to the bit; the convention's own field would show the two rows
  // along the pre-crack (D = 20/48 >= 0.35) as crack from t = 0.
  test::TempDir with_dir, without_dir;
  auto scene = test::small_scene(61, 24, "precut");
  scene["time"]["end"] = 1.5e-5;  // 600 steps: bonds break at the notch
  scene["outputs"]["snapshots"] = {1.5e-5};
  auto with_scene = scene;
  with_scene["precrack"]["counts_as_damage"] = true;
  const auto with = run_scene(test::load(with_scene), {with_dir.path(), 1, true, false});
  const auto without = run_scene(test::load(scene), {without_dir.path(), 1, true, false});
  EXPECT_GT(without["broken_bonds"].get<double>(), 100);
  EXPECT_EQ(with["state_sha256"], without["state_sha256"]);
  EXPECT_EQ(with["crack"], without["crack"]);
  EXPECT_GT(with["crack"]["damaged_nodes"].get<int>(), 0) << "the case must have a crack for the test to mean anything";
  // The snapshot keeps the convention's damage and, beside it, the tracker's field.
  const H5File file(with_dir.file("precut.h5"), H5File::Mode::ReadOnly);
  const H5File plain(without_dir.file("precut.h5"), H5File::Mode::ReadOnly);
  EXPECT_EQ(file.read<double>("/snapshots/0/damage_excluding_precrack"), plain.read<double>("/snapshots/0/damage"));
  EXPECT_NE(file.read<double>("/snapshots/0/damage"), plain.read<double>("/snapshots/0/damage"));
  EXPECT_FALSE(plain.exists("/snapshots/0/damage_excluding_precrack"));
}

TEST(Runner, SummaryHasTheDocumentedFields) {
  test::TempDir dir;
  auto scene = test::small_scene(41, 16, "fields");
  scene["time"]["end"] = 4.2e-5;  // reaches 5, 10, 30 and 40 us
  const auto s = run_scene(test::load(scene), {dir.path(), 1, true, false});
  for (const char* key : {"name", "scene_sha256", "scalar", "order", "accumulator", "frame", "nx", "ny", "steps", "bonds",
                          "threads", "wall_seconds", "ns_per_bond_update", "state_sha256", "mirror_pair", "crack", "derived",
                          "provenance"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["steps"], 1680);  // 42 us / 25 ns
  EXPECT_EQ(s["state_sha256"].get<std::string>().size(), 64u);
  EXPECT_TRUE(s["crack"]["tips"].is_array());
  for (const char* key : {"commit", "dirty", "compiler", "flags", "packs", "cpu", "cores"}) EXPECT_TRUE(s["provenance"].contains(key)) << key;
  for (const char* key : {"dx", "delta", "micromodulus", "critical_stretch", "stable_time_step", "nodes", "bonds"})
    EXPECT_TRUE(s["derived"].contains(key)) << key;
  // Mirror pair: at least every 0.5 us, and at Table 1's times.
  const auto times = s["mirror_pair"]["times"].get<std::vector<double>>();
  ASSERT_FALSE(times.empty());
  EXPECT_LE(times.front(), 0.5e-6 + 1e-12);
  for (size_t k = 1; k < times.size(); ++k) EXPECT_LE(times[k] - times[k - 1], 0.5e-6 + 1e-12);
  for (double t : {5e-6, 10e-6, 30e-6, 40e-6})
    EXPECT_TRUE(std::any_of(times.begin(), times.end(), [&](double x) { return std::abs(x - t) < 1e-12; })) << t;
  EXPECT_EQ(s["mirror_pair"]["divergence"].size(), times.size());
}

TEST(Runner, StopsAtTheLastRequestedOutput) {
  test::TempDir dir;
  auto scene = test::small_scene(41, 16, "stops");
  scene["time"].erase("end");
  scene["outputs"]["snapshots"] = {2.5e-7, 1e-6};
  const auto s = run_scene(test::load(scene), {dir.path(), 1, true, false});
  EXPECT_EQ(s["steps"], 40);  // 1 us / 25 ns: nothing after the last snapshot
}

TEST(Runner, ElasticSceneDoesNoFractureWork) {
  test::TempDir dir;
  auto scene = test::small_scene(41, 16, "elastic");
  scene["fracture"]["model"] = "none";
  scene["loading"]["traction"] = 2e8;  // far above what breaks bonds with fracture on
  scene["time"]["end"] = 2.5e-6;
  const auto s = run_scene(test::load(scene), {dir.path(), 1, true, false});
  EXPECT_EQ(s["broken_bonds"], 0);
  EXPECT_FALSE(s.contains("crack"));
}

TEST(Runner, RefusesToOverwriteWithoutForce) {
  test::TempDir dir;
  const auto scene = test::load(test::small_scene(41, 16, "twice"));
  run_scene(scene, {dir.path(), 1, true, false});
  EXPECT_THROW(run_scene(scene, {dir.path(), 1, true, false}), InputError);
  EXPECT_NO_THROW(run_scene(scene, {dir.path(), 1, true, true}));
}

// The test scene run NAME in SCALAR with one snapshot (10 steps), its file opened for reading.
H5File run_with_snapshot(const test::TempDir& dir, const std::string& name, const std::string& scalar) {
  auto scene = test::small_scene(41, 16, name);
  scene["numerics"]["scalar"] = scalar;
  scene["outputs"]["snapshots"] = {2.5e-7};
  run_scene(test::load(scene), {dir.path(), 1, true, false});
  return H5File(dir.file(name + ".h5"), H5File::Mode::ReadOnly);
}

TEST(Runner, SnapshotsHoldTheRunsOwnScalarType) {
  test::TempDir dir;
  const H5File file = run_with_snapshot(dir, "quad", "float128");
  const auto quad = file.read<float128>("/snapshots/0/displacement");
  const auto view = file.read<double>("/snapshots/0/displacement_f64");
  ASSERT_EQ(quad.size(), view.size());
  bool wider = false;  // some value must carry more bits than its double copy
  for (size_t k = 0; k < quad.size(); ++k) {
    EXPECT_EQ(static_cast<double>(quad[k]), view[k]);
    wider |= quad[k] != float128(view[k]);
  }
  EXPECT_TRUE(wider);
  EXPECT_EQ(file.string_attribute("/", "scalar"), "float128");
}

// Double-double snapshots are stored as {hi, lo}: both doubles come back, and the lo parts carry
// bits the double copy does not; the widened field (what reference errors read) is hi + lo.
TEST(Runner, DoubleDoubleSnapshotsKeepBothHalves) {
  test::TempDir dir;
  const H5File file = run_with_snapshot(dir, "dd", "double-double");
  const auto dd = file.read<DoubleDouble>("/snapshots/0/displacement");
  const auto view = file.read<double>("/snapshots/0/displacement_f64");
  ASSERT_EQ(dd.size(), view.size());
  bool wider = false;
  for (size_t k = 0; k < dd.size(); ++k) {
    EXPECT_EQ(dd[k].hi, view[k]);
    wider |= dd[k].lo != 0.0;
  }
  EXPECT_TRUE(wider);
  EXPECT_EQ(file.string_attribute("/", "scalar"), "double-double");
}

// Double-double runs on the fast kernel, as every scalar does (its subtraction is exactly
// antisymmetric: core/double_double.hpp; the kernels' bits are compared in
// tests/kernel/test_fast_kernel.cpp).
TEST(Runner, DoubleDoubleRunsOnTheFastKernel) {
  auto scene = test::small_scene(41, 16, "dd");
  scene["numerics"]["scalar"] = "double-double";
  scene["numerics"]["kernel"] = "fast";
  const LoadedScene loaded = test::load(scene);
  EXPECT_EQ(loaded.scene.numerics.kernel, KernelKind::Fast);
  EXPECT_EQ(kernel_reason(loaded.scene), "");
}

}  // namespace
