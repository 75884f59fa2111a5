// The committed report pages keep the page rules: the verdicts and the key figure on the first
// screen (30 lines), no paragraph over 150 words, at most three values in a verdict's numbers
// cell; an exploratory claim has no verdict on any page; reports/README.md is the ledger that the
// committed results give, with a cause or an "unexplained" entry for every difference.
#include "core/json_input.hpp"
#include "study/causes.hpp"
#include "study/ledger.hpp"
#include "study/report_page.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

namespace brittle {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const std::string kSource = BRITTLE_SOURCE_DIR;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<json> committed_results() {
  std::vector<json> out;
  for (const auto& entry : fs::directory_iterator(kSource + "/reports")) {
    const fs::path file = entry.path() / "results.json";
    if (entry.is_directory() && fs::exists(file)) out.push_back(test::read_json(file.string()));
  }
  return out;
}

// Pages the study runner wrote in the present format (the others are listed in
// test::kPagesAwaitingRegeneration until their studies run again).
std::vector<json> current_results() {
  std::vector<json> out;
  for (const auto& r : committed_results()) {
    if (r.value("format", 1) >= kResultsFormat) {
      out.push_back(r);
    } else {
      EXPECT_TRUE(test::kPagesAwaitingRegeneration.count(r.value("name", "")))
          << "reports/" << r.value("name", "") << " is out of date and not listed as awaiting regeneration";
    }
  }
  return out;
}

// Paragraphs of a Markdown page: runs of lines that are not headings, table rows, images, code
// or blank; a list item is a paragraph of its own.
std::vector<std::string> paragraphs(const std::string& page) {
  std::vector<std::string> out;
  std::string current;
  bool code = false;
  auto flush = [&] {
    if (!current.empty()) out.push_back(current);
    current.clear();
  };
  for (const auto& line : lines_of(page)) {
    if (line.rfind("```", 0) == 0) code = !code;
    const bool prose = !code && !line.empty() && line[0] != '#' && line[0] != '|' && line.rfind("![", 0) != 0 &&
                       line.rfind("```", 0) != 0;
    if (!prose || line.rfind("- ", 0) == 0) flush();
    if (prose) current += line + " ";
  }
  flush();
  return out;
}

int word_count(const std::string& text) {
  std::istringstream in(text);
  int n = 0;
  for (std::string w; in >> w;) ++n;
  return n;
}

std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (size_t k = 1; k < row.size(); ++k) {
    if (row[k] == '\\' && k + 1 < row.size() && row[k + 1] == '|') {
      cell += '|';
      ++k;
    } else if (row[k] == '|') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += row[k];
    }
  }
  return out;
}

TEST(ReportPages, ParagraphsCountWordsOfProseOnly) {
  // The helpers themselves: a table, a heading and an image are not paragraphs; list items are.
  const auto p = paragraphs("# T\n\none two\nthree\n\n| a | b |\n![x](y.png)\n- four five\n- six\n");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(word_count(p[0]), 3);
  EXPECT_EQ(test::shown_values("`r` x at 5 µs, 10 µs = 1, 2; `s` y = 3 ([all values](s/claims/c.csv))"), 3);
  EXPECT_EQ(test::shown_values("smallest: `r` x at 5 µs = 1e-15; largest: `r` x at 40 µs = 2e-13"), 2);
}

