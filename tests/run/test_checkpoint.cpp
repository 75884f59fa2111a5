// Checkpoint and resume: a run killed at a random step and resumed ends with the same bits as
// a run never stopped; SIGINT stops cleanly with a checkpoint; a corrupt checkpoint is detected
// and the previous good one is used.
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

namespace {

using namespace brittle;
namespace fs = std::filesystem;
using nlohmann::json;

// Grid and length per scalar: long enough that a kill lands mid-run, short enough for the suite
// (float128 is software arithmetic, ~100x slower than double; double-double about 13x; stochastic
// rounding runs on the reference kernel, about 100x the fast kernel's double: bench/notes.md).
// "stochastic T": numerics.scalar = T with numerics.rounding = stochastic.
json checkpoint_scene(const std::string& scalar) {
  const bool stochastic = scalar.rfind("stochastic ", 0) == 0;
  const bool quad = scalar == "float128" || stochastic;
  json s = test::small_scene(quad ? 14 : 61, quad ? 10 : 24, "cp");
  s["numerics"]["scalar"] = stochastic ? scalar.substr(11) : scalar;
  if (stochastic) s["numerics"]["rounding"] = "stochastic", s["numerics"]["rounding_seed"] = 3;
  s["time"]["end"] = quad ? 1e-5 : 1e-4;  // 400 or 4000 steps
  s["outputs"]["snapshots"] = {quad ? 5e-6 : 5e-5, quad ? 1e-5 : 1e-4};
  s["outputs"]["energies"]["every"] = 1e-6;
  return s;
}

std::string uninterrupted_hash(const json& scene) {
  test::TempDir dir;
  return run_scene(test::load(scene), {dir.path(), 1, true, false})["state_sha256"];
}

bool wait_for(const std::string& path, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

std::string summary_hash(const std::string& path) { return json::parse(test::read_file(path))["state_sha256"]; }

class Checkpoint : public ::testing::TestWithParam<std::string> {};

TEST_P(Checkpoint, KilledAtARandomStepAndResumedGivesTheSameBits) {
  const json scene = checkpoint_scene(GetParam());
  const std::string expected = uninterrupted_hash(scene);
  std::mt19937 rng(20111);  // seeded: the kill delay is random but the test is repeatable in intent
  for (int attempt = 0; attempt < 3; ++attempt) {
    test::TempDir dir;
    const auto scene_path = test::write_json(dir, "scene.json", scene);
    const std::string out = dir.file("out");
    const int pid = test::spawn_brittle({"run", scene_path, "--out", out, "--quiet", "--threads", "1", "--checkpoint-every", "13"},
                                        dir.file("log"));
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for(out + "/cp.checkpoint.h5", 60)) << test::read_file(dir.file("log"));
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 40)(rng)));
    kill(pid, SIGKILL);
    test::wait_child(pid);
    if (fs::exists(out + "/cp.summary.json")) continue;  // it finished first: try again
    EXPECT_FALSE(fs::exists(out + "/cp.h5")) << "no final output from a killed run";
    const int resumed = test::spawn_brittle({"run", "--resume", out + "/cp", "--quiet", "--threads", "2"}, dir.file("log2"));
    EXPECT_EQ(test::wait_child(resumed), 0) << test::read_file(dir.file("log2"));
    EXPECT_EQ(summary_hash(out + "/cp.summary.json"), expected);
    EXPECT_FALSE(fs::exists(out + "/cp.checkpoint.h5")) << "a complete run removes its checkpoints";
    return;
  }
  FAIL() << "the run always finished before it could be killed";
}

