// `brittle study FILE --list` prints a study's runs as loaded. The listings committed in
// tests/study/expanded-runs/ were written from the study files as they stood when every run was
// written out in full: whatever form a study file takes now (sweeps, a study-level set, groups),
// it must give the same runs in the same order (names, scenes, labels, overrides, references)
// with the same resolved scenes (scene_sha256: what `brittle study` compares to skip a run that
// is up to date), and its tables, figures and claims must name the same runs in the same order
// (a group they name stands for its runs).
// A change meant to change a study's runs rewrites the listings (and the diff shows what moved):
//   BRITTLE_WRITE_EXPANDED_RUNS=1 build/tests/brittle_tests --gtest_filter='*StudyListing*'
#include "study/study_file.hpp"
#include "study/study_listing.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace brittle {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += " " + n;
  return out;
}

// Every place a study names runs, in order: the part of a study the listing leaves out.
std::string run_lists(const Study& s) {
  std::ostringstream out;
  out << "\n";
  for (size_t i = 0; i < s.tables.size(); ++i) {
    const StudyTable& t = s.tables[i];
    out << "table " << i << " runs:" << joined(t.runs) << "\n";
    if (!t.baseline.empty()) out << "table " << i << " baseline: " << t.baseline << "\n";
    for (const auto& c : t.columns)
      if (!c.run.empty()) out << "table " << i << " column '" << c.label << "': " << c.run << "\n";
  }
  for (const auto& f : s.figures) {
    if (!f.runs.empty()) out << "figure " << f.name << " runs:" << joined(f.runs) << "\n";
    for (size_t k = 0; k < f.panels.size(); ++k) {
      const MapPanelSpec& p = f.panels[k];
      out << "figure " << f.name << " panel " << k << ": "
          << (p.pick.empty() ? p.run : p.pick + " " + p.by + " among" + joined(p.among)) << "\n";
    }
  }
  for (const auto& c : s.claims)
    for (const auto* list : {&c.values, &c.than}) {
      std::vector<std::string> runs;
      for (const auto& op : *list)
        if (!op.run.empty()) runs.push_back(op.run);
      if (!runs.empty()) out << "claim " << c.id << (list == &c.values ? " values:" : " than:") << joined(runs) << "\n";
    }
  return out.str();
}

// "" if the two texts are equal, else the first line where they part, with its neighbours.
std::string first_difference(const std::string& got, const std::string& want) {
  auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  const auto a = lines(got), b = lines(want);
  size_t k = 0;
  while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
  if (k == a.size() && k == b.size()) return got == want ? "" : "a final newline differs";
  std::ostringstream out;
  out << "line " << k + 1 << ":\n";
  for (size_t j = k < 3 ? 0 : k - 3; j < k + 3; ++j)
    out << "  now:       " << (j < a.size() ? a[j] : "(end)") << "\n  committed: " << (j < b.size() ? b[j] : "(end)") << "\n";
  return out.str();
}

class StudyListing : public ::testing::TestWithParam<std::string> {};

TEST_P(StudyListing, ExpandsToTheCommittedRuns) {
  const std::string name = GetParam();
  const std::string source(BRITTLE_SOURCE_DIR);
  const Study study = load_study(source + "/studies/" + name + ".json", {});
  // The groups (listed last) are new with sweeps; what they stand for is in the run lists.
  std::string listing = study_listing(study);
  listing = listing.substr(0, listing.find("\ngroup ")) + run_lists(study);
  const std::string committed = source + "/tests/study/expanded-runs/" + name + ".txt";
  if (std::getenv("BRITTLE_WRITE_EXPANDED_RUNS")) std::ofstream(committed, std::ios::binary) << listing;
  ASSERT_TRUE(fs::exists(committed)) << committed << " is missing: a new study writes it with BRITTLE_WRITE_EXPANDED_RUNS=1";
  EXPECT_EQ(first_difference(listing, test::read_file(committed)), "")
      << "studies/" << name << ".json no longer expands to " << committed;
}

// Every study file in studies/, so a new study gets its listing test without being listed here.
std::vector<std::string> study_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(std::string(BRITTLE_SOURCE_DIR) + "/studies"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Studies, StudyListing, ::testing::ValuesIn(study_names()), [](const auto& info) {
  std::string name = info.param;  // test names take no '-'
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
});

TEST(StudyListings, ListPrintsTheListingAndWritesNothing) {
  test::TempDir dir;
  const std::string study = std::string(BRITTLE_SOURCE_DIR) + "/studies/table1.json";
  const auto r = test::run_brittle("study " + study + " --list --set grid.nx=43 --out " + dir.file("runs") + " --reports " +
                                   dir.file("reports"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, study_listing(load_study(study, {{"grid.nx", "43"}})));
  EXPECT_NE(r.output.find("--set grid.nx=43 (every run)"), std::string::npos) << r.output;
  EXPECT_TRUE(test::list_files(dir.path()).empty());
}

TEST(StudyListings, EveryListingHasItsStudy) {
  // A listing left behind by a study that was removed or renamed.
  std::vector<std::string> listings;
  for (const auto& e : fs::directory_iterator(std::string(BRITTLE_SOURCE_DIR) + "/tests/study/expanded-runs"))
    listings.push_back(e.path().stem().string());
  std::sort(listings.begin(), listings.end());
  EXPECT_EQ(listings, study_names());
}

}  // namespace
}  // namespace brittle
