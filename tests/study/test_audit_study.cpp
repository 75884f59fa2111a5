// What the audit study adds to study files: runs naming their float128 or double-double reference, tables beside
// the paper by frame, scatter figures and map panels picked from the data. Bad references stop
// `brittle study` with a message naming the key and exit status 2.
#include "core/errors.hpp"
#include "study/study_file.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace brittle {
namespace {

using json = nlohmann::json;

// Two tiny runs of the test scene (41 x 16, 10 steps): a double run and its float128 reference.
struct Fixture {
  test::TempDir dir;
  json study;
  Fixture() {
    test::write_study_scene(dir);
    study = {{"name", "tiny"},
             {"title", "a tiny audit"},
             {"runs", {{{"name", "d"}, {"scene", "scene.json"}, {"reference", "q"}},
                       {{"name", "q"}, {"scene", "scene.json"}, {"set", {"numerics.scalar=float128"}}}}},
             {"tables", {{{"kind", "runs"}, {"quantities", {{{"quantity", "reference_error"}, {"time", 2.5e-7}}}}}}}};
  }
  std::string error() { return test::study_error(test::write_json(dir, "study.json", study)); }
};

TEST(AuditStudyFile, ReferenceLoads) {
  Fixture f;
  EXPECT_EQ(f.error(), "");
}

TEST(AuditStudyFile, UnknownReferenceNamesTheKey) {
  Fixture f;
  f.study["runs"][0]["reference"] = "nope";
  const std::string e = f.error();
  EXPECT_NE(e.find("runs[0].reference"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown run 'nope'"), std::string::npos) << e;
  // From the command line: exit status 2, the same message, nothing written.
  const auto r = test::run_brittle("study " + f.dir.file("study.json") + " --out " + f.dir.file("runs") + " --reports " +
                                   f.dir.file("reports"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("runs[0].reference"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(f.dir.file("runs")));
}

TEST(AuditStudyFile, ReferenceMustBeFloat128OrDoubleDoubleAndWiderThanItsRun) {
  Fixture f;
  f.study["runs"][1]["set"] = {"numerics.scalar=long double"};
  EXPECT_NE(f.error().find("a reference must be a float128 or double-double run"), std::string::npos) << f.error();
  // Double-double (106 bits) is a reference for double (53) and is itself measured against float128 (113).
  f.study["runs"][1]["set"] = {"numerics.scalar=double-double"};
  EXPECT_EQ(f.error(), "");
  f.study["runs"][0]["set"] = {"numerics.scalar=double-double"};
  f.study["runs"][1]["set"] = {"numerics.scalar=float128"};
  EXPECT_EQ(f.error(), "");
  f.study["runs"][0]["set"] = {"numerics.scalar=float128"};
  f.study["runs"][1]["set"] = {"numerics.scalar=double-double"};
  EXPECT_NE(f.error().find("or wider; a reference must be wider"), std::string::npos) << f.error();
}

TEST(AuditStudyFile, ReferenceMustHaveTheSameOrderAndFrame) {
  Fixture f;
  f.study["runs"][1]["set"] = {"numerics.scalar=float128", "numerics.order=mirrored"};
  EXPECT_NE(f.error().find("differs from run 'd' in numerics.order"), std::string::npos) << f.error();
  f.study["runs"][1]["set"] = {"numerics.scalar=float128", "grid.frame=biased"};
  EXPECT_NE(f.error().find("in grid.frame"), std::string::npos) << f.error();
  f.study["runs"][1]["set"] = {"numerics.scalar=float128", "grid.nx=43"};
  EXPECT_NE(f.error().find("in grid"), std::string::npos) << f.error();
}

TEST(AuditStudyFile, ReferenceErrorNeedsAReference) {
  Fixture f;
  f.study["runs"][0].erase("reference");
  EXPECT_NE(f.error().find("needs run 'd' to name a \"reference\" run"), std::string::npos) << f.error();
}

TEST(AuditStudyFile, PickedPanelNeedsKnownRunsAndQuantity) {
  Fixture f;
  f.study["figures"] = {{{"name", "m"}, {"kind", "maps"},
                         {"panels", {{{"pick", "max"}, {"among", {"d", "x"}}, {"by", "whole_field"}, {"by_time", 2.5e-7},
                                      {"time", 2.5e-7}}}}}};
  EXPECT_NE(f.error().find("unknown run or group 'x'"), std::string::npos) << f.error();
  f.study["figures"][0]["panels"][0]["among"] = {"d", "q"};
  EXPECT_EQ(f.error(), "");
  f.study["figures"][0]["panels"][0]["pick"] = "median";
  EXPECT_NE(f.error().find("allowed: min or max"), std::string::npos) << f.error();
}

TEST(AuditStudyFile, PaperNumbersAreTable1s) {
  // The audit section repeats Table 1's numbers (a study reads one section): they must not drift.
  const json paper = test::read_json(std::string(BRITTLE_SOURCE_DIR) + "/reference/paper.json");
  EXPECT_EQ(paper.at("audit").at("data"), paper.at("table1").at("data"));
}

}  // namespace
}  // namespace brittle