INSTANTIATE_TEST_SUITE_P(EveryScalar, Checkpoint, ::testing::Values("float", "double", "long double", "float128", "double-double",
                                                             "stochastic float", "stochastic double"),
                         [](const auto& info) {
                           std::string name = info.param;  // test names take no ' ' or '-'
                           std::replace(name.begin(), name.end(), ' ', '_');
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Starts a double run, stops it with SIGINT once a checkpoint exists; returns the out dir.
std::string interrupted_run(const test::TempDir& dir, const json& scene, int* status, std::string* log) {
  const auto scene_path = test::write_json(dir, "scene.json", scene);
  const std::string out = dir.file("out");
  const int pid = test::spawn_brittle({"run", scene_path, "--out", out, "--quiet", "--threads", "1", "--checkpoint-every", "100"},
                                      dir.file("log"));
  EXPECT_TRUE(wait_for(out + "/cp.checkpoint.previous.h5", 60));  // two checkpoints written
  kill(pid, SIGINT);
  *status = test::wait_child(pid);
  *log = test::read_file(dir.file("log"));
  return out;
}

TEST(CheckpointSignals, SigintStopsCleanlyWithACheckpoint) {
  json scene = checkpoint_scene("double");
  scene["time"]["end"] = 3e-4;  // 12000 steps: still running when the signal comes
  scene["outputs"]["snapshots"] = {1e-4, 3e-4};
  test::TempDir dir;
  int status = 0;
  std::string log;
  const std::string out = interrupted_run(dir, scene, &status, &log);
  EXPECT_EQ(status, 130) << log;
  EXPECT_NE(log.find("brittle run --resume " + out + "/cp"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out + "/cp.h5"));
  EXPECT_TRUE(fs::exists(out + "/cp.checkpoint.h5"));
  const int resumed = test::spawn_brittle({"run", "--resume", out + "/cp", "--quiet"}, dir.file("log2"));
  EXPECT_EQ(test::wait_child(resumed), 0) << test::read_file(dir.file("log2"));
  EXPECT_EQ(summary_hash(out + "/cp.summary.json"), uninterrupted_hash(scene));
}

// A long run's recorded series outgrow the 64 KiB that HDF5 allows an attribute: with the
// energies at every step, the checkpoint at step 4000 holds 4000 samples. It keeps them in a
// dataset, and the resumed run has the bits of the run never stopped.
TEST(CheckpointSignals, SeriesLongerThan64KiBAreKeptAndResumed) {
  json scene = checkpoint_scene("double");
  scene["time"]["end"] = 1e-3;                      // 40000 steps of 25 ns
  scene["outputs"]["energies"]["every"] = 2.5e-8;   // every step
  scene["outputs"]["snapshots"] = {1e-3};
  test::TempDir dir;
  const auto scene_path = test::write_json(dir, "scene.json", scene);
  const std::string out = dir.file("out");
  const int pid = test::spawn_brittle(
      {"run", scene_path, "--out", out, "--quiet", "--threads", "1", "--checkpoint-every", "2000"}, dir.file("log"));
  ASSERT_TRUE(wait_for(out + "/cp.checkpoint.previous.h5", 120)) << test::read_file(dir.file("log"));
  kill(pid, SIGINT);
  ASSERT_EQ(test::wait_child(pid), 130) << test::read_file(dir.file("log"));
  const hid_t file = H5Fopen((out + "/cp.checkpoint.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t set = H5Dopen2(file, "/meta/series", H5P_DEFAULT);
  EXPECT_GE(set, 0);
  const hid_t space = H5Dget_space(set);
  EXPECT_GT(H5Sget_simple_extent_npoints(space), 65536) << "the series this test is about";
  H5Sclose(space), H5Dclose(set), H5Fclose(file);
  const int resumed = test::spawn_brittle({"run", "--resume", out + "/cp", "--quiet"}, dir.file("log2"));
  EXPECT_EQ(test::wait_child(resumed), 0) << test::read_file(dir.file("log2"));
  EXPECT_EQ(summary_hash(out + "/cp.summary.json"), uninterrupted_hash(scene));
}

TEST(CheckpointSignals, CorruptLatestFallsBackToThePrevious) {
  json scene = checkpoint_scene("double");
  scene["time"]["end"] = 3e-4;
  scene["outputs"]["snapshots"] = {1e-4, 3e-4};
  test::TempDir dir;
  int status = 0;
  std::string log;
  const std::string out = interrupted_run(dir, scene, &status, &log);
  ASSERT_EQ(status, 130) << log;
  // Flip bytes in the middle of the latest checkpoint (a disk error), keeping its size.
  {
    std::fstream f(out + "/cp.checkpoint.h5", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(fs::file_size(out + "/cp.checkpoint.h5") / 2));
    f.write("garbage!garbage!", 16);
  }
  const int resumed = test::spawn_brittle({"run", "--resume", out + "/cp", "--quiet"}, dir.file("log2"));
  EXPECT_EQ(test::wait_child(resumed), 0) << test::read_file(dir.file("log2"));
  EXPECT_NE(test::read_file(dir.file("log2")).find("warning: resuming from an older checkpoint; " + out + "/cp.checkpoint.h5: checksum mismatch"), std::string::npos) << test::read_file(dir.file("log2"));
  EXPECT_EQ(summary_hash(out + "/cp.summary.json"), uninterrupted_hash(scene));
}

TEST(CheckpointSignals, TruncatedCheckpointsAreRefusedWithAClearMessage) {
  json scene = checkpoint_scene("double");
  scene["time"]["end"] = 3e-4;
  test::TempDir dir;
  int status = 0;
  std::string log;
  const std::string out = interrupted_run(dir, scene, &status, &log);
  ASSERT_EQ(status, 130) << log;
  for (const char* name : {"/cp.checkpoint.h5", "/cp.checkpoint.previous.h5"})
    fs::resize_file(out + name, fs::file_size(out + name) / 3);
  const auto before = test::directory_contents(dir.path());
  const auto r = test::run_brittle("run --resume " + out + "/cp --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--resume: no usable checkpoint for " + out + "/cp"), std::string::npos) << r.output;
  // One line, saying for each checkpoint why it is unusable.
  for (const char* name : {"/cp.checkpoint.h5: checksum mismatch", "/cp.checkpoint.previous.h5: checksum mismatch"})
    EXPECT_NE(r.output.find(out + name), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(test::directory_contents(dir.path()), before);  // nothing created, the bad checkpoints left as they were
}

TEST(CheckpointSignals, ResumeRefusesASceneFileOrOverrides) {
  EXPECT_EQ(test::run_brittle("run scene.json --resume x/cp").status, 2);
  EXPECT_EQ(test::run_brittle("run --resume x/cp --set grid.nx=41").status, 2);
  const auto r = test::run_brittle("run --resume /nonexistent/cp");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("missing"), std::string::npos) << r.output;
}

}  // namespace
