// The memory model of `brittle check --ranks N` (scene/rank_memory.hpp). Its NAME.h5 term counts
// the file's plate-sized datasets from run/write_outputs.hpp; a real file adds what does not grow
// with the plate (HDF5's metadata, the scene and summary, the time series of a fixed number of
// steps), so two grids' files differ by exactly the model's difference. Its other terms are
// checked against measured resident memory in `make bench` (reports/performance.md, "Memory per
// rank").
#include "scene/derived.hpp"
#include "scene/rank_memory.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace brittle;
namespace fs = std::filesystem;

// Fig. 4a's scene (its time step, 40 steps to 1 us) on a small grid with two snapshots of
// every field a run can write.
Overrides small_plate(int nx, int ny, const std::string& scalar) {
  return {{"grid.nx", std::to_string(nx)},
          {"grid.ny", std::to_string(ny)},
          {"numerics.scalar", scalar},
          {"time.end", "1e-6"},
          {"outputs.snapshots", "[5e-7, 1e-6]"},
          {"outputs.fields", "[\"damage\", \"displacement\", \"velocity\", \"energy_density\"]"}};
}

const std::string kScene = std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/fig4a.json";

// NAME.h5's size minus the model's plate-sized datasets, for one grid and scalar.
long long unmodelled_bytes(int nx, int ny, const std::string& scalar) {
  test::TempDir dir;
  std::string sets;
  for (const auto& [key, value] : small_plate(nx, ny, scalar)) sets += " --set '" + key + "=" + value + "'";
  const auto r = test::run_brittle("run " + kScene + sets + " --out " + dir.file("out") + " --quiet --threads 1");
  EXPECT_EQ(r.status, 0) << r.output;
  const LoadedScene loaded = load_scene_file(kScene, small_plate(nx, ny, scalar));
  const RankMemory m = rank_memory(loaded.scene, derive(loaded.scene), 1);
  return (long long)fs::file_size(dir.file("out/fig4a.h5")) - (long long)m.output_file;
}

TEST(RankMemory, OutputFileIsNameH5sPlateSizedDatasets) {
  // float (its vectors' viewer copies in float), double, and long double (its fields get a
  // double copy for viewers).
  for (const char* scalar : {"float", "double", "long double"}) {
    const long long small = unmodelled_bytes(60, 24, scalar), large = unmodelled_bytes(120, 48, scalar);
    EXPECT_GT(small, 0) << scalar;
    EXPECT_EQ(small, large) << scalar << ": the file grows with the plate by more or less than the model says";
  }
}

TEST(RankMemory, EveryRankHoldsThePlateAndRankZeroTheOutputs) {
  // Today's layout (README, "Running under MPI"): the other ranks hold the engine's state
  // (Derived::memory_bytes) and rank 0 also the snapshots and the file image, whatever N is.
  const LoadedScene loaded = load_scene_file(kScene, small_plate(404, 162, "double"));
  const Derived d = derive(loaded.scene);
  const RankMemory one = rank_memory(loaded.scene, d, 1), two = rank_memory(loaded.scene, d, 2),
                   many = rank_memory(loaded.scene, d, 64);
  EXPECT_EQ(one.other, 0);
  EXPECT_EQ(one.root, two.root);
  EXPECT_EQ(two.other, many.other);
  EXPECT_GT(two.other, d.memory_bytes);
  EXPECT_GT(two.root, two.other + one.snapshots + one.output_file);
  // Two snapshots of damage (1), displacement (2), velocity (2) and energy density (1): 6 numbers
  // a node each, in double.
  EXPECT_EQ(one.snapshots, 2 * 6 * 8 * d.nodes);
}

}  // namespace
