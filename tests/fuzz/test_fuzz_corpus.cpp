// Replays every kept fuzz input (corpus and former crashers) through its target: each must be
// accepted or refused with an InputError, never crash or throw anything else.
#include "fuzz/fuzz_targets.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace {

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryKeptInputIsHandled) {
  const fs::path root = fs::path(BRITTLE_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
  int replayed = 0;
  for (const auto& target_dir : fs::directory_iterator(root)) {
    const auto target = brittle::fuzz::target_by_name(target_dir.path().filename().string());
    ASSERT_NE(target, nullptr) << "no fuzz target named " << target_dir.path().filename();
    for (const auto& file : fs::directory_iterator(target_dir.path())) {
      std::ifstream in(file.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_NO_THROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) << file.path();
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 10);
}

}  // namespace
