// NAME.summary.json as a type: a run's summary read and written again is the same file, and
// every key the run writes has its place in the type.
#include "run/run_summary.hpp"
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace brittle {
namespace {

using json = nlohmann::json;

// The test scene (41 x 16 nodes, 12 MPa; tests/support) for 20 steps through the command line,
// with a damage snapshot and the energies: every section but the preload's and the ranks' keys.
std::string tiny_summary_file(const test::TempDir& dir) {
  auto scene = test::small_scene(41, 16, "tiny");
  scene["time"]["end"] = 5e-7;
  scene["outputs"]["snapshots"] = {5e-7};
  scene["outputs"]["energies"]["every"] = 2.5e-7;
  const std::string file = test::write_json(dir, "tiny.json", scene);
  const auto result = test::run_brittle("run " + file + " --out " + dir.path() + " --threads 1 --quiet");
  EXPECT_EQ(result.status, 0) << result.output;
  return run_paths(dir.path(), "tiny").summary;
}

TEST(RunSummary, ARunsSummaryReadAndWrittenAgainIsTheSameFile) {
  test::TempDir dir;
  const std::string text = test::read_file(tiny_summary_file(dir));
  const RunSummary s = summary_from_json(json::parse(text));
  EXPECT_EQ(summary_to_json(s).dump(2) + "\n", text);
  // The typed fields hold what the scene asked for: 41 x 16 nodes, 20 steps of 25 ns.
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.nx, 41);
  EXPECT_EQ(s.ny, 16);
  EXPECT_EQ(s.steps, 20);
  EXPECT_EQ(s.ranks, 1);
  EXPECT_FALSE(s.communication) << "one rank: no communication keys";
  EXPECT_TRUE(s.crack && s.energies && s.mirror_pair);
}

TEST(RunSummary, TheRanksKeysRoundTrip) {
  RunSummary s;
  s.ranks = 2;
  // Made-up seconds and rows of a two-rank split of 16 rows of 10 nodes; the nodes each rank's
  // state held: the plate, and rows 8 to 16 with a halo of 4 (at most 2 more rows, as rows moved).
  s.communication = RunSummary::Communication{0.25, 0.5, 0.125, 3, 2, {0, 8}, {160, 120}, {160, 140}};
  s.mirror_damage_first_difference = 1.5e-6;
  const json j = summary_to_json(s);
  EXPECT_EQ(j.at("communication_seconds").at("halo"), 0.25);
  EXPECT_EQ(j.at("rank_rows").at("last_starts"), json::array({0, 8}));
  const RunSummary back = summary_from_json(j);
  ASSERT_TRUE(back.communication);
  EXPECT_EQ(back.communication->gather_seconds, 0.5);
  EXPECT_EQ(back.communication->sample_seconds, 0.125);
  EXPECT_EQ(back.communication->row_moves, 3);
  EXPECT_EQ(back.communication->plate_gathers, 2);
  EXPECT_EQ(back.communication->rank_rows, (std::vector<int>{0, 8}));
  EXPECT_EQ(back.communication->state_nodes, (std::vector<std::int64_t>{160, 120}));
  EXPECT_EQ(back.communication->largest_state_nodes, (std::vector<std::int64_t>{160, 140}));
  EXPECT_EQ(back.mirror_damage_first_difference, 1.5e-6);
  EXPECT_EQ(summary_to_json(back), j);
}

TEST(RunSummary, KeysAnOlderSummaryLacksReadAsEmpty) {
  // A summary with the grid size only; "null" is how a run writes a time it never reached.
  const RunSummary s = summary_from_json(json{{"nx", 41}, {"ny", 16}, {"mirror_damage_first_difference", nullptr}});
  EXPECT_EQ(s.nx, 41);
  EXPECT_FALSE(s.scalar);
  EXPECT_FALSE(s.wall_seconds);
  EXPECT_FALSE(s.mirror_damage_first_difference);
  EXPECT_FALSE(s.crack);
}

}  // namespace
}  // namespace brittle
