// The README's architecture figure is the include graph of engine/: every folder includes only
// itself and folders drawn below it, and folders drawn on one line include neither each other.
// (A figure that restates the code drifts; this reads every #include line and cannot.)
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Folder -> its line in the figure, counted from the bottom (core = 0). A figure line is
// "NAME | NAME ...   description": the names before the first run of two spaces.
std::map<std::string, int> figure_levels(const std::string& readme) {
  const auto section = readme.find("## Architecture");
  const auto open = readme.find("```\n", section);
  const auto close = readme.find("```", open + 4);
  std::vector<std::vector<std::string>> lines;
  std::istringstream block(readme.substr(open + 4, close - open - 4));
  for (std::string line; std::getline(block, line);) {
    std::istringstream names(line.substr(0, line.find("  ")));
    std::vector<std::string> level;
    for (std::string word; names >> word;)
      if (word != "|") level.push_back(word);
    lines.push_back(level);
  }
  std::map<std::string, int> out;
  for (size_t k = 0; k < lines.size(); ++k)
    for (const auto& name : lines[k]) out[name] = int(lines.size() - 1 - k);
  return out;
}

TEST(Readme, ArchitectureFigureMatchesTheIncludes) {
  const fs::path source(BRITTLE_SOURCE_DIR);
  const auto levels = figure_levels(brittle::test::read_file((source / "README.md").string()));
  ASSERT_GE(levels.size(), 2u) << "no architecture figure in README.md";
  const std::regex include_line(R"re(^\s*#\s*include\s*"([a-z_]+)/)re");
  std::set<std::string> folders;
  int includes = 0;
  for (const auto& dir : fs::directory_iterator(source / "engine")) {
    if (!dir.is_directory()) continue;
    const std::string folder = dir.path().filename().string();
    folders.insert(folder);
    ASSERT_TRUE(levels.count(folder)) << "engine/" << folder << " is not in the README's architecture figure";
    for (const auto& file : fs::directory_iterator(dir.path())) {
      std::istringstream text(brittle::test::read_file(file.path().string()));
      for (std::string line; std::getline(text, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, include_line)) continue;
        const std::string target = m[1];
        ++includes;
        if (target == folder) continue;
        ASSERT_TRUE(levels.count(target)) << file.path() << " includes " << target << "/, which the figure lacks";
        EXPECT_LT(levels.at(target), levels.at(folder))
            << file.path() << " includes " << target << "/, drawn " << (levels.at(target) == levels.at(folder) ? "beside" : "above")
            << " " << folder << "/ in the README's architecture figure: " << line;
      }
    }
  }
  for (const auto& [name, level] : levels) EXPECT_TRUE(folders.count(name)) << "the figure names " << name << ", not a folder of engine/";
  // Guards against a pattern that matches nothing (the engine has hundreds of these lines).
  EXPECT_GT(includes, 100);
}

}  // namespace
