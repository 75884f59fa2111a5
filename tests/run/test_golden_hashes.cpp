// Regression checks, not physics: the final state_sha256 of a few short runs, pinned in
// reference/golden_hashes.json (made by scripts/make-golden-hashes.py; each entry's comment says
// with which binary and command). The other tests compare the kernels with each other and with
// closed forms; a change that moves the bits of both kernels alike (law constants, integrator,
// pre-crack, family order, frame) passes them all and fails here. Anything that changes the
// arithmetic of a run moves these hashes; a commit that regenerates the file must explain why.
// `make test-portable` runs these in a build without SIMD packs: the bits may not depend on them.
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace brittle {
namespace {

using json = nlohmann::json;

const json& golden_runs() {
  static const json runs = test::read_json(std::string(BRITTLE_SOURCE_DIR) + "/reference/golden_hashes.json").at("runs");
  return runs;
}

std::vector<std::string> golden_names() {
  std::vector<std::string> names;
  for (const auto& run : golden_runs()) names.push_back(run.at("name").get<std::string>());
  return names;
}

const json& golden(const std::string& name) {
  for (const auto& run : golden_runs())
    if (run.at("name") == name) return run;
  throw std::runtime_error("no golden run " + name);
}

class GoldenHash : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenHash, FinalStateHasThePinnedBits) {
  const json& entry = golden(GetParam());
  Overrides overrides{{"name", GetParam()}};
  for (const auto& set : entry.at("set")) {
    const std::string s = set.get<std::string>();
    overrides.emplace_back(s.substr(0, s.find('=')), s.substr(s.find('=') + 1));
  }
  const LoadedScene scene = load_scene_file(std::string(BRITTLE_SOURCE_DIR) + "/" + entry.at("scene").get<std::string>(), overrides);
  test::TempDir dir;
  RunOptions options;
  options.out_dir = dir.path();
  options.quiet = true;
  const json summary = run_scene(scene, options);
  std::cout << GetParam() << ": packs " << summary.at("provenance").at("packs").get<std::string>() << ", state_sha256 "
            << summary.at("state_sha256").get<std::string>() << "\n";
  EXPECT_GT(summary.at("broken_bonds").get<long>(), 0) << "the run must reach the break path";
  EXPECT_EQ(summary.at("steps"), entry.at("steps"));
  EXPECT_EQ(summary.at("broken_bonds"), entry.at("broken_bonds"));
  EXPECT_EQ(summary.at("state_sha256"), entry.at("state_sha256")) << entry.at("comment").get<std::string>();
}

INSTANTIATE_TEST_SUITE_P(Pinned, GoldenHash, ::testing::ValuesIn(golden_names()), [](const auto& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
});

TEST(GoldenHashes, CoverTheCasesTheyAreFor) {
  // The list: every scalar the suite pins on Fig. 4a, the other accumulator, order and
  // frame, the damage-dependent law beside the constant one under the same load, and stochastic
  // rounding in double and float (its draws, and its bits without packs).
  std::vector<std::string> expected{"fig4a-coarse-double", "fig4a-coarse-float", "fig4a-coarse-long-double",
                                    "fig4a-coarse-kahan-mirrored-biased", "fig4c-coarse-5us", "fig9b-coarse-5us",
                                    "fig4a-coarse-stochastic-double", "fig4a-coarse-stochastic-float"};
  EXPECT_EQ(golden_names(), expected);
  EXPECT_NE(golden("fig9b-coarse-5us").at("broken_bonds"), golden("fig4c-coarse-5us").at("broken_bonds"))
      << "the damage-dependent law must have acted by the end of its run";
}

}  // namespace
}  // namespace brittle
