// The causes file: every entry names a statement of the paper file and claims that exist, once
// per statement and configuration; the committed reference/causes.json passes these checks.
#include "core/errors.hpp"
#include "core/json_input.hpp"
#include "study/causes.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace brittle {
namespace {

using json = nlohmann::json;

// Two statements of a paper file, "a" and "b", and "a-float" testing "a" in float.
std::vector<Claim> paper() {
  auto claim = [](const std::string& id, json extra) {
    json c = {{"id", id}, {"statement", "s"}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-13"},
              {"values", {{"run", "r"}, {"quantity", "crack_length"}}}, {"test", "at_least"}, {"value", 1}};
    if (extra.is_object()) c.update(extra);
    return c;
  };
  return parse_paper_claims({{"one", {{"claims", {claim("a", nullptr), claim("b", nullptr),
                                                  claim("a-float", {{"statement_id", "a"}, {"configuration", "float"}})}}}}},
                            "paper.json");
}

std::string load_error(const json& causes) {
  test::TempDir dir;
  try {
    load_causes(test::write_json(dir, "causes.json", causes), paper());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

json entry(json extra) {
  json e = {{"statement", "a"}, {"configurations", {"paper"}}, {"cause", "why"}, {"measured_by", {"a-float"}}};
  for (auto it = extra.begin(); it != extra.end(); ++it) {
    if (it->is_null()) e.erase(it.key());
    else e[it.key()] = *it;
  }
  return e;
}

TEST(Causes, AnEntryIsFoundByStatementConfigurationAndGrid) {
  test::TempDir dir;
  const Causes c = load_causes(test::write_json(dir, "causes.json",
                                                {{"causes", {entry({{"configurations", {"paper", "float"}}}),
                                                             entry({{"statement", "b"}, {"grid", "203 x 82"}})}}}),
                               paper());
  ASSERT_EQ(c.entries.size(), 2u);
  EXPECT_NE(c.find("a", "float", "404 x 162"), nullptr);  // no grid: any grid
  EXPECT_EQ(c.find("a", "authors_code", "404 x 162"), nullptr);
  EXPECT_NE(c.find("b", "paper", "203 x 82"), nullptr);
  EXPECT_EQ(c.find("b", "paper", "404 x 162"), nullptr);
  EXPECT_NE(c.find("b", "paper", kGridNotRecorded), nullptr);  // a results file without grids matches any
  // A missing file has no entries (every difference is then reported as uncaused).
  EXPECT_TRUE(load_causes(dir.file("none.json"), paper()).entries.empty());
}

TEST(Causes, EveryClaimNamedMustExist) {
  EXPECT_EQ(load_error({{"causes", {entry(nullptr)}}}), "");
  EXPECT_NE(load_error({{"causes", {entry({{"measured_by", {"a-flaot"}}})}}}).find("no claim 'a-flaot'"), std::string::npos);
  EXPECT_NE(load_error({{"causes", {entry({{"statement", "c"}})}}}).find("no claim 'c'"), std::string::npos);
  // The row of the ledger is the statement's own claim, not another configuration's.
  EXPECT_NE(load_error({{"causes", {entry({{"statement", "a-float"}})}}}).find("name that one"), std::string::npos);
  // ID@CONFIGURATION names a claim evaluated on another study's runs: its id must exist.
  EXPECT_EQ(load_error({{"causes", {entry({{"measured_by", {"b@authors_code"}}})}}}), "");
  EXPECT_NE(load_error({{"causes", {entry({{"measured_by", {"x@authors_code"}}})}}}).find("no claim 'x'"), std::string::npos);
}

TEST(Causes, ACauseOrAnUnexplainedEntryNotBoth) {
  EXPECT_NE(load_error({{"causes", {entry({{"unexplained", "no idea"}})}}}).find("exactly one"), std::string::npos);
  EXPECT_NE(load_error({{"causes", {entry({{"measured_by", json::array()}})}}}).find("at least one claim"), std::string::npos);
  const json unexplained = entry({{"cause", nullptr}, {"measured_by", nullptr}, {"unexplained", "what is known"}, {"ruled_out", {"b"}}});
  EXPECT_EQ(load_error({{"causes", {unexplained}}}), "");
  EXPECT_NE(load_error({{"causes", {entry(nullptr), entry(nullptr)}}}).find("has an entry before"), std::string::npos);
  EXPECT_NE(load_error({{"causes", {entry({{"configurations", {"Float"}}})}}}).find("lower-case"), std::string::npos);
}

TEST(Causes, TheCommittedFileNamesOnlyClaimsOfThePaperFile) {
  const std::string reference = std::string(BRITTLE_SOURCE_DIR) + "/reference/";
  const auto claims = parse_paper_claims(read_json_input(reference + "paper.json", "paper"), reference + "paper.json");
  const Causes c = load_causes(reference + "causes.json", claims);  // throws on any unknown claim
  EXPECT_FALSE(c.entries.empty());
  for (const auto& e : c.entries) EXPECT_FALSE(e.text.empty()) << e.path;
}

}  // namespace
}  // namespace brittle
