// Replays every kept fuzz input (corpus and former crashers) through its target: each must be
// accepted or refused with an InputError, never crash or throw anything else.
#include "fuzz/fuzz_targets.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryKeptInputIsHandled) {
  const fs::path root = fs::path(BRITTLE_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
  int replayed = 0;
  for (const auto& target_dir : fs::directory_iterator(root)) {
    const auto target = brittle::fuzz::target_by_name(target_dir.path().filename().string());
    ASSERT_NE(target, nullptr) << "no fuzz target named " << target_dir.path().filename();
    for (const auto& file : fs::directory_iterator(target_dir.path())) {
      const std::string bytes = brittle::test::read_file(file.path().string());
      EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) << file.path();
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 10);
}

}  // namespace

// Real checkpoints of the checkpoint target's scenes read back, and the target handles them.
// With BRITTLE_WRITE_FUZZ_SEEDS=DIR the test also leaves its files there as fuzz seeds
// (tests/fuzz/corpus/checkpoint/sudden-step3.checkpoint.h5 and the others came from it).
#include "core/summation.hpp"
#include "io/checkpoint.hpp"
#include "run/engine.hpp"
#include "run/recorder.hpp"
#include "scene/derived.hpp"

#include <cstdlib>

TEST(FuzzCorpus, CheckpointTargetReadsARealCheckpoint) {
  using namespace brittle;
  const fs::path dir = fs::temp_directory_path() / ("brittle-seed-" + std::to_string(::getpid()));
  for (const char* kind : {"sudden", "preloaded"}) {
    const bool preloaded = std::string(kind) == "preloaded";
    const auto scene = load_scene_json(nlohmann::json::parse(fuzz::kCheckpointScenes[preloaded]), {});
    ASSERT_EQ(scene.scene.loading.mode == LoadingMode::Preloaded, preloaded);
    const Derived derived = derive(scene.scene);
    Engine<double, PlainSum<double>> engine(scene.scene);
    Recorder<double, PlainSum<double>> recorder(scene.scene, derived, engine);
    Recording<double> rec;
    fs::create_directories(dir);
    const CheckpointIdentity id{scene.resolved, "double", "fuzz"};
    recorder.record(0, rec);
    for (int k = 1; k <= 6; ++k) {
      engine.step();
      recorder.record(k, rec);
      if (k % 3) continue;
      Checkpoint<double> cp;
      cp.step = k;
      cp.state = engine.state();
      engine.kernel().append_bond_state(cp.bond_bits);
      cp.broken_energy = engine.kernel().broken_energy_per_node();
      cp.complementary_work = engine.complementary_work_per_node();
      cp.recording = rec;
      write_checkpoint(checkpoint_paths((dir / (std::string(kind) + "-step" + std::to_string(k))).string()), id, cp);
    }
    const std::int64_t bond_bytes = derived.nodes * ((derived.stencil_size + 7) / 8);
    int files = 0;
    for (const auto& file : fs::directory_iterator(dir)) {
      const auto cp = read_checkpoint<double>(file.path().string(), id, 14, 10, bond_bytes, derived.steps);
      EXPECT_TRUE(cp.step == 3 || cp.step == 6);
      EXPECT_EQ(cp.build, "fuzz");
      EXPECT_EQ(cp.complementary_work.size(), preloaded ? 140u : 0u);  // 14 x 10 nodes
      EXPECT_FALSE(cp.recording.series.energies.empty());  // sampled every 2 steps
      const std::string bytes = brittle::test::read_file(file.path().string());
      EXPECT_NO_THROW(fuzz::checkpoint_target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      if (const char* seeds = std::getenv("BRITTLE_WRITE_FUZZ_SEEDS"))
        fs::copy_file(file.path(), fs::path(seeds) / file.path().filename(), fs::copy_options::overwrite_existing);
      ++files;
    }
    EXPECT_EQ(files, 2) << kind;
    fs::remove_all(dir);
  }
}

// Files that crash HDF5 1.10.8 when parsed (tests/fuzz/hdf5-crashers/README.md) are refused
// by the checksum before HDF5 reads them.
TEST(FuzzCorpus, HdfCrashersNeverReachHdf5) {
  using namespace brittle;
  const auto scene = load_scene_json(nlohmann::json::parse(fuzz::kCheckpointScenes[0]), {});
  const Derived derived = derive(scene.scene);
  const CheckpointIdentity id{scene.resolved, "double", "fuzz"};
  int files = 0;
  for (const auto& file : fs::directory_iterator(fs::path(BRITTLE_SOURCE_DIR) / "tests" / "fuzz" / "hdf5-crashers")) {
    if (file.path().extension() == ".md") continue;
    try {
      read_checkpoint<double>(file.path().string(), id, 14, 10, derived.nodes * ((derived.stencil_size + 7) / 8), derived.steps);
      ADD_FAILURE() << file.path() << " was accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
    }
    ++files;
  }
  EXPECT_GE(files, 1);
}