TEST(ReportPages, APivotTableHasARowPerLabelAndAColumnPerHeading) {
  // Two tiny runs (the test scene, 41 x 16, 10 steps): no crack, so 0 lasting branches and a
  // mirror-symmetry score of 1 (nothing damaged is asymmetric).
  test::TempDir dir;
  test::write_json(dir, "scene.json", test::small_scene());
  const json study = {{"name", "tiny"}, {"title", "a tiny study"},
                      {"runs", {{{"name", "a"}, {"scene", "scene.json"}}, {{"name", "b"}, {"scene", "scene.json"}}}},
                      {"tables", {{{"kind", "pivot"}, {"columns", {"left", "right"}}, {"quantities", {"lasting_branches", "mirror_symmetry"}},
                                   {"rows", {{{"label", "one"}, {"runs", {"a", ""}}}, {{"label", "two"}, {"runs", {"b", "a"}}}}}}}}};
  const auto r = test::run_brittle("study " + test::write_json(dir, "study.json", study) + " --out " + dir.file("runs") +
                                   " --reports " + dir.file("reports") + " --threads 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string page = test::read_file(dir.file("reports/tiny.md"));
  EXPECT_NE(page.find("*Each cell: lasting branches / mirror symmetry.*"), std::string::npos) << page;
  EXPECT_NE(page.find("| | left | right |"), std::string::npos) << page;
  EXPECT_NE(page.find("| one | 0 / 1 | not run |"), std::string::npos) << page;
  EXPECT_NE(page.find("| two | 0 / 1 | 0 / 1 |"), std::string::npos) << page;
  // A row with a run for every heading or none: a wrong length is refused before anything runs.
  json bad = study;
  bad["tables"][0]["rows"][0]["runs"] = {"a"};
  const auto refused = test::run_brittle("study " + test::write_json(dir, "bad.json", bad) + " --out " + dir.file("runs2") +
                                         " --reports " + dir.file("reports2"));
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("has 1 runs for 2 columns"), std::string::npos) << refused.output;
}

TEST(ReportPages, ASpreadTableGivesTheRangeOverARowsRuns) {
  // Two tiny runs (10 steps, no crack: 0 lasting branches in both) on 41 and 50 columns, so their
  // horizons differ (delta = 4.01 L / nx: 9.78 mm and 8.02 mm); a group names both.
  test::TempDir dir;
  test::write_json(dir, "a.json", test::small_scene(41, 16));
  test::write_json(dir, "b.json", test::small_scene(50, 16));
  const json study = {{"name", "tiny"}, {"title", "a tiny study"},
                      {"runs", {{{"name", "a"}, {"scene", "a.json"}}, {{"name", "b"}, {"scene", "b.json"}}}},
                      {"groups", {{"both", {"a", "b"}}}},
                      {"tables", {{{"kind", "spread"}, {"quantities", {"lasting_branches", "horizon"}},
                                   {"rows", {{{"label", "pair"}, {"runs", {"both"}}}, {{"label", "one"}, {"runs", {"a"}}}}}}}}};
  const auto r = test::run_brittle("study " + test::write_json(dir, "study.json", study) + " --out " + dir.file("runs") +
                                   " --reports " + dir.file("reports") + " --threads 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string page = test::read_file(dir.file("reports/tiny.md"));
  EXPECT_NE(page.find("| | runs | lasting branches | horizon delta"), std::string::npos) << page;
  const size_t pair = page.find("| pair | 2 | 0 | "), one = page.find("| one | 1 | 0 | ");
  ASSERT_NE(pair, std::string::npos) << page;
  ASSERT_NE(one, std::string::npos) << page;
  const std::string pair_row = page.substr(pair, page.find('\n', pair) - pair);
  const std::string one_row = page.substr(one, page.find('\n', one) - one);
  EXPECT_NE(pair_row.find(" .. "), std::string::npos) << "two horizons: a range, " << pair_row;
  EXPECT_EQ(one_row.find(" .. "), std::string::npos) << "one run: one value, " << one_row;
  // A row without runs is refused before anything runs.
  json bad = study;
  bad["tables"][0]["rows"][0]["runs"] = json::array();
  const auto refused = test::run_brittle("study " + test::write_json(dir, "bad.json", bad) + " --out " + dir.file("runs2") +
                                         " --reports " + dir.file("reports2"));
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("expected at least one run or group"), std::string::npos) << refused.output;
}

