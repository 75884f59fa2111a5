// Every study in studies/ runs end to end on a tiny grid (examples as tests, MFEM's idea):
// the same `brittle study` code path as `make reproduce`, with every run shrunk to 41 x 16
// nodes (delta ~ 10 mm: the physics is meaningless, the plumbing is not). Each study must
// produce its page, its figures and a verdict for every claim. The audit study (70 runs,
// float128 and double-double among them, in software) shrinks to 16 x 10 nodes, so that it too
// takes seconds.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace brittle {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

std::string read(const fs::path& p) { return test::read_file(p.string()); }

class StudyExample : public ::testing::TestWithParam<std::string> {};

TEST_P(StudyExample, RunsEndToEndOnATinyGrid) {
  const std::string name = GetParam();
  test::TempDir dir;
  const std::string study = std::string(BRITTLE_SOURCE_DIR) + "/studies/" + name + ".json";
  // The audit (70 runs, float128 among them) and the round-off and digits studies (24 and 174
  // stochastic-rounding runs) on the smallest grid a family fits in (2 floor(4.01) + 2 = 10 nodes).
  const bool heavy = name == "audit" || name == "roundoff" || name == "digits";
  const std::string nx = heavy ? "16" : "41", ny = heavy ? "10" : "16";
  const auto r = test::run_brittle("study " + study + " --set grid.nx=" + nx + " --set grid.ny=" + ny +
                                   " --threads 1 --quiet --out " + dir.file("runs") + " --reports " + dir.file("reports"));
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path reports(dir.file("reports"));
  const std::string page = read(reports / (name + ".md"));
  // Answer first (the developers' guide): the verdicts, the key figure and the headline table
  // lead; the paper's words, the figures, the other tables, the runs and provenance close the page.
  const json study_json = test::read_json(study);
  const size_t tables = study_json.contains("tables") ? study_json["tables"].size() : 0;
  const size_t paragraphs = study_json.contains("discussion") ? study_json["discussion"].size() : 0;
  // A study with a paper section but no claims in it (the round-off study reads only the paper's numbers) judges none.
  const json paper_file = test::read_json(std::string(BRITTLE_SOURCE_DIR) + "/reference/paper.json");
  const std::string own_section = study_json.contains("paper") ? study_json["paper"]["section"].get<std::string>() : name;
  const bool judged = study_json.contains("paper") && paper_file.contains(own_section) &&
                      !paper_file.at(own_section).at("claims").empty();
  std::vector<std::string> sections{judged ? "| claim | the paper says | verdict | measured | test |"
                                           : "No claim of the paper is judged on this page."};
  if (tables > 0) sections.push_back("## Findings");
  if (paragraphs > 1) sections.push_back("## What the runs show");
  for (const char* s : {"## What the paper reports", "## Our figures"}) sections.push_back(s);
  if (tables > 1) sections.push_back("## Our numbers");
  for (const char* s : {"## Runs", "## Provenance"}) sections.push_back(s);
  std::size_t previous = 0;
  for (const std::string& section : sections) {
    const std::size_t at = page.find(section);
    EXPECT_NE(at, std::string::npos) << section << " missing from " << name << ".md";
    if (at == std::string::npos) continue;
    EXPECT_GT(at, previous) << section << " out of order in " << name << ".md";
    previous = at;
  }
  EXPECT_NE(page.find("`grid.nx=" + nx + "` `grid.ny=" + ny + "`"), std::string::npos)
      << "the page must say the grid was overridden";

  const json results = test::read_json((reports / name / "results.json").string());
  const json study_file = test::read_json(study);
  ASSERT_EQ(results["figures"].size(), study_file["figures"].size());
  for (const auto& figure : results["figures"]) {
    const std::string png = read(reports / figure.get<std::string>());
    ASSERT_GT(png.size(), 8u) << figure;
    EXPECT_EQ(png.substr(1, 3), "PNG") << figure;
  }
  // One verdict per claim of the study's section of the paper file.
  const json paper = test::read_json(std::string(BRITTLE_SOURCE_DIR) + "/reference/paper.json");
  // (A study of a question the paper leaves open, such as the preload, has no section and no claims.)
  // The section is the study's own "paper.section" (conventions: code_conventions), else its name.
  const std::string section = study_file.contains("paper") ? study_file["paper"]["section"].get<std::string>() : name;
  const std::size_t claims = paper.contains(section) ? paper.at(section).at("claims").size() : 0;
  std::size_t own = 0;  // the others are claims of other sections on this study's runs (claims_from)
  for (const auto& v : results["verdicts"]) own += v.at("id").get<std::string>().find('@') == std::string::npos;
  EXPECT_EQ(own, claims);
  EXPECT_NE(read(reports / "README.md").find("(" + name + ".md)"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Studies, StudyExample,
                         ::testing::Values("table1", "fig4", "fig6", "fig7", "fig9", "fig10", "fig11", "audit", "sensitivity", "preload",
                                           "conventions", "conventions-paper-grids", "convergence", "puzzle", "statements", "symmetry-sources",
                                           "load-sweep", "m-convergence", "roundoff", "digits"),
                         [](const auto& info) {
                           std::string name = info.param;  // test names take no '-'
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(StudyExamples, EveryStudyFileIsCovered) {
  // A study added to studies/ without being added above would go untested.
  std::set<std::string> found;
  for (const auto& e : fs::directory_iterator(std::string(BRITTLE_SOURCE_DIR) + "/studies"))
    if (e.path().extension() == ".json") found.insert(e.path().stem().string());
  EXPECT_EQ(found, (std::set<std::string>{"table1", "fig4", "fig6", "fig7", "fig9", "fig10", "fig11", "audit", "sensitivity", "preload",
                                                    "conventions", "conventions-paper-grids", "convergence", "puzzle", "statements", "symmetry-sources",
                                                    "load-sweep", "m-convergence", "roundoff", "digits"}));
}

}  // namespace
}  // namespace brittle
