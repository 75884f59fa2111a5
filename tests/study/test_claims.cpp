// Verdicts: each test of a claim agrees, differs, or reports a missing value, on operand values
// given directly (the quantities themselves are tested in test_quantities.cpp).
#include "core/errors.hpp"
#include "study/claims.hpp"

#include <gtest/gtest.h>

#include <map>

namespace brittle {
namespace {

using json = nlohmann::json;

// Parses one claim from `body` (a "values" list over run "r" quantity "lasting_branches" at
// the given times is added) and evaluates it with `values[i]` as the i-th operand's value.
Verdict judge(json body, const std::vector<std::optional<double>>& values, const std::vector<double>& times = {1, 2, 3}) {
  body["id"] = "c";
  body["statement"] = "s";
  if (!body.contains("values")) body["values"] = {{"run", "r"}, {"quantity", "crack_length"}, {"times", times}};
  const json section = {{"data", {{"paper", {1.0, 2.0, 3.0}}}}, {"claims", {body}}};
  const auto claims = parse_claims(section, "sec", "test");
  size_t next = 0;
  auto value_of = [&](const Operand&) { return values.at(next++); };
  auto name = [](const Operand& op, std::optional<double> v) {
    return OperandText{op.run, op.time ? std::to_string(*op.time) : "", v ? std::to_string(*v) : "n/a"};
  };
  return evaluate(claims.at(0), value_of, name);
}

TEST(Claims, ThresholdTests) {
  EXPECT_EQ(judge({{"test", "equals"}, {"value", 2}}, {2.0, 2.0, 2.0}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge({{"test", "equals"}, {"value", 2}}, {2.0, 3.0, 2.0}).outcome, Outcome::Differs);
  EXPECT_EQ(judge({{"test", "at_least"}, {"value", 0.9}}, {0.9, 1.0, 0.95}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge({{"test", "at_least"}, {"value", 0.9}}, {0.9, 0.89, 0.95}).outcome, Outcome::Differs);
  EXPECT_EQ(judge({{"test", "at_most"}, {"value", 0.9}}, {0.5, 0.9, 0.1}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge({{"test", "between"}, {"range", {1, 3}}}, {1.0, 2.0, 3.0}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge({{"test", "between"}, {"range", {1, 3}}}, {1.0, 2.0, 3.5}).outcome, Outcome::Differs);
}

TEST(Claims, TrendTests) {
  EXPECT_EQ(judge({{"test", "increasing"}}, {1.0, 2.0, 3.0}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge({{"test", "increasing"}}, {1.0, 2.0, 2.0}).outcome, Outcome::Differs);  // strictly
  EXPECT_EQ(judge({{"test", "decreasing"}}, {3.0, 2.0, 1.0}).outcome, Outcome::Agrees);
}

TEST(Claims, PairwiseLessThan) {
  json body = {{"test", "less_than"}, {"than", {{"run", "s"}, {"quantity", "crack_length"}, {"times", {1, 2, 3}}}}};
  // values: the three "r" operands, then the three "s" operands.
  EXPECT_EQ(judge(body, {1.0, 2.0, 3.0, 2.0, 3.0, 4.0}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge(body, {1.0, 2.0, 3.0, 2.0, 3.0, 3.0}).outcome, Outcome::Differs);
}

TEST(Claims, WithinFactorOfThePapersNumbers) {
  // paper: data.paper = 1, 2, 3 (the section above); a factor 10 allows 0.1 to 10 times each.
  json body = {{"test", "within_factor"}, {"factor", 10}, {"paper", "data.paper"}};
  EXPECT_EQ(judge(body, {0.11, 19.0, 3.0}).outcome, Outcome::Agrees);
  const Verdict far = judge(body, {0.05, 2.0, 3.0});
  EXPECT_EQ(far.outcome, Outcome::Differs);
  EXPECT_NE(far.numbers.find("ratios 0.05, 1, 1"), std::string::npos) << far.numbers;
}

TEST(Claims, RelativeSpread) {
  // (max - min) / mean: (1100 - 900) / 1000 = 0.2.
  json body = {{"test", "relative_spread_at_most"}, {"value", 0.2}};
  EXPECT_EQ(judge(body, {900.0, 1000.0, 1100.0}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge(body, {890.0, 1000.0, 1110.0}).outcome, Outcome::Differs);
}

TEST(Claims, MissingValueIsNotMeasured) {
  EXPECT_EQ(judge({{"test", "equals"}, {"value", 2}}, {2.0, std::nullopt, 2.0}).outcome, Outcome::NotMeasured);
}

TEST(Claims, VerdictLineCarriesTheNumbers) {
  const Verdict v = judge({{"test", "at_least"}, {"value", 0.9}}, {0.5, 1.0, 1.0});
  // One subject ("r"), its three times and three values, then the test.
  EXPECT_EQ(v.numbers,
            "r at 1.000000, 2.000000, 3.000000 = 0.500000, 1.000000, 1.000000; expected >= 0.9");
}

TEST(Claims, BadClaimsAreInputErrors) {
  EXPECT_THROW(judge({{"test", "between"}, {"range", {3, 1}}}, {}), InputError);
  EXPECT_THROW(judge({{"test", "increasing"}}, {}, {1}), InputError);  // a trend of one value
  EXPECT_THROW(judge({{"test", "within_factor"}, {"factor", 10}, {"paper", "data.nothing"}}, {}), InputError);
  EXPECT_THROW(judge({{"test", "equals"}, {"value", 1}, {"values", {{"run", "r"}, {"quantity", "no_such_quantity"}}}}, {}),
               InputError);
}

}  // namespace
}  // namespace brittle