TEST(ReportPages, APageOfManyClaimsOpensWithARowPerStatement) {
  // 21 claims (one more than report_page.cpp's first-screen limit of 20) of two statements on one
  // tiny run (41 x 16, 10 steps: no crack, 0 lasting branches): at most 9 agrees, at most -1 differs.
  test::TempDir dir;
  test::write_json(dir, "scene.json", test::small_scene());
  json claims = json::array();
  for (int k = 0; k < 21; ++k)
    claims.push_back({{"id", "c" + std::to_string(k)}, {"statement", k % 2 ? "odd" : "even"}, {"fixed", "before_runs"},
                      {"fixed_on", "2026-12-22"}, {"values", {{"runs", {"a"}}, {"quantity", "lasting_branches"}}},
                      {"test", "at_most"}, {"value", k == 20 ? -1 : 9}});
  test::write_json(dir, "paper.json", {{"tiny", {{"claims", claims}}}});
  // The ledger wants an entry for the difference (study/causes.hpp; read beside paper.json).
  test::write_json(dir, "causes.json", {{"conventions", "a test's"},
                                        {"causes", {{{"statement", "c20"}, {"configurations", {"paper"}},
                                                     {"unexplained", "the test's own"}, {"ruled_out", json::array()}}}}});
  const json study = {{"name", "tiny"}, {"title", "many claims"}, {"paper", {{"file", "paper.json"}, {"section", "tiny"}}},
                      {"runs", {{{"name", "a"}, {"scene", "scene.json"}}}}};
  const auto r = test::run_brittle("study " + test::write_json(dir, "study.json", study) + " --out " + dir.file("runs") +
                                   " --reports " + dir.file("reports") + " --threads 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string page = test::read_file(dir.file("reports/tiny.md"));
  const auto lines = lines_of(page);
  const auto header = std::find(lines.begin(), lines.end(), "| the paper says | **agrees** | **differs** | not measured or exploratory |");
  ASSERT_NE(header, lines.end()) << page;
  ASSERT_LT(header + 3, lines.end());
  EXPECT_EQ(header[2].rfind("| even | `c0`, `c2`, ", 0), 0u) << header[2];
  EXPECT_NE(header[2].find("`c18` | `c20` | none |"), std::string::npos) << header[2];
  EXPECT_EQ(header[3].rfind("| odd | `c1`, `c3`, ", 0), 0u) << header[3];
  EXPECT_NE(header[3].find("`c19` | none | none |"), std::string::npos) << header[3];
  // Every claim's own row further down, after the key statement rows.
  EXPECT_NE(page.find("## Every claim\n\n| claim | the paper says | verdict | measured | test |"), std::string::npos) << page;
  EXPECT_NE(page.find("| c20 | even | **differs** |"), std::string::npos) << page;
}

TEST(ReportPages, TheFirstScreenHoldsTheVerdictsAndTheKeyFigure) {
  for (const auto& r : current_results()) {
    const std::string name = r.at("name");
    const auto lines = lines_of(test::read_file(kSource + "/reports/" + r.value("page", "")));
    size_t last_verdict = 0, first_image = 0;  // last_verdict: the latest of each verdict's first line
    for (const auto& v : r.at("verdicts")) {
      const std::string key = v.at("id");
      const std::string label = v.value("claim", key) + (key.find('@') == std::string::npos ? "" : " (" + v.value("configuration", "") + ")");
      for (size_t k = 0; k < lines.size(); ++k) {
        // A row of its own, or (a page of many claims, report_page.cpp) named in its statement's row.
        const bool row = lines[k].rfind("| " + label + " |", 0) == 0;
        const bool named = lines[k].rfind("| ", 0) == 0 && lines[k].find("`" + label + "`") != std::string::npos;
        if (row || named) {
          last_verdict = std::max(last_verdict, k + 1);
          break;
        }
      }
    }
    for (size_t k = 0; k < lines.size() && !first_image; ++k)
      if (lines[k].rfind("![", 0) == 0) first_image = k + 1;
    if (!r.at("verdicts").empty()) {
      EXPECT_GT(last_verdict, 0u) << name << ": no verdict row found";
      EXPECT_LE(last_verdict, 30u) << name << ": the last verdict is on line " << last_verdict;
    }
    if (!r.at("figures").empty()) {
      EXPECT_GT(first_image, 0u) << name;
      EXPECT_LE(first_image, 30u) << name << ": the key figure is on line " << first_image;
    }
  }
}

TEST(ReportPages, NoParagraphOverOneHundredFiftyWords) {
  std::set<std::string> pages = {"README.md", "performance.md"};
  for (const auto& r : current_results()) pages.insert(r.value("page", ""));
  for (const auto& page : pages)
    for (const auto& p : paragraphs(test::read_file(kSource + "/reports/" + page)))
      EXPECT_LE(word_count(p), 150) << "reports/" << page << ": " << p.substr(0, 120) << "...";
}

TEST(ReportPages, ANumbersCellHoldsAtMostThreeValues) {
  for (const auto& r : current_results()) {
    for (const auto& line : lines_of(test::read_file(kSource + "/reports/" + r.value("page", "")))) {
      if (line.rfind("| claim | the paper says | verdict | measured | test |", 0) == 0 || line.rfind("|---", 0) == 0) continue;
      for (const auto& v : r.at("verdicts")) {
        if (line.rfind("| " + v.value("claim", "") + " ", 0) != 0) continue;
        const auto cells = cells_of(line);
        if (cells.size() != 5) continue;  // not the verdict table
        EXPECT_LE(test::shown_values(cells[3]), 3) << r.at("name") << ": " << cells[3];
        if (v.contains("csv")) {
          EXPECT_TRUE(fs::exists(kSource + "/reports/" + v.value("csv", ""))) << v.value("csv", "");
        }
      }
    }
  }
}

TEST(ReportPages, AnExploratoryClaimNeverHasAVerdict) {
  const auto claims = parse_paper_claims(read_json_input(kSource + "/reference/paper.json", "paper"), "reference/paper.json");
  std::set<std::string> exploratory;
  for (const auto& c : claims)
    if (c.exploratory()) exploratory.insert(c.id);
  EXPECT_FALSE(exploratory.empty());
  int checked = 0;
  for (const auto& r : current_results())
    for (const auto& v : r.at("verdicts")) {
      const bool after = exploratory.count(v.value("claim", ""));
      EXPECT_EQ(v.value("fixed", ""), after ? "after_runs" : "before_runs") << v.at("id");
      if (after) {
        EXPECT_EQ(v.value("verdict", ""), "exploratory") << v.at("id") << " on " << r.at("page");
        ++checked;
      }
    }
  EXPECT_GT(checked, 0) << "no exploratory claim on a current page";
}

TEST(ReportPages, TheIndexIsTheLedgerOfTheCommittedResults) {
  const auto results = committed_results();
  const auto claims = parse_paper_claims(read_json_input(kSource + "/reference/paper.json", "paper"), "reference/paper.json");
  const Causes causes = load_causes(kSource + "/reference/causes.json", claims);
  const Ledger ledger = build_ledger(ledger_evaluations(results, claims), causes);
  std::string missing;
  for (const auto& m : ledger.missing_causes) missing += "\n  " + m;
  EXPECT_TRUE(ledger.missing_causes.empty()) << "differences without a cause or an unexplained entry:" << missing;
  // Regenerable without any run: the index is a function of the results, the paper and the causes.
  const std::string readme = test::read_file(kSource + "/reports/README.md");
  EXPECT_EQ(readme, report_index_markdown(results, ledger_markdown(ledger, causes, "ledger/ledger.png")));
  const auto lines = lines_of(readme);
  ASSERT_GT(lines.size(), 10u);
  size_t counts = 0;
  for (size_t k = 0; k < lines.size() && k < 10; ++k)
    if (lines[k].find(" statements of the paper: ") != std::string::npos) counts = k + 1;
  EXPECT_GT(counts, 0u) << "the counts are not in the index's first lines";
  EXPECT_TRUE(fs::exists(kSource + "/reports/ledger/ledger.png"));
}

}  // namespace
}  // namespace brittle
