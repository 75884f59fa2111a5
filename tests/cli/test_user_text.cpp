// Words a user reads are self-contained: no issue numbers, no names of the work's branches or
// sessions, no "earlier page", and no file outside the repository (the problem definition is
// docs/problem.md). Read from every page, document, reference file, study, the Makefile, the
// README, and the comments of the code, tests and benchmarks that cite sources.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;
const fs::path kSource(BRITTLE_SOURCE_DIR);

// Files under `dir` (relative to the source tree) whose names end in one of `endings`.
std::vector<fs::path> files_under(const std::string& dir, const std::vector<std::string>& endings) {
  std::vector<fs::path> out;
  if (!fs::exists(kSource / dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(kSource / dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    for (const auto& end : endings)
      if (name.size() >= end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0) out.push_back(e.path());
  }
  return out;
}

bool awaiting_regeneration(const fs::path& file) {
  const std::string rel = fs::relative(file, kSource).string();
  for (const auto& page : brittle::test::kPagesAwaitingRegeneration) {
    if (rel == "reports/" + page + ".md" || rel.rfind("reports/" + page + "/", 0) == 0) {
      const fs::path results = kSource / "reports" / page / "results.json";
      return fs::exists(results) && brittle::test::read_json(results.string()).value("format", 1) < 2;
    }
  }
  return false;
}

// The index's line of a study whose page awaits regeneration (the title is that page's).
bool links_a_page_awaiting_regeneration(const std::string& line) {
  for (const auto& page : brittle::test::kPagesAwaitingRegeneration)
    if (line.find("](" + page + ".md)") != std::string::npos && awaiting_regeneration(kSource / "reports" / (page + ".md")))
      return true;
  return false;
}

std::vector<fs::path> user_facing_files() {
  std::vector<fs::path> files = {kSource / "README.md", kSource / "Makefile", kSource / "studies" / "README.md",
                                 kSource / "bench" / "notes.md"};
  for (const auto& [dir, endings] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"docs", {".md"}},
           {"reference", {".json", ".md"}},
           {"reports", {".md", "results.json"}},
           {"studies", {".json"}},
           {"engine", {".hpp", ".cpp", ".in"}},
           {"tests", {".hpp", ".cpp"}},
           {"bench", {".py", ".cpp", ".lmp"}},
           {"scripts", {".py", ".sh", ".lua"}}}) {
    for (const auto& f : files_under(dir, endings))
      if (!awaiting_regeneration(f) && f.filename() != "test_user_text.cpp") files.push_back(f);
  }
  return files;
}

TEST(UserText, NoIssueNumbersBranchNamesOrFilesOutsideTheRepository) {
  // Issue numbers ("issue 19", "Issue #5"), the work's own names, words that point at nothing a
  // reader has, and files outside the repository. Pieces are split so this file does not match.
  const std::regex issue(std::string("issue") + " ?#?[0-9]+", std::regex::icase);
  const std::vector<std::string> phrases = {std::string("BENCHMARK") + ".md", std::string("../") + "shared",
                                            std::string("/work") + "/", std::string("the earlier") + " page",
                                            std::string("main's build") + " before", std::string("mpi") + "21",
                                            std::string("audit") + "20", std::string("conv") + "19"};
  const auto files = user_facing_files();
  ASSERT_GT(files.size(), 100u);  // the whole tree was read, not an empty directory
  for (const auto& file : files) {
    std::istringstream text(brittle::test::read_file(file.string()));
    const bool index = fs::relative(file, kSource) == fs::path("reports/README.md");
    int line_number = 0;
    for (std::string line; std::getline(text, line);) {
      ++line_number;
      if (index && links_a_page_awaiting_regeneration(line)) continue;  // its title comes from that page's results
      const std::string where = fs::relative(file, kSource).string() + ":" + std::to_string(line_number);
      std::smatch m;
      if (std::regex_search(line, m, issue)) ADD_FAILURE() << where << " names an issue: " << m.str();
      for (const auto& p : phrases)
        if (line.find(p) != std::string::npos) ADD_FAILURE() << where << " has \"" << p << "\"";
    }
  }
}

TEST(UserText, ThePreloadQuestionIsInSectionFourOne) {
  // The paper names the quasi-static preload in Sec. 4.1 (its Sec. 5 is the conclusions).
  for (const auto& file : {kSource / "studies" / "preload.json", kSource / "README.md"}) {
    const std::string text = brittle::test::read_file(file.string());
    EXPECT_EQ(text.find(std::string("Sec. ") + "5"), std::string::npos) << file;
  }
}

}  // namespace
