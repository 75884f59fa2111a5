// The ledger: rows by statement from the studies' results (the verdicts of the claims, nothing
// typed), each difference explained by the causes file, and reports/README.md refused while a
// difference on the paper's grids has neither a cause nor an "unexplained" entry.
#include "core/errors.hpp"
#include "study/ledger.hpp"
#include "study/study_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace brittle {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

json claim(const std::string& id, json extra) {
  json c = {{"id", id}, {"statement", "the paper's " + id}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-13"},
            {"values", {{"run", "r"}, {"quantity", "crack_length"}}}, {"test", "at_least"}, {"value", 1}};
  if (extra.is_object()) c.update(extra);
  return c;
}

// The paper file: statements "a" and "b"; "a-float" tests "a" in float; "e" is exploratory.
json paper_file() {
  return {{"sec", {{"claims", {claim("a", nullptr), claim("b", nullptr), claim("a-float", {{"statement_id", "a"}, {"configuration", "float"}}),
                              claim("e", {{"fixed", "after_runs"}})}}}}};
}

json verdict(const std::string& key, const std::string& claim_id, const std::string& statement, const std::string& configuration,
             const std::string& outcome) {
  return {{"id", key}, {"claim", claim_id}, {"statement_id", statement}, {"configuration", configuration}, {"verdict", outcome},
          {"grid", "404 x 162"}, {"runs", {"r"}}, {"statement", "s"}, {"source", "Sec. 3.1"}};
}

// A study's results.json as the study runner writes it.
json results(const std::string& name, int order, json verdicts) {
  return {{"format", kResultsFormat}, {"name", name}, {"title", name}, {"order", order}, {"page", name + ".md"},
          {"overrides", json::array()}, {"verdicts", verdicts}, {"counts", {{"agrees", 0}, {"differs", 0}}},
          {"figures", json::array()}, {"paper_file", "../paper.json"}};
}

std::vector<json> two_studies(const std::string& a_float_outcome) {
  return {results("one", 1, {verdict("a", "a", "a", "paper", "differs"), verdict("b", "b", "b", "paper", "agrees"),
                             verdict("e", "e", "e", "paper", "agrees")}),
          results("two", 2, {verdict("a-float", "a-float", "a", "float", a_float_outcome),
                             verdict("b@authors_code", "b", "b", "authors_code", "agrees")})};
}

TEST(Ledger, OneRowPerStatementWithEveryConfiguration) {
  const auto claims = parse_paper_claims(paper_file(), "paper.json");
  const Ledger l = build_ledger(ledger_evaluations(two_studies("agrees"), claims), Causes{});
  ASSERT_EQ(l.rows.size(), 3u);  // a, b, e
  EXPECT_EQ(l.rows[0].statement_id, "a");
  ASSERT_EQ(l.rows[0].evaluations.size(), 2u);
  EXPECT_EQ(l.rows[0].evaluations[1].configuration, "float");
  EXPECT_EQ(l.rows[1].evaluations[1].key, "b@authors_code");
  // The paper file marks "e" exploratory: no verdict, whatever the results say.
  EXPECT_EQ(l.rows[2].first().verdict, "exploratory");
  ASSERT_EQ(l.missing_causes.size(), 1u);  // "a" differs in the paper's configuration
  EXPECT_NE(l.missing_causes[0].find("'a'"), std::string::npos) << l.missing_causes[0];
}

