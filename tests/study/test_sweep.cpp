// Sweeps in study files: a matrix of values expands, when the file is read, into one run per
// cell, in the order the name names the keys, with the study's set, the cell's values, the
// sweep's set and the where rules' sets as one override per key. Bad sweeps fail with one line
// naming the study file and the key (exit status 2 from the command line, nothing written).
#include "core/errors.hpp"
#include "study/study_file.hpp"
#include "study/sweep.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>

namespace brittle {
namespace {

using json = nlohmann::json;

std::vector<std::string> names_of(const std::vector<RunEntry>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs) out.push_back(r.name);
  return out;
}

// The error message expand_runs gives, or "" if the document expands.
std::string expansion_error(const json& study) {
  try {
    expand_runs(study, "study.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Expanding `study` fails with a message holding `text`.
void expect_error(const json& study, const std::string& text) {
  const std::string e = expansion_error(study);
  EXPECT_NE(e.find(text), std::string::npos) << e;
}

json scalar_by_frame() {
  return {{"runs",
           {{{"name", "m-{numerics.scalar}-{grid.frame}"},
             {"scene", "scene.json"},
             {"label", "{numerics.scalar}, {grid.frame}"},
             {"matrix", {{"grid.frame", {"symmetric", "biased"}}, {"numerics.scalar", {"float", "long double"}}}}}}},
          {"names", {{"numerics.scalar", {{"long double", "ldouble"}}}}}};
}

TEST(Sweep, CellsRunInTheOrderTheNameNamesTheKeys) {
  // The matrix object's own key order (JSON objects have none) does not matter: the name's does.
  const auto runs = expand_runs(scalar_by_frame(), "study.json");
  EXPECT_EQ(names_of(runs), (std::vector<std::string>{"m-float-symmetric", "m-float-biased", "m-ldouble-symmetric", "m-ldouble-biased"}));
  // Names take the short form, labels the value itself; overrides come in the name's order.
  EXPECT_EQ(runs[2].label, "long double, symmetric");
  EXPECT_EQ(runs[2].sets, (std::vector<std::string>{"numerics.scalar=long double", "grid.frame=symmetric"}));
  EXPECT_EQ(runs[2].scene, "scene.json");
  EXPECT_EQ(runs[2].path, "runs[0]");
}

TEST(Sweep, ARunWrittenOutIsOneRunAsBefore) {
  const json study = {{"runs", {{{"name", "a"}, {"scene", "s.json"}, {"set", {"grid.nx=43"}}}}}};
  const auto runs = expand_runs(study, "study.json");
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].label, "a");  // the label defaults to the name
  EXPECT_EQ(runs[0].sets, std::vector<std::string>{"grid.nx=43"});
}

TEST(Sweep, OneValuePerKeyInItsFirstPlaceWithTheLastValue) {
  json study = scalar_by_frame();
  study["set"] = {"grid.nx=203", "time.end=4.6e-05", "numerics.order=mirrored"};
  study["runs"][0]["set"] = {"outputs.snapshots=[1e-05]", "time.end=3e-05"};
  study["runs"][0]["where"] = {{{"match", {{"numerics.scalar", "float"}}}, {"set", {"time.end=1e-05"}}}};
  study["runs"].push_back({{"name", "search"}, {"scene", "s.json"}, {"set", {"numerics.order=search", "grid.nx=404"}}});
  const auto runs = expand_runs(study, "study.json");
  // The study's set, the cell's values, the sweep's set, then the where rule's.
  EXPECT_EQ(runs[0].sets, (std::vector<std::string>{"grid.nx=203", "time.end=1e-05", "numerics.order=mirrored",
                                                    "numerics.scalar=float", "grid.frame=symmetric", "outputs.snapshots=[1e-05]"}));
  EXPECT_EQ(runs[2].sets, (std::vector<std::string>{"grid.nx=203", "time.end=3e-05", "numerics.order=mirrored",
                                                    "numerics.scalar=long double", "grid.frame=symmetric",
                                                    "outputs.snapshots=[1e-05]"}));
  // A run written out gets the study's set too.
  EXPECT_EQ(runs[4].sets, (std::vector<std::string>{"grid.nx=404", "time.end=4.6e-05", "numerics.order=search"}));
}

TEST(Sweep, ElasticTwinIsATemplateAsTheReferenceIs) {
  json study = scalar_by_frame();
  study["runs"][0]["elastic_twin"] = "twin-{numerics.scalar}-{grid.frame}";
  study["runs"].push_back({{"name", "a"}, {"scene", "s.json"}, {"elastic_twin", "b"}});
  const auto runs = expand_runs(study, "study.json");
  EXPECT_EQ(runs[0].elastic_twin, "twin-float-symmetric");
  EXPECT_EQ(runs[3].elastic_twin, "twin-ldouble-biased") << "the short form, as in names";
  EXPECT_EQ(runs[4].elastic_twin, "b") << "a run written out names its twin as it stands";
  study["runs"][0]["elastic_twin"] = "twin-{numerics.order}";
  expect_error(study, "runs[0].elastic_twin: 'twin-{numerics.order}' names {numerics.order}, which is not swept here");
}

TEST(Sweep, ExceptLeavesCellsOutAndWhereChangesLabelsAndReferences) {
  json study = scalar_by_frame();
  study["runs"][0]["matrix"]["numerics.scalar"] = {"float", "long double", "float128"};
  study["names"]["numerics.scalar"]["float128"] = "f128";
  study["runs"][0]["reference"] = "m-f128-{grid.frame}";
  study["runs"][0]["except"] = {{{"numerics.scalar", "float128"}, {"grid.frame", "biased"}}};
  study["runs"][0]["where"] = {{{"match", {{"numerics.scalar", "float128"}}}, {"reference", ""}, {"label", "the reference"}},
                               {{"match", {{"numerics.scalar", {"float", "long double"}}, {"grid.frame", "biased"}}}, {"reference", "none-{grid.frame}"}}};
  const auto runs = expand_runs(study, "study.json");
  EXPECT_EQ(names_of(runs), (std::vector<std::string>{"m-float-symmetric", "m-float-biased", "m-ldouble-symmetric", "m-ldouble-biased",
                                                      "m-f128-symmetric"}));
  EXPECT_EQ(runs[0].reference, "m-f128-symmetric");
  EXPECT_EQ(runs[1].reference, "none-biased");
  EXPECT_EQ(runs[4].reference, "");
  EXPECT_EQ(runs[4].label, "the reference");
}

TEST(Sweep, KeysOfOnesOwnSweepObjectsWithANameALabelAndOverrides) {
  const json study = {
      {"runs",
       {{{"name", "c{figure}-{variant}"},
         {"scene", "scenes/fig{figure}.json"},
         {"label", "fig{figure}: {variant}"},
         {"matrix",
          {{"figure", {{{"name", "4a"}}, {{"name", "10"}}}},
           {"variant", {{{"name", "paper"}, {"label", "the paper's set"}},
                        {{"name", "edges"}, {"label", "edge rows"}, {"set", {"conventions.edge_rows=unbreakable"}}}}}}}}}}};
  const auto runs = expand_runs(study, "study.json");
  EXPECT_EQ(names_of(runs), (std::vector<std::string>{"c4a-paper", "c4a-edges", "c10-paper", "c10-edges"}));
  EXPECT_EQ(runs[3].scene, "scenes/fig10.json");
  EXPECT_EQ(runs[3].label, "fig10: edge rows");
  EXPECT_EQ(runs[3].sets, std::vector<std::string>{"conventions.edge_rows=unbreakable"});
  EXPECT_TRUE(runs[2].sets.empty());
}

TEST(Sweep, UnknownMatrixKeySuggestsTheSceneKey) {
  json study = scalar_by_frame();
  study["runs"][0]["matrix"]["numerics.scaler"] = {"float"};
  expect_error(study, "runs[0].matrix.numerics.scaler: unknown scene key; did you mean 'numerics.scalar'?");
  expect_error(study, "in study.json");
}

TEST(Sweep, TemplateNamingAKeyThatIsNotSwept) {
  json study = scalar_by_frame();
  study["runs"][0]["label"] = "{numerics.order}";
  expect_error(study, "runs[0].label: '{numerics.order}' names {numerics.order}, which is not swept here (swept: "
                      "numerics.scalar, grid.frame)");
  study = scalar_by_frame();
  study["runs"][0]["name"] = "m-{numerics.scalar}";  // grid.frame is swept but not in the name
  expect_error(study, "runs[0].matrix.grid.frame: swept but not in the name");
  study["runs"][0]["name"] = "m-{numerics.scalar-{grid.frame}";
  expect_error(study, "runs[0].name: expected {KEY}");
}

TEST(Sweep, TwoCellsWithOneName) {
  json study = scalar_by_frame();
  study["names"]["numerics.scalar"]["float"] = "ldouble";
  expect_error(study, "runs[0].name: two cells are named 'm-ldouble-symmetric' (numerics.scalar=float, grid.frame=symmetric; "
                      "numerics.scalar=long double, grid.frame=symmetric)");
  study = scalar_by_frame();
  study["runs"].push_back({{"name", "m-float-biased"}, {"scene", "s.json"}});
  expect_error(study, "runs[1].name: duplicate run name 'm-float-biased' (also runs[0].name, the cell "
                      "numerics.scalar=float, grid.frame=biased)");
}

TEST(Sweep, WhereAndExceptNameValuesTheSweepTakes) {
  json study = scalar_by_frame();
  study["runs"][0]["where"] = {{{"match", {{"grid.frame", "biassed"}}}, {"set", {"time.end=1e-05"}}}};
  expect_error(study, "runs[0].where[0].match.grid.frame: 'biassed' is not one of its values (symmetric, biased)");
  study["runs"][0]["where"] = {{{"match", {{"numerics.order", "search"}}}, {"set", {"time.end=1e-05"}}}};
  expect_error(study, "runs[0].where[0].match.numerics.order: not swept here");
  // A where rule whose every cell is left out matches nothing.
  study["runs"][0]["where"] = {{{"match", {{"grid.frame", "biased"}}}, {"set", {"time.end=1e-05"}}}};
  study["runs"][0]["except"] = {{{"grid.frame", "biased"}}};
  expect_error(study, "runs[0].where[0]: matches no run of this sweep");
  study["runs"][0].erase("where");
  study["runs"][0]["except"] = {{{"numerics.scalar", "double"}}};
  expect_error(study, "runs[0].except[0].numerics.scalar: 'double' is not one of its values (float, long double)");
}

TEST(Sweep, OtherMistakes) {
  json study = scalar_by_frame();
  study["runs"][0]["set"] = {"numerics.scalar=double"};
  expect_error(study, "runs[0].set[0]: sets numerics.scalar, which this sweep sweeps");
  study = scalar_by_frame();
  study["names"]["numerics.scalar"]["double-double"] = "dd";
  expect_error(study, "names.numerics.scalar: no sweep gives numerics.scalar the value 'double-double'");
  study = scalar_by_frame();
  study["runs"][0]["matrix"]["grid.frame"] = {"symmetric", "symmetric"};
  expect_error(study, "runs[0].matrix.grid.frame[1]: 'symmetric' is listed twice");
  study = scalar_by_frame();
  study["runs"][0]["set"] = {"name=x"};
  expect_error(study, "runs[0].set[0]: the run's name is its study name");
  study = {{"runs", {{{"name", "a"}, {"scene", "s.json"}, {"except", json::array()}}}}};
  expect_error(study, "runs[0].except: only a run with a 'matrix' takes this key");
  // A sweep of more runs than any study needs is refused before it is expanded.
  json big = json::array();
  for (int k = 0; k < 101; ++k) big.push_back(k);
  study = {{"runs", {{{"name", "{grid.nx}-{grid.ny}"}, {"scene", "s.json"}, {"matrix", {{"grid.nx", big}, {"grid.ny", big}}}}}}};
  expect_error(study, "gives 10201 cells; a sweep may give at most 10000 runs");
}

// "ranks": how many ranks of mpirun a run may take (study/run_plan.hpp); each cell of a sweep
// takes the sweep's, a run written out its own, and 1 is the default. It is no scene key.
TEST(Sweep, RanksOfARunOrOfEverySweepCell) {
  json study = scalar_by_frame();
  study["runs"][0]["ranks"] = 4;
  study["runs"].push_back({{"name", "alone"}, {"scene", "scene.json"}});
  study["runs"].push_back({{"name", "pair"}, {"scene", "scene.json"}, {"ranks", 2}});
  const auto runs = expand_runs(study, "study.json");
  ASSERT_EQ(runs.size(), 6u);
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(runs[k].ranks, 4) << runs[k].name;
  EXPECT_EQ(runs[4].ranks, 1);
  EXPECT_EQ(runs[5].ranks, 2);
  EXPECT_TRUE(runs[5].sets.empty());
  for (const json& bad : {json(0), json(-1), json(2.5), json("2"), json(1 << 21)}) {
    study["runs"][2]["ranks"] = bad;
    expect_error(study, "runs[2].ranks: allowed: an integer from 1 to 1048576");
  }
}

// Groups: named lists of runs, by name or by the values of their resolved scenes.
struct GroupFixture {
  test::TempDir dir;
  json study;
  GroupFixture() {
    test::write_study_scene(dir);
    study = scalar_by_frame();
    study["name"] = "tiny";
    study["title"] = "a tiny sweep";
    study["runs"].push_back({{"name", "extra"}, {"scene", "scene.json"}, {"set", {"grid.frame=biased"}}});
    study["groups"] = {{"biased", {{{"grid.frame", "biased"}}}},
                       {"floats", {{{"numerics.scalar", "float"}, {"grid.nx", "41"}}, "m-ldouble-symmetric"}}};
    study["tables"] = {{{"kind", "runs"}, {"runs", {"biased", "m-float-symmetric"}}, {"quantities", {"lasting_branches"}}}};
  }
  std::string write() { return test::write_json(dir, "study.json", study); }
  std::string error() { return test::study_error(write()); }
};

TEST(SweepGroups, ASelectionIsEveryRunWithThoseValuesInTheOrderOfTheRuns) {
  GroupFixture f;
  const Study s = load_study(f.write(), {});
  EXPECT_EQ(s.groups.at("biased"), (std::vector<std::string>{"m-float-biased", "m-ldouble-biased", "extra"}));
  // "41" matches the resolved 41 as --set grid.nx=41 would; a run's name follows the selection.
  EXPECT_EQ(s.groups.at("floats"), (std::vector<std::string>{"m-float-symmetric", "m-float-biased", "m-ldouble-symmetric"}));
  EXPECT_EQ(s.tables[0].runs, (std::vector<std::string>{"m-float-biased", "m-ldouble-biased", "extra", "m-float-symmetric"}));
  EXPECT_EQ(s.runs_named({"m-float-symmetric", "biased"}, "--only"),
            (std::vector<std::string>{"m-float-symmetric", "m-float-biased", "m-ldouble-biased", "extra"}));
}

TEST(SweepGroups, ASelectionReadsTheScenesAsTheStudyFileWritesThem) {
  // A study-level --set (make quick's grid) changes every run, not which runs a group names.
  GroupFixture f;
  const Study s = load_study(f.write(), {{"grid.nx", "43"}, {"grid.frame", "symmetric"}});
  EXPECT_EQ(s.runs[0].scene.scene.grid.nx, 43);
  EXPECT_EQ(s.groups.at("biased"), (std::vector<std::string>{"m-float-biased", "m-ldouble-biased", "extra"}));
  EXPECT_EQ(s.groups.at("floats"), (std::vector<std::string>{"m-float-symmetric", "m-float-biased", "m-ldouble-symmetric"}));
}

TEST(SweepGroups, ASelectionOfRunsValidOnlyWithTheCommandLinesSetIsRefused) {
  GroupFixture f;
  f.study["runs"][1]["set"] = {"grid.ny=17"};  // odd: refused, unless --set grid.ny=16 mends it
  try {
    load_study(f.write(), {{"grid.ny", "16"}});
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("groups: run 'extra' as the study file writes it (without --set): grid.ny: must be even"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepGroups, ClaimsNameGroups) {
  GroupFixture f;
  test::write_json(f.dir, "paper.json",
                   {{"tiny", {{"claims", {{{"id", "x"}, {"statement", "s"}, {"values", {{"runs", {"biased"}}, {"quantity", "lasting_branches"}}},
                                           {"test", "at_most"}, {"value", 9}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-21"}}}}}}});
  f.study["paper"] = {{"file", "paper.json"}, {"section", "tiny"}};
  const Study s = load_study(f.write(), {});
  ASSERT_EQ(s.claims.size(), 1u);
  ASSERT_EQ(s.claims[0].values.size(), 3u);
  EXPECT_EQ(s.claims[0].values[2].run, "extra");
}

TEST(SweepGroups, BadGroupsNameTheKey) {
  GroupFixture f;
  f.study["groups"]["biased"] = {{{"grid.frame", "skewed"}}};
  EXPECT_NE(f.error().find("groups.biased[0]: selects no run"), std::string::npos) << f.error();
  f.study["groups"]["biased"] = {{{"grid.frme", "biased"}}};
  EXPECT_NE(f.error().find("groups.biased[0].grid.frme: unknown scene key; did you mean 'grid.frame'?"), std::string::npos)
      << f.error();
  f.study["groups"]["biased"] = {"m-float-biased", {{"grid.frame", "biased"}}};
  EXPECT_NE(f.error().find("groups.biased[1]: run 'm-float-biased' is already in the group"), std::string::npos) << f.error();
  f.study["groups"]["biased"] = {"m-float-biassed"};
  EXPECT_NE(f.error().find("groups.biased[0]: unknown run 'm-float-biassed'; did you mean 'm-float-biased'?"), std::string::npos)
      << f.error();
  f.study["groups"] = {{"extra", {"m-float-biased"}}};
  EXPECT_NE(f.error().find("groups.extra: a run has this name"), std::string::npos) << f.error();
  f.study["groups"] = {{"biased", {"m-float-biased"}}};
  f.study["tables"][0]["runs"] = {"biassed"};
  EXPECT_NE(f.error().find("tables[0].runs[0]: unknown run or group 'biassed'; did you mean 'biased'?"), std::string::npos)
      << f.error();
}

TEST(SweepGroups, CommandLineRefusesEachBadSweepWithExitTwoAndWritesNothing) {
  struct Bad {
    const char* what;
    std::function<void(json&)> change;
    std::string message;  // after "KEY: "
  };
  const std::vector<Bad> cases = {
      {"unknown key in a matrix", [](json& s) { s["runs"][0]["matrix"]["numerics.scaler"] = {"float"}; },
       "runs[0].matrix.numerics.scaler: unknown scene key; did you mean 'numerics.scalar'?"},
      {"template naming a key not swept", [](json& s) { s["runs"][0]["label"] = "{numerics.order}"; },
       "runs[0].label: '{numerics.order}' names {numerics.order}, which is not swept here"},
      {"two cells with one name", [](json& s) { s["names"]["numerics.scalar"]["float"] = "ldouble"; },
       "runs[0].name: two cells are named 'm-ldouble-symmetric'"},
      {"a where naming no value", [](json& s) { s["runs"][0]["where"] = {{{"match", {{"grid.frame", "skew"}}}, {"reference", ""}}}; },
       "runs[0].where[0].match.grid.frame: 'skew' is not one of its values (symmetric, biased)"},
      {"a where whose cells are all left out",
       [](json& s) {
         s["runs"][0]["where"] = {{{"match", {{"grid.frame", "biased"}}}, {"reference", ""}}};
         s["runs"][0]["except"] = {{{"grid.frame", "biased"}}};
       },
       "runs[0].where[0]: matches no run of this sweep"},
      {"a sweep asking for no ranks", [](json& s) { s["runs"][0]["ranks"] = 0; },
       "runs[0].ranks: allowed: an integer from 1 to 1048576"},
  };
  for (const auto& c : cases) {
    GroupFixture f;
    c.change(f.study);
    const std::string study = f.write();
    for (const std::string extra : {"", " --list"}) {
      const auto r = test::run_brittle("study " + study + extra + " --out " + f.dir.file("runs") + " --reports " + f.dir.file("reports"));
      EXPECT_EQ(r.status, kExitInputError) << c.what << ": " << r.output;
      EXPECT_NE(r.output.find(c.message), std::string::npos) << c.what << ": " << r.output;
      EXPECT_NE(r.output.find("in " + study), std::string::npos) << c.what << ": " << r.output;
      EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.what << ": one line: " << r.output;
      EXPECT_FALSE(std::filesystem::exists(f.dir.file("runs"))) << c.what;
      EXPECT_FALSE(std::filesystem::exists(f.dir.file("reports"))) << c.what;
    }
  }
}

TEST(SweepGroups, OnlyRunsTheNamedRunsAndGroupsAndWritesNoPage) {
  GroupFixture f;
  const std::string study = f.write();
  const std::string dirs = " --threads 1 --quiet --out " + f.dir.file("runs") + " --reports " + f.dir.file("reports");
  auto r = test::run_brittle("study " + study + " --only nope" + dirs);
  EXPECT_EQ(r.status, kExitInputError) << r.output;
  EXPECT_NE(r.output.find("--only: unknown run or group 'nope'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(f.dir.file("runs")));
  r = test::run_brittle("study " + study + " --only biased --only m-float-symmetric" + dirs);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs of 5 (--only)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4 ran, 0 skipped of the 4 selected; no page"), std::string::npos) << r.output;
  for (const std::string run : {"m-float-symmetric", "m-float-biased", "m-ldouble-biased", "extra"})
    EXPECT_TRUE(std::filesystem::exists(f.dir.file("runs/tiny/" + run + ".summary.json"))) << run;
  EXPECT_FALSE(std::filesystem::exists(f.dir.file("runs/tiny/m-ldouble-symmetric.summary.json")));
  EXPECT_FALSE(std::filesystem::exists(f.dir.file("reports/tiny.md")));
  // The whole study then runs only the run left and draws the page.
  r = test::run_brittle("study " + study + dirs);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1 ran, 4 skipped"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(f.dir.file("reports/tiny.md")));
}

}  // namespace
}  // namespace brittle
