// Study files validate before anything runs: unknown keys (with the nearest key suggested),
// duplicate run names, missing scenes, bad overrides and dangling references all fail with one
// message naming the key, exit status 2 from the command line, and no output files.
#include "core/errors.hpp"
#include "study/study_file.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace brittle {
namespace {

using json = nlohmann::json;
using test::TempDir;

// A valid study of two tiny runs (the test scene: 41 x 16 nodes, 10 steps of 25 ns) with a
// snapshot at 0.25 us, a maps figure and a table; each test breaks one thing.
struct Fixture {
  TempDir dir;
  json study;
  Fixture() {
    test::write_study_scene(dir);
    study = {{"name", "tiny"},
             {"title", "a tiny study"},
             {"runs", {{{"name", "a"}, {"scene", "scene.json"}}, {{"name", "b"}, {"scene", "scene.json"}, {"set", {"loading.traction=13e6"}}}}},
             {"tables", {{{"kind", "runs"}, {"quantities", {"lasting_branches", "mirror_symmetry"}}}}},
             {"figures", {{{"name", "maps"}, {"kind", "maps"}, {"panels", {{{"run", "a"}, {"time", 2.5e-7}}}}}}}};
  }
  std::string write() { return test::write_json(dir, "study.json", study); }
  // The InputError's full message, or "" if the study loads.
  std::string error() { return test::study_error(write()); }
};

TEST(StudyFile, ValidStudyLoadsWithItsRunsResolved) {
  Fixture f;
  const Study s = load_study(f.write(), {{"grid.nx", "43"}});
  ASSERT_EQ(s.runs.size(), 2u);
  // The run's name becomes the scene's name (its output files), the study-level --set applies to
  // every run and comes after the run's own overrides.
  EXPECT_EQ(s.runs[1].scene.scene.name, "b");
  EXPECT_EQ(s.runs[1].scene.scene.loading.traction, 13e6);
  EXPECT_EQ(s.runs[0].scene.scene.grid.nx, 43);
  EXPECT_NE(s.runs[0].scene_sha256, s.runs[1].scene_sha256);
}

TEST(StudyFile, UnknownTopLevelKeySuggestsTheNearest) {
  Fixture f;
  f.study["runz"] = f.study["runs"];
  f.study.erase("runs");
  f.study.erase("tables");
  f.study.erase("figures");
  const std::string e = f.error();
  EXPECT_NE(e.find("runz: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'runs'"), std::string::npos) << e;
}

TEST(StudyFile, UnknownRunKeyNamesItsPath) {
  Fixture f;
  f.study["runs"][1]["sett"] = f.study["runs"][1]["set"];
  const std::string e = f.error();
  EXPECT_NE(e.find("runs[1].sett: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'set'"), std::string::npos) << e;
}

TEST(StudyFile, DuplicateRunNamesAreRefused) {
  Fixture f;
  f.study["runs"][1]["name"] = "a";
  const std::string e = f.error();
  EXPECT_NE(e.find("runs[1].name: duplicate run name 'a' (also runs[0].name)"), std::string::npos) << e;
}

// Found by the study fuzzer: a number too large for a double parses as an out_of_range
// exception, not a parse error, and escaped as an internal error.
TEST(StudyFile, NumberTooLargeForADoubleIsAnInputError) {
  Fixture f;
  std::ofstream(f.dir.file("study.json")) << R"({"name": "tiny", "order": 1e999, "runs": []})";
  try {
    load_study(f.dir.file("study.json"), {});
    FAIL() << "a study with 1e999 loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("number overflow"), std::string::npos) << e.what();
  }
}

TEST(StudyFile, MissingSceneNamesTheKey) {
  Fixture f;
  f.study["runs"][0]["scene"] = "nowhere.json";
  const std::string e = f.error();
  EXPECT_NE(e.find("runs[0].scene"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.json' does not exist"), std::string::npos) << e;
}

TEST(StudyFile, BadOverrideInARunNamesTheRunAndTheSceneKey) {
  Fixture f;
  f.study["runs"][1]["set"] = {"grid.nz=100"};
  const std::string e = f.error();
  EXPECT_NE(e.find("runs[1] (\"b\""), std::string::npos) << e;
  EXPECT_NE(e.find("grid.nz: unknown key; did you mean 'grid.nx'?"), std::string::npos) << e;
}

TEST(StudyFile, OutOfRangeOverrideGivesTheAllowedRange) {
  Fixture f;
  f.study["runs"][0]["set"] = {"grid.ny=17"};
  const std::string e = f.error();
  EXPECT_NE(e.find("grid.ny: must be even"), std::string::npos) << e;
}

TEST(StudyFile, FigureNamingAnUnknownRun) {
  Fixture f;
  f.study["figures"][0]["panels"][0]["run"] = "c";
  const std::string e = f.error();
  EXPECT_NE(e.find("figures[0].panels[0].run: unknown run 'c'"), std::string::npos) << e;
}

TEST(StudyFile, MapAtATimeWithoutASnapshot) {
  Fixture f;
  f.study["figures"][0]["panels"][0]["time"] = 1e-7;
  const std::string e = f.error();
  EXPECT_NE(e.find("figures[0].panels[0].time: run 'a' has no snapshot at 0.1 us"), std::string::npos) << e;
}

TEST(StudyFile, UnknownQuantitySuggestsTheNearest) {
  Fixture f;
  f.study["tables"][0]["quantities"][1] = "mirror_symetry";
  const std::string e = f.error();
  EXPECT_NE(e.find("tables[0].quantities[1]: unknown quantity 'mirror_symetry'; did you mean 'mirror_symmetry'?"),
            std::string::npos)
      << e;
}

TEST(StudyFile, QuantityThatNeedsATimeWithoutOne) {
  Fixture f;
  f.study["tables"][0]["quantities"][1] = "divergence";
  const std::string e = f.error();
  EXPECT_NE(e.find("quantity 'divergence' needs a time"), std::string::npos) << e;
}

TEST(StudyFile, ClaimNamingAnUnknownRun) {
  Fixture f;
  test::write_json(f.dir, "paper.json",
                   {{"tiny", {{"claims", {{{"id", "x"}, {"statement", "s"}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-13"}, {"values", {{"run", "z"}, {"quantity", "lasting_branches"}}},
                                           {"test", "equals"}, {"value", 2}}}}}}});
  f.study["paper"] = {{"file", "paper.json"}, {"section", "tiny"}};
  const std::string e = f.error();
  EXPECT_NE(e.find("unknown run 'z'"), std::string::npos) << e;
  EXPECT_NE(e.find("claim x"), std::string::npos) << e;
}

TEST(StudyFile, ClaimWithAnUnknownTest) {
  Fixture f;
  test::write_json(f.dir, "paper.json",
                   {{"tiny", {{"claims", {{{"id", "x"}, {"statement", "s"}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-13"}, {"values", {{"run", "a"}, {"quantity", "lasting_branches"}}},
                                           {"test", "equal"}, {"value", 2}}}}}}});
  f.study["paper"] = {{"file", "paper.json"}, {"section", "tiny"}};
  const std::string e = f.error();
  EXPECT_NE(e.find("tiny.claims[0].test: unknown test 'equal'; did you mean 'equals'?"), std::string::npos) << e;
}

// A claim of the paper file's section "other" on runs "p" and "q", fixed before its runs.
json other_section_claim() {
  return {{"id", "o"}, {"statement", "s"}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-13"},
          {"values", {{"run", "p"}, {"quantity", "lasting_branches"}}}, {"than", {{"run", "q"}, {"quantity", "lasting_branches"}}},
          {"test", "less_than"}};
}

TEST(StudyFile, ClaimsFromAnotherSectionRunOnThisStudysRuns) {
  Fixture f;
  test::write_json(f.dir, "paper.json", {{"other", {{"claims", {other_section_claim()}}}}});
  f.study["paper"] = {{"file", "paper.json"}};
  f.study["claims_from"] = {{{"section", "other"}, {"configuration", "authors_code"}, {"runs", {{"p", "a"}, {"q", "b"}}}}};
  const Study s = load_study(f.write(), {});
  ASSERT_EQ(s.claims.size(), 1u);
  EXPECT_EQ(s.claims[0].key(), "o@authors_code");
  EXPECT_EQ(s.claims[0].statement_id, "o");
  EXPECT_EQ(claim_runs(s.claims[0]), (std::vector<std::string>{"a", "b"}));
  // A mapping that leaves a run of every claim out evaluates nothing, and says so.
  f.study["claims_from"][0]["runs"] = {{"p", "a"}};
  EXPECT_NE(f.error().find("no claim of section 'other' has all its runs mapped"), std::string::npos) << f.error();
  f.study["claims_from"][0]["runs"] = {{"p", "a"}, {"q", "c"}};  // a run this study does not have
  EXPECT_NE(f.error().find("unknown run 'c'"), std::string::npos) << f.error();
  f.study["claims_from"][0]["runs"] = {{"p", "a"}, {"q", "b"}};
  f.study["claims_from"][0]["configuration"] = "Authors";
  EXPECT_NE(f.error().find("lower-case"), std::string::npos) << f.error();
}

TEST(StudyFile, AClaimWithoutItsDateIsRefused) {
  Fixture f;
  json claim = other_section_claim();
  claim.erase("fixed_on");
  test::write_json(f.dir, "paper.json", {{"other", {{"claims", {claim}}}}});
  f.study["paper"] = {{"file", "paper.json"}, {"section", "other"}};
  EXPECT_NE(f.error().find("other.claims[0].fixed_on"), std::string::npos) << f.error();
}

TEST(StudyFile, CommandLineExitsTwoAndWritesNothing) {
  Fixture f;
  f.study["runs"][1]["name"] = "a";
  const std::string study = f.write();
  const std::string out = f.dir.file("runs"), reports = f.dir.file("reports");
  const auto r = test::run_brittle("study " + study + " --out " + out + " --reports " + reports);
  EXPECT_EQ(r.status, kExitInputError) << r.output;
  EXPECT_NE(r.output.find("duplicate run name 'a'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(reports));
}

TEST(StudyFile, UnknownStudyLevelOverrideExitsTwo) {
  Fixture f;
  const std::string study = f.write();
  const std::string out = f.dir.file("runs"), reports = f.dir.file("reports");
  const auto r = test::run_brittle("study " + study + " --set grid.nxx=10 --out " + out + " --reports " + reports);
  EXPECT_EQ(r.status, kExitInputError) << r.output;
  EXPECT_NE(r.output.find("--set grid.nxx: unknown scene key; did you mean 'grid.nx'?"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(reports));
}

}  // namespace
}  // namespace brittle

namespace brittle {
namespace {

// The elastic twin: another run of the study, the same scene without fracture.
struct TwinFixture : Fixture {
  TwinFixture() {
    study["runs"][1] = {{"name", "b"}, {"scene", "scene.json"}, {"set", {"fracture.model=none"}}};
    study["runs"][0]["elastic_twin"] = "b";
    study["tables"][0]["quantities"] = {{{"quantity", "crack_wave_change"}, {"time", 2.5e-7}}};
    study["tables"][0]["runs"] = {"a"};  // the twin itself has no twin
  }
};

TEST(StudyFile, ElasticTwinLoads) {
  TwinFixture f;
  EXPECT_EQ(f.error(), "");
  EXPECT_EQ(load_study(f.write(), {}).runs[0].elastic_twin, "b");
}

TEST(StudyFile, ElasticTwinMustBreakNoBond) {
  TwinFixture f;
  f.study["runs"][1]["set"] = json::array();
  const std::string e = f.error();
  EXPECT_NE(e.find("runs[0].elastic_twin: elastic twin 'b' must set fracture.model = none"), std::string::npos) << e;
}

TEST(StudyFile, ElasticTwinMustBeTheSameScene) {
  TwinFixture f;
  f.study["runs"][1]["set"] = {"fracture.model=none", "loading.traction=13e6"};
  const std::string e = f.error();
  EXPECT_NE(e.find("differs from run 'a' in loading.traction"), std::string::npos) << e;
  f.study["runs"][1]["set"] = {"fracture.model=none", "grid.nx=43"};
  EXPECT_NE(f.error().find("differs from run 'a' in grid"), std::string::npos);
  f.study["runs"][0]["elastic_twin"] = "a";
  EXPECT_NE(f.error().find("cannot be its own elastic twin"), std::string::npos);
  f.study["runs"][0]["elastic_twin"] = "c";
  EXPECT_NE(f.error().find("unknown run 'c'"), std::string::npos);
}

TEST(StudyFile, CrackWaveQuantitiesNeedATwin) {
  TwinFixture f;
  f.study["runs"][0].erase("elastic_twin");
  const std::string e = f.error();
  EXPECT_NE(e.find("quantity 'crack_wave_change' needs run 'a' to name an \"elastic_twin\" run"), std::string::npos) << e;
}

TEST(StudyFile, AsymmetryOnsetNeedsDamageSnapshots) {
  Fixture f;
  f.study["runs"][0]["set"] = {"outputs.snapshots=[]", "time.end=2.5e-7"};
  f.study["figures"] = json::array();
  f.study["tables"][0]["quantities"] = {"asymmetry_onset"};
  const std::string e = f.error();
  EXPECT_NE(e.find("quantity 'asymmetry_onset' reads the damage snapshots of run 'a', which has none"), std::string::npos) << e;
}

}  // namespace
}  // namespace brittle
