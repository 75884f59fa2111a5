// Verdicts: each test of a claim agrees, differs, or reports a missing value, on operand values
// given directly (the quantities themselves are tested in test_quantities.cpp); an exploratory
// claim never gets a verdict; the page shows at most three values of a claim.
#include "core/errors.hpp"
#include "study/claims.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

namespace brittle {
namespace {

using json = nlohmann::json;

// Parses one claim from `body` (a "values" list over run "r" quantity "lasting_branches" at
// the given times is added) and evaluates it with `values[i]` as the i-th operand's value.
Verdict judge(json body, const std::vector<std::optional<double>>& values, const std::vector<double>& times = {1, 2, 3}) {
  body["id"] = "c";
  body["statement"] = "s";
  if (!body.contains("fixed")) body["fixed"] = "before_runs";
  if (!body.contains("fixed_on")) body["fixed_on"] = "2026-12-13";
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
  EXPECT_NE(far.numbers.find("r / paper at 1.000000, 2.000000, 3.000000 = 0.05, 1, 1"), std::string::npos) << far.numbers;
}

TEST(Claims, RelativeSpread) {
  // (max - min) / mean: (1100 - 900) / 1000 = 0.2.
  json body = {{"test", "relative_spread_at_most"}, {"value", 0.2}};
  EXPECT_EQ(judge(body, {900.0, 1000.0, 1100.0}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge(body, {890.0, 1000.0, 1110.0}).outcome, Outcome::Differs);
}

TEST(Claims, ProbabilityShownAtAConfidence) {
  // 29 draws, 'below' 0.9: with k of them below, the one-sided 95 % Clopper-Pearson lower bound is
  // the p at which P(X >= k) = 0.05 (X binomial(29, p)); for k = 29 it is 0.05^(1/29) = 0.902.
  json body = {{"test", "probability_at_least"}, {"below", 0.9}, {"value", 0.1}, {"confidence", 0.95}};
  auto draws = [](int below) {
    std::vector<std::optional<double>> v;
    for (int k = 0; k < 29; ++k) v.push_back(k < below ? 0.5 : 1.0);
    return v;
  };
  std::vector<double> times(29, 1.0);
  // k = 0: nothing shown (the upper bound, 1 - 0.05^(1/29) = 0.098, is printed).
  const Verdict none = judge(body, draws(0), times);
  EXPECT_EQ(none.outcome, Outcome::Differs);
  EXPECT_NE(none.numbers.find("0 of 29 below 0.9; probability between 0 and 0.098"), std::string::npos) << none.numbers;
  // k = 7: lower bound 0.103 >= 0.1 (P(X >= 7 | p = 0.1) = 0.0216 < 0.05, so the bound lies above 0.1);
  // k = 6: P(X >= 6 | p = 0.1) = 0.0637 > 0.05, so the bound lies below 0.1.
  EXPECT_EQ(judge(body, draws(7), times).outcome, Outcome::Agrees);
  EXPECT_EQ(judge(body, draws(6), times).outcome, Outcome::Differs);
  // A value at the threshold is not below it.
  std::vector<std::optional<double>> at(29, 0.9);
  EXPECT_NE(judge(body, at, times).numbers.find("0 of 29"), std::string::npos);
  EXPECT_THROW(judge({{"test", "probability_at_least"}, {"below", 0.9}, {"value", 1.0}, {"confidence", 0.95}}, draws(0), times),
               InputError);
  EXPECT_THROW(judge({{"test", "at_least"}, {"value", 0.9}, {"confidence", 0.95}}, {1.0, 1.0, 1.0}), InputError);
}

TEST(Claims, MissingValueIsNotMeasured) {
  EXPECT_EQ(judge({{"test", "equals"}, {"value", 2}}, {2.0, std::nullopt, 2.0}).outcome, Outcome::NotMeasured);
}

TEST(Claims, VerdictLineCarriesTheNumbers) {
  const Verdict v = judge({{"test", "at_least"}, {"value", 0.9}}, {0.5, 1.0, 1.0});
  // One subject ("r"), its three times and three values; the test beside them.
  EXPECT_EQ(v.numbers, "r at 1.000000, 2.000000, 3.000000 = 0.500000, 1.000000, 1.000000");
  EXPECT_EQ(v.test, "each >= 0.9");
  EXPECT_TRUE(v.complete);
}

TEST(Claims, AtMostThreeValuesShownTheRestInTheCsv) {
  const std::vector<double> times = {1, 2, 3, 4, 5};
  // Five values: the smallest and the largest are shown; every value is in the CSV.
  const Verdict v = judge({{"test", "at_least"}, {"value", 0.9}}, {0.95, 0.5, 1.0, 0.7, 0.99}, times);
  EXPECT_FALSE(v.complete);
  EXPECT_EQ(v.numbers, "smallest: r at 2.000000 = 0.500000; largest: r at 3.000000 = 1.000000");
  EXPECT_EQ(test::shown_values(v.numbers), 2);
  EXPECT_EQ(std::count(v.csv.begin(), v.csv.end(), '\n'), 6) << v.csv;  // header + five operands
  EXPECT_NE(v.csv.find("values,r,crack_length,4,0.7,,"), std::string::npos) << v.csv;
  // A trend that breaks: the first step against it.
  const Verdict trend = judge({{"test", "increasing"}}, {1.0, 2.0, 3.0, 2.5, 4.0}, times);
  EXPECT_EQ(trend.outcome, Outcome::Differs);
  EXPECT_EQ(trend.numbers, "first step against the trend: r at 3.000000, 4.000000 = 3.000000, 2.500000");
  // Ratios to the paper (1, 2, 3 of the section in judge()): smallest and largest.
  const Verdict ratios = judge({{"test", "within_factor"}, {"factor", 10}, {"paper", "data.paper"}}, {0.5, 8.0, 3.0});
  EXPECT_EQ(ratios.numbers, "r / paper at 1.000000, 2.000000, 3.000000 = 0.5, 4, 1");
  EXPECT_LE(test::shown_values(ratios.numbers), 3);
  // Every summary keeps to three values, whatever the test.
  json pairs = {{"test", "less_than"}, {"than", {{"run", "s"}, {"quantity", "crack_length"}, {"times", times}}}};
  const Verdict lt = judge(pairs, {1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 3.0, 1.5, 4.0, 5.0}, times);
  EXPECT_EQ(lt.numbers, "closest pair: r at 3.000000 = 1.000000; s at 3.000000 = 1.500000 (5 of 5 pairs pass)");
  EXPECT_EQ(test::shown_values(judge({{"test", "relative_spread_at_most"}, {"value", 0.2}}, {1.0, 1.1, 0.9, 1.0, 1.05}, times).numbers), 3);
}

TEST(Claims, LessThanWithAFactorAMarginAndASizeIsStrict) {
  json body = {{"test", "less_than"}, {"than", {{"run", "s"}, {"quantity", "crack_length"}, {"times", {1, 2, 3}}}}};
  // A tie never passes a comparison.
  EXPECT_EQ(judge(body, {1.0, 2.0, 3.0, 1.0, 3.0, 4.0}).outcome, Outcome::Differs);
  body["factor"] = 2;  // than > 2 values
  EXPECT_EQ(judge(body, {1.0, 2.0, 3.0, 2.5, 4.5, 7.0}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge(body, {1.0, 2.0, 3.0, 2.5, 4.0, 7.0}).outcome, Outcome::Differs);  // 4 = 2 x 2 is a tie
  body["than_at_least"] = 3;  // and than >= 3
  EXPECT_EQ(judge(body, {1.0, 2.0, 3.0, 2.5, 4.5, 7.0}).outcome, Outcome::Differs);
  EXPECT_EQ(judge(body, {1.0, 2.0, 3.0, 3.0, 4.5, 7.0}).outcome, Outcome::Agrees);
  json margin = {{"test", "less_than"}, {"margin", 1}, {"than", {{"run", "s"}, {"quantity", "crack_length"}, {"times", {1, 2, 3}}}}};
  EXPECT_EQ(judge(margin, {1.0, 2.0, 3.0, 2.5, 3.5, 4.5}).outcome, Outcome::Agrees);
  EXPECT_EQ(judge(margin, {1.0, 2.0, 3.0, 2.5, 3.0, 4.5}).outcome, Outcome::Differs);  // 3 - 2 = 1 is a tie
  EXPECT_THROW(judge({{"test", "at_least"}, {"value", 1}, {"margin", 1}}, {}), InputError);  // only less_than
  EXPECT_THROW(judge({{"test", "less_than"}, {"factor", 1}, {"than", body["than"]}}, {}), InputError);
}

TEST(Claims, AnExploratoryClaimNeverGetsAVerdict) {
  // The same numbers that agree and that differ when the test was fixed before the runs.
  for (const auto& values : {std::vector<std::optional<double>>{1.0, 1.0, 1.0}, {0.1, 0.1, 0.1}, {1.0, std::nullopt, 1.0}}) {
    const Verdict v = judge({{"test", "at_least"}, {"value", 0.9}, {"fixed", "after_runs"}}, values);
    EXPECT_EQ(v.outcome, Outcome::Exploratory);
    EXPECT_FALSE(v.numbers.empty());  // its numbers are still shown
  }
  EXPECT_STREQ(outcome_name(Outcome::Exploratory), "exploratory");
  // Nor does its numbers line judge it: no count of passing pairs, no step against a trend.
  const std::vector<double> times = {1, 2, 3, 4};
  json pairs = {{"test", "less_than"}, {"fixed", "after_runs"}, {"than", {{"run", "s"}, {"quantity", "crack_length"}, {"times", times}}}};
  const Verdict lt = judge(pairs, {1.0, 1.0, 1.0, 1.0, 2.0, 0.5, 2.0, 2.0}, times);
  EXPECT_EQ(lt.numbers.find("pass"), std::string::npos) << lt.numbers;
  const Verdict trend = judge({{"test", "increasing"}, {"fixed", "after_runs"}}, {1.0, 3.0, 2.0, 4.0}, times);
  EXPECT_EQ(trend.numbers, "first: r at 1.000000 = 1.000000; last: r at 4.000000 = 4.000000");
}

TEST(Claims, WhenTheTestWasFixedIsRequiredAndChecked) {
  json body = {{"id", "c"}, {"statement", "s"}, {"values", {{"run", "r"}, {"quantity", "crack_length"}}},
               {"test", "at_least"}, {"value", 1}};
  auto parse = [](const json& claim) { return parse_claims({{"claims", {claim}}}, "sec", "test"); };
  EXPECT_THROW(parse(body), InputError);  // no "fixed"
  body["fixed"] = "before";
  body["fixed_on"] = "2026-12-13";
  try {
    parse(body);
    ADD_FAILURE() << "an unknown 'fixed' was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'before_runs'"), std::string::npos) << e.what();
  }
  body["fixed"] = "before_runs";
  body["fixed_on"] = "13.12.2026";
  EXPECT_THROW(parse(body), InputError);
  body["fixed_on"] = "2026-12-13";
  const Claim c = parse(body).at(0);
  EXPECT_EQ(c.fixed, Fixed::BeforeRuns);
  EXPECT_EQ(c.statement_id, "c");  // its own statement, in the paper's configuration
  EXPECT_EQ(c.configuration, "paper");
  body["configuration"] = "float";  // another configuration must name its statement
  EXPECT_THROW(parse(body), InputError);
  body["statement_id"] = "c";  // not itself
  EXPECT_THROW(parse(body), InputError);
}

TEST(Claims, StatementLinksAcrossThePaperFile) {
  auto claim = [](const std::string& id, json extra) {
    json c = {{"id", id}, {"statement", "s"}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-13"},
              {"values", {{"run", "r"}, {"quantity", "crack_length"}}}, {"test", "at_least"}, {"value", 1}};
    if (extra.is_object()) c.update(extra);
    return c;
  };
  json paper = {{"paper", "a paper"},
                {"one", {{"claims", {claim("a", {})}}}},
                {"two", {{"claims", {claim("a-float", {{"statement_id", "a"}, {"configuration", "float"}})}}}}};
  const auto all = parse_paper_claims(paper, "paper.json");
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].statement_id, "a");
  EXPECT_EQ(all[1].section, "two");
  json unknown = paper;
  unknown["two"]["claims"][0]["statement_id"] = "b";
  EXPECT_THROW(parse_paper_claims(unknown, "paper.json"), InputError);
  json chained = paper;  // a statement is a claim of the paper's configuration, not another configuration
  chained["two"]["claims"].push_back(claim("a-authors", {{"statement_id", "a-float"}, {"configuration", "authors_code"}}));
  EXPECT_THROW(parse_paper_claims(chained, "paper.json"), InputError);
  json twice = paper;  // ids are unique across sections
  twice["two"]["claims"].push_back(claim("a", {}));
  EXPECT_THROW(parse_paper_claims(twice, "paper.json"), InputError);
}

TEST(Claims, ClaimsFromAnotherStudyTakeItsRuns) {
  json body = {{"id", "c"}, {"statement", "s"}, {"fixed", "before_runs"}, {"fixed_on", "2026-12-13"},
               {"values", {{"run", "r"}, {"quantity", "crack_length"}}}, {"than", {{"run", "q"}, {"quantity", "crack_length"}}},
               {"test", "less_than"}};
  const Claim c = parse_claims({{"claims", {body}}}, "sec", "test").at(0);
  const Claim b = with_runs(c, {{"r", "r-authors"}, {"q", "q-authors"}}, "authors_code");
  EXPECT_EQ(claim_runs(b), (std::vector<std::string>{"r-authors", "q-authors"}));
  EXPECT_EQ(b.key(), "c@authors_code");
  EXPECT_EQ(b.statement_id, "c");
  EXPECT_EQ(c.key(), "c");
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