TEST(Ledger, CountsAndCausesComeFromTheClaimsAndTheCausesFile) {
  const auto claims = parse_paper_claims(paper_file(), "paper.json");
  test::TempDir dir;
  const Causes causes = load_causes(
      test::write_json(dir, "causes.json",
                       {{"causes", {{{"statement", "a"}, {"configurations", {"paper", "float"}}, {"cause", "the measured cause"},
                                     {"measured_by", {"b@authors_code"}}}}}}),
      claims);
  const Ledger l = build_ledger(ledger_evaluations(two_studies("differs"), claims), causes);
  EXPECT_TRUE(l.missing_causes.empty());
  const std::string md = ledger_markdown(l, causes, "ledger/ledger.png");
  EXPECT_NE(md.find("**3 statements of the paper: 1 reproduced, 1 differ with a measured cause, 0 differ unexplained, "
                    "1 exploratory"),
            std::string::npos)
      << md;
  // The cause links the claim that measures it: its page, its run and its verdict.
  EXPECT_NE(md.find("the measured cause | [b@authors_code](two.md) on `r`: agrees"), std::string::npos) << md;
  EXPECT_NE(md.find("![The ledger"), std::string::npos);
  std::string csv;
  const GridPanel figure = ledger_figure(l, causes, "ledger.csv", csv);
  EXPECT_EQ(figure.rows, (std::vector<std::string>{"a", "b", "e"}));
  EXPECT_EQ(figure.columns, (std::vector<std::string>{"paper", "float", "authors_code"}));
  // a: differs with a measured cause (category 1, mark 0) in paper and float; e exploratory (3).
  EXPECT_NE(csv.find("0,0,1,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("0,1,1,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("2,0,3,-1\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("2,2,5,-1\n"), std::string::npos) << csv;  // not tested
}

// A statement tested twice in one configuration: its cell in the figure stands for both claims,
// so one that agrees and one that differs are drawn as a disagreement (category 2), with the
// differing claim's cause, whichever claim comes first.
TEST(Ledger, ACellOfTwoClaimsThatDisagreeIsDrawnAsSuch) {
  json paper = paper_file();
  paper["sec"]["claims"].push_back(claim("a-float-again", {{"statement_id", "a"}, {"configuration", "float"}}));
  const auto claims = parse_paper_claims(paper, "paper.json");
  auto studies = two_studies("agrees");
  studies.push_back(results("three", 3, {verdict("a-float-again", "a-float-again", "a", "float", "differs")}));
  const Ledger l = build_ledger(ledger_evaluations(studies, claims), Causes{});
  std::string csv;
  ledger_figure(l, Causes{}, "ledger.csv", csv);
  EXPECT_NE(csv.find("0,1,2,2\n"), std::string::npos) << csv;  // row a, column float: disagree, no cause recorded
  EXPECT_EQ(csv.find("0,1,0,"), std::string::npos) << csv;     // not drawn as the first claim's "agrees"
  EXPECT_NE(csv.find("0,0,1,2\n"), std::string::npos) << csv;  // paper: the one claim that differs
}

// A reports directory holding the two studies' results and the paper file beside it.
struct Reports {
  test::TempDir dir;
  std::string reports;
  explicit Reports(const std::vector<json>& studies) {
    reports = dir.file("reports");
    for (const auto& r : studies) {
      fs::create_directories(reports + "/" + r.at("name").get<std::string>());
      test::write_json(dir, "reports/" + r.at("name").get<std::string>() + "/results.json", r);
    }
    test::write_json(dir, "paper.json", paper_file());
  }
};

TEST(Ledger, TheIndexIsRefusedWhileADifferenceHasNoCause) {
  Reports r(two_studies("agrees"));
  try {
    write_report_index(r.reports);
    ADD_FAILURE() << "an unexplained difference was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("statement 'a' differs in configuration 'paper'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(r.reports + "/README.md"));
  // An "unexplained" entry is an answer too; then the index and its figure are written.
  test::write_json(r.dir, "causes.json",
                   {{"causes", {{{"statement", "a"}, {"configurations", {"paper"}}, {"unexplained", "not known"}, {"ruled_out", {"b"}}}}}});
  write_report_index(r.reports);
  const std::string readme = test::read_file(r.reports + "/README.md");
  EXPECT_EQ(readme.find("## The ledger"), readme.find("## "));  // the ledger opens the index
  EXPECT_LT(readme.find("## The ledger"), readme.find("## The studies"));
  EXPECT_NE(readme.find("unexplained: not known"), std::string::npos) << readme;
  EXPECT_TRUE(fs::exists(r.reports + "/ledger/ledger.png"));
}

TEST(Ledger, OverriddenRunsShowWhatIsMissingInsteadOfFailing) {
  auto studies = two_studies("agrees");
  for (auto& s : studies) s["overrides"] = {"grid.nx=203"};  // make quick's coarse grid: not the paper's
  Reports r(studies);
  write_report_index(r.reports);
  EXPECT_NE(test::read_file(r.reports + "/README.md").find("No cause recorded for: a (paper"), std::string::npos);
}

TEST(Ledger, ACauseNamingAnUnknownClaimFailsTheIndex) {
  Reports r(two_studies("agrees"));
  test::write_json(r.dir, "causes.json",
                   {{"causes", {{{"statement", "a"}, {"configurations", {"paper"}}, {"cause", "c"}, {"measured_by", {"zz"}}}}}});
  EXPECT_THROW(write_report_index(r.reports), InputError);
  EXPECT_FALSE(fs::exists(r.reports + "/README.md"));
}

}  // namespace
}  // namespace brittle
