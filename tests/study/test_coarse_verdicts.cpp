// The paper inside the suite: the Table 1 float pair and Fig. 4a on the coarse grid (203 x 82,
// `make quick`'s grid, where the physics is meaningful: the crack branches as on the paper's
// grid), through `brittle study` as `make quick` runs them, with the verdicts that hold there.
// To stay within the suite's budget each study keeps only those runs and the claims about them
// (the same loader, runner and claim evaluation; the paper file's other claims need runs this
// test does not make).
//
// Every expected verdict below is copied from `make quick`'s reports, made with the brittle of
// commit 53150fb:
//   brittle study studies/table1.json --out RUNS --reports REPORTS --set grid.nx=203 --set grid.ny=82 --threads 1
//   (the same for studies/fig4.json), REPORTS/table1/results.json and REPORTS/fig4/results.json.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace brittle {
namespace {

using json = nlohmann::json;

// The runs a claim reads (its values and, for comparisons, the `than` operand).
std::set<std::string> runs_of(const json& claim) {
  std::set<std::string> runs{claim.at("values").at("run").get<std::string>()};
  if (claim.contains("than")) runs.insert(claim.at("than").at("run").get<std::string>());
  return runs;
}

// Runs studies/STUDY.json reduced to `keep` and the paper's claims about those runs only, on
// the coarse grid; returns claim id -> {verdict, numbers} from the study's results.json.
std::map<std::string, std::pair<std::string, std::string>> coarse_verdicts(const std::string& name,
                                                                           const std::set<std::string>& keep) {
  const std::string studies = std::string(BRITTLE_SOURCE_DIR) + "/studies/";
  json study = test::read_json(studies + name + ".json");
  json paper = test::read_json(studies + study.at("paper").at("file").get<std::string>());
  json runs = json::array();
  for (auto run : study.at("runs"))
    if (keep.count(run.at("name").get<std::string>())) {
      run["scene"] = studies + run.at("scene").get<std::string>();
      runs.push_back(run);
    }
  EXPECT_EQ(runs.size(), keep.size()) << "a kept run is missing from studies/" << name << ".json";
  json claims = json::array();
  for (const auto& claim : paper.at(name).at("claims")) {
    const auto reads = runs_of(claim);
    if (std::includes(keep.begin(), keep.end(), reads.begin(), reads.end())) claims.push_back(claim);
  }
  // Only this section, and only the claims about the kept runs: a kept claim whose statement's own
  // claim was left out stands for itself here.
  std::set<std::string> kept;
  for (const auto& c : claims) kept.insert(c.at("id").get<std::string>());
  for (auto& c : claims)
    if (c.contains("statement_id") && !kept.count(c.at("statement_id").get<std::string>())) {
      c.erase("statement_id");
      c.erase("configuration");
    }
  paper = {{name, paper.at(name)}};
  paper[name]["claims"] = claims;
  study["runs"] = runs;
  study.erase("tables");   // tables and figures need the runs left out; verdicts do not need them
  study.erase("figures");
  test::TempDir dir;
  study["paper"]["file"] = test::write_json(dir, "paper.json", paper);
  const std::string study_file = test::write_json(dir, name + ".json", study);
  const auto r = test::run_brittle("study " + study_file + " --out " + dir.file("runs") + " --reports " + dir.file("reports") +
                                   " --set grid.nx=203 --set grid.ny=82 --threads 1 --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
  std::map<std::string, std::pair<std::string, std::string>> out;
  const json results = test::read_json(dir.file("reports/" + name + "/results.json"));
  for (const auto& v : results.at("verdicts"))
    out[v.at("id").get<std::string>()] = {v.at("verdict").get<std::string>(), v.at("numbers").get<std::string>()};
  return out;
}

TEST(CoarseVerdicts, Table1FloatPair) {
  const auto v = coarse_verdicts("table1", {"table1-symmetric-float", "table1-biased-float"});
  ASSERT_EQ(v.size(), 4u);  // the four *-float claims of reference/paper.json's table1 section
  // From make quick's table1 report (see the top of this file): in float the divergence grows
  // (5.65e-06 .. 0.01579) and is within a factor 10 of the paper's numbers in both frames ...
  EXPECT_EQ(v.at("t1-grows-float").first, "agrees") << v.at("t1-grows-float").second;
  EXPECT_EQ(v.at("t1-symmetric-values-float").first, "agrees") << v.at("t1-symmetric-values-float").second;
  EXPECT_EQ(v.at("t1-biased-values-float").first, "agrees") << v.at("t1-biased-values-float").second;
  // ... while biased < symmetric at 5 and 10 us (3.09e-06 < 5.65e-06, 5.22e-06 < 1.91e-05).
  EXPECT_EQ(v.at("t1-biased-larger-float").first, "differs") << v.at("t1-biased-larger-float").second;
}

TEST(CoarseVerdicts, Fig4a) {
  const auto v = coarse_verdicts("fig4", {"fig4a"});
  ASSERT_EQ(v.size(), 2u);  // 4a-branches and 4a-symmetric: the fig4 claims about fig4a alone
  // From make quick's fig4 report (see the top of this file): one branching into two lasting
  // branches, mirrored to the bit (score 1).
  EXPECT_EQ(v.at("4a-branches").first, "agrees");
  EXPECT_EQ(v.at("4a-branches").second, "`fig4a` lasting branches = 2");
  EXPECT_EQ(v.at("4a-symmetric").first, "agrees");
  EXPECT_EQ(v.at("4a-symmetric").second, "`fig4a` mirror symmetry = 1");
}

}  // namespace
}  // namespace brittle
