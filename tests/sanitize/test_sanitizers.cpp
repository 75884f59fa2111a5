// The sanitizer build's set-up. LeakSanitizer's suppressions (tests/sanitize/openmpi.supp) hide
// Open MPI's own never-freed allocations and nothing else: the file names only Open MPI's
// libraries, each rule with the report it silences, and in the sanitizer build a program that
// leaks on purpose (tests/sanitize/leak_probe.cpp) is still reported with the suppressions in
// force. `make test-sanitize-quick` names test suites that exist.
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace brittle;

const std::string kSuppressions = std::string(BRITTLE_SOURCE_DIR) + "/tests/sanitize/openmpi.supp";

// Open MPI's libraries (libmpi, its portability and run-time layers), its dynamically loaded
// components (mca_*.so) and the process-management library its run-time layer is built on and
// loads through its pmix component (libpmix, which brittle does not link): the only names a rule
// may give.
bool names_open_mpi(const std::string& pattern) {
  for (const char* library : {"libmpi.so", "libopen-pal.so", "libopen-rte.so", "libpmix.so"})
    if (pattern == library) return true;
  return pattern.rfind("mca_", 0) == 0 && pattern.find_first_of("*^$") == std::string::npos;
}

TEST(LeakSuppressions, NameOnlyOpenMpiLibrariesEachWithTheReportItSilences) {
  std::istringstream in(test::read_file(kSuppressions));
  std::string comment;  // the comment lines just above a rule
  int rules = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      comment.clear();
    } else if (line[0] == '#') {
      comment += line + "\n";
    } else {
      ++rules;
      ASSERT_EQ(line.rfind("leak:", 0), 0u) << "only leak: rules belong here: " << line;
      EXPECT_TRUE(names_open_mpi(line.substr(5))) << "names something other than an Open MPI library: " << line;
      EXPECT_NE(comment.find("leak of"), std::string::npos) << line << ": no comment quoting the report it silences";
    }
  }
  EXPECT_GE(rules, 1);
}

// The Makefile's SANITIZE_QUICK_SUITES: a name that is no suite (renamed, say) would drop its
// tests from `make test-sanitize-quick` without a word.
TEST(SanitizeQuick, EveryNamedSuiteExists) {
  const std::string makefile = test::read_file(std::string(BRITTLE_SOURCE_DIR) + "/Makefile");
  const auto at = makefile.find("\nSANITIZE_QUICK_SUITES :=");
  ASSERT_NE(at, std::string::npos);
  std::string list;  // the definition, its continuation lines joined
  for (auto begin = makefile.find('=', at) + 1;;) {
    const auto end = makefile.find('\n', begin);
    list += makefile.substr(begin, end - begin);
    if (list.empty() || list.back() != '\\') break;
    list.back() = ' ';
    begin = end + 1;
  }
  // Suites as ctest names them: TypedSuite/0, Instances/ParameterizedSuite.
  std::set<std::string> suites;
  const auto& unit = *::testing::UnitTest::GetInstance();
  for (int i = 0; i < unit.total_test_suite_count(); ++i) {
    std::string name = unit.GetTestSuite(i)->name();
    if (const auto slash = name.find('/'); slash != std::string::npos)
      name = std::isdigit(static_cast<unsigned char>(name[slash + 1])) ? name.substr(0, slash) : name.substr(slash + 1);
    suites.insert(name);
  }
  std::istringstream names(list);
  int count = 0;
  for (std::string name; names >> name; ++count) EXPECT_TRUE(suites.count(name)) << "no test suite " << name;
  EXPECT_GE(count, 10) << list;
}

// Registered only in the sanitizer build (BRITTLE_SANITIZE=ON, tests/CMakeLists.txt), the one
// build with LeakSanitizer and the leak probe.
#ifdef BRITTLE_LEAK_PROBE

// The lines of the report of each leak of `bytes` bytes ("Direct leak of N byte(s) ..." up to
// the blank line after its stack).
std::vector<std::string> reports_of(const std::string& output, int bytes) {
  std::vector<std::string> reports;
  const std::string head = "Direct leak of " + std::to_string(bytes) + " byte(s)";
  for (auto at = output.find(head); at != std::string::npos; at = output.find(head, at + 1))
    reports.push_back(output.substr(at, output.find("\n\n", at) - at));
  return reports;
}

int count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(LeakSuppressions, LeaksOutsideOpenMpiAreStillReported) {
  const char* options = std::getenv("LSAN_OPTIONS");
  ASSERT_TRUE(options && std::string(options).find("suppressions=" + kSuppressions) != std::string::npos)
      << "run through make test-sanitize, whose LSAN_OPTIONS name " << kSuppressions << "; got "
      << (options ? options : "none");
  // The ranks inherit the environment (a local launch); print_suppressions shows the rules used.
  const auto r = test::run_shell("LSAN_OPTIONS=\"$LSAN_OPTIONS:print_suppressions=1\" mpirun --allow-run-as-root "
                                 "--oversubscribe -np 2 " BRITTLE_LEAK_PROBE);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("leak probe: 2 ranks"), std::string::npos) << r.output;
  // Each rank reports both of its own leaks, with the function that made them.
  const auto own = reports_of(r.output, 4242), hdf5 = reports_of(r.output, 2424);
  EXPECT_EQ(own.size(), 2u) << r.output;
  EXPECT_EQ(hdf5.size(), 2u) << r.output;
  for (const auto& report : own) EXPECT_NE(report.find("leak_from_own_code"), std::string::npos) << report;
  for (const auto& report : hdf5) {
    EXPECT_NE(report.find("libhdf5"), std::string::npos) << report;
    EXPECT_NE(report.find("leak_through_hdf5"), std::string::npos) << report;
  }
  // ... and nothing else: Open MPI's own leaks are there and suppressed.
  EXPECT_EQ(count(r.output, "leak of "), 4) << r.output;
  EXPECT_EQ(count(r.output, "Suppressions used:"), 2) << r.output;
  EXPECT_NE(r.output.find("libmpi.so"), std::string::npos) << r.output;
}

#endif

}  // namespace
