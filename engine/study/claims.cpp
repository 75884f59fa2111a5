#include "study/claims.hpp"

#include "core/errors.hpp"
#include "study/json_fields.hpp"
#include "study/quantities.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace brittle {
namespace {

using json = nlohmann::json;

// One operand object expands to one operand per (run, time) or per function argument.
std::vector<Operand> expand(const json& object, const std::string& path, const std::string& where, const RunGroups& groups) {
  const JsonFields f(object, path, {"run", "runs", "quantity", "time", "times", "figure", "at", "at_values"}, where);
  std::vector<Operand> out;
  if (f.has("figure")) {
    if (f.has("run") || f.has("runs") || f.has("quantity"))
      f.fail("figure", "an operand is either a figure's function or a quantity on runs, not both");
    std::vector<double> at = f.has("at_values") ? f.numbers("at_values") : std::vector<double>{f.number("at")};
    for (double x : at) out.push_back({"", "", std::nullopt, f.text("figure"), x, path});
    return out;
  }
  if (f.has("run") == f.has("runs")) f.fail("run", "give exactly one of 'run' and 'runs'");
  if (f.has("time") && f.has("times")) f.fail("time", "give at most one of 'time' and 'times'");
  std::vector<std::string> runs;
  for (const auto& name : f.has("run") ? std::vector<std::string>{f.text("run")} : f.texts_or("runs")) {
    const auto g = f.has("runs") ? groups.find(name) : groups.end();
    if (g == groups.end()) runs.push_back(name);
    else runs.insert(runs.end(), g->second.begin(), g->second.end());
  }
  if (runs.empty()) f.fail("runs", "expected a non-empty list of run names");
  const std::string quantity = f.text("quantity");
  if (!find_quantity(quantity)) f.fail("quantity", "unknown quantity '" + quantity + "'; " + did_you_mean(quantity, quantity_names()));
  std::vector<std::optional<double>> times;
  if (f.has("times"))
    for (double t : f.numbers("times")) times.push_back(t);
  else
    times.push_back(f.number_if("time"));
  for (const auto& run : runs)
    for (const auto& t : times) out.push_back({run, quantity, t, "", 0, path});
  return out;
}

std::vector<Operand> operands(const JsonFields& f, const std::string& key, const std::string& where, const RunGroups& groups) {
  const json& v = f.at(key);
  if (v.is_object()) return expand(v, f.path(key), where, groups);
  if (!v.is_array()) f.fail(key, "expected an operand object or a list of them");
  std::vector<Operand> out;
  for (size_t i = 0; i < v.size(); ++i) {
    auto more = expand(v[i], element_path(f.path(key), i), where, groups);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

}  // namespace

std::vector<double> paper_numbers(const json& section, const std::string& dotted, const std::string& key) {
  const json* node = &section;
  std::stringstream parts(dotted);
  std::string part;
  while (std::getline(parts, part, '.')) {
    if (!node->is_object() || !node->contains(part))
      throw InputError(key, "the paper section has no '" + dotted + "'");
    node = &node->at(part);
  }
  if (node->is_number()) return {node->get<double>()};
  if (!node->is_array()) throw InputError(key, "'" + dotted + "' in the paper section is not a number or a list");
  std::vector<double> out;
  for (const auto& v : *node) {
    if (!v.is_number()) throw InputError(key, "'" + dotted + "' in the paper section has a non-number");
    out.push_back(v.get<double>());
  }
  return out;
}

std::vector<Claim> parse_claims(const json& section, const std::string& section_path, const std::string& where,
                                const RunGroups& groups) {
  std::vector<Claim> out;
  if (!section.contains("claims")) return out;
  const json& list = section.at("claims");
  if (!list.is_array()) throw InputError(section_path + ".claims", "expected a list in " + where);
  std::vector<std::string> ids;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = element_path(section_path + ".claims", i);
    const JsonFields f(list[i], path,
                       {"id", "statement", "interpretation", "source", "values", "test", "value", "range", "than",
                        "factor", "paper", "fixed", "fixed_on", "statement_id", "configuration"},
                       where);
    Claim c;
    c.path = path;
    c.id = f.text("id");
    if (std::find(ids.begin(), ids.end(), c.id) != ids.end()) f.fail("id", "duplicate claim id '" + c.id + "'");
    ids.push_back(c.id);
    c.statement = f.text("statement");
    c.interpretation = f.text_or("interpretation", "");
    c.source = f.text_or("source", "");
    // When the test was fixed, and which statement and configuration it judges (optional).
    c.fixed = f.text_or("fixed", "");
    if (!c.fixed.empty() && c.fixed != "before_runs" && c.fixed != "after_runs")
      f.fail("fixed", "expected \"before_runs\" or \"after_runs\"");
    c.fixed_on = f.text_or("fixed_on", "");
    c.statement_id = f.text_or("statement_id", "");
    c.configuration = f.text_or("configuration", "");
    c.values = operands(f, "values", where, groups);
    using T = ClaimTest;
    c.test = f.choice("test", claim_tests(), "test");
    if (c.test == T::Equals || c.test == T::AtLeast || c.test == T::AtMost || c.test == T::RelativeSpreadAtMost)
      c.value = f.number("value");
    if (c.test == T::Between) {
      const auto r = f.numbers("range");
      if (r.size() != 2 || !(r[0] <= r[1])) f.fail("range", "expected [lo, hi] with lo <= hi");
      c.range[0] = r[0];
      c.range[1] = r[1];
    }
    if (c.test == T::LessThan) {
      c.than = operands(f, "than", where, groups);
      if (c.than.size() != c.values.size())
        f.fail("than", "has " + std::to_string(c.than.size()) + " values for " + std::to_string(c.values.size()) + " in 'values'");
    }
    if (c.test == T::WithinFactor) {
      c.factor = f.number("factor");
      if (!(c.factor >= 1)) f.fail("factor", "must be at least 1");
      const json& p = f.at("paper");
      c.paper = p.is_string() ? paper_numbers(section, p.get<std::string>(), f.path("paper")) : f.numbers("paper");
      if (c.paper.size() != c.values.size())
        f.fail("paper", "has " + std::to_string(c.paper.size()) + " values for " + std::to_string(c.values.size()) + " in 'values'");
    }
    if ((c.test == T::Increasing || c.test == T::Decreasing) && c.values.size() < 2)
      f.fail("values", "a trend needs at least two values");
    out.push_back(std::move(c));
  }
  return out;
}

const NameTable<ClaimTest>& claim_tests() {
  using T = ClaimTest;
  static const NameTable<ClaimTest> table = {
      {T::Equals, "equals"},         {T::AtLeast, "at_least"},           {T::AtMost, "at_most"},
      {T::Between, "between"},       {T::Increasing, "increasing"},      {T::Decreasing, "decreasing"},
      {T::LessThan, "less_than"},    {T::WithinFactor, "within_factor"}, {T::RelativeSpreadAtMost, "relative_spread_at_most"}};
  return table;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Agrees: return "agrees";
    case Outcome::Differs: return "differs";
    case Outcome::NotMeasured: return "not measured";
  }
  return "?";
}

namespace {

std::string full(const OperandText& t) { return t.subject + (t.at.empty() ? "" : " at " + t.at) + " = " + t.value; }

// Runs of operands with the same subject become one "subject at t1, t2 = v1, v2".
std::string grouped(const std::vector<OperandText>& texts) {
  std::vector<std::string> parts;
  for (size_t k = 0; k < texts.size();) {
    size_t end = k + 1;
    while (end < texts.size() && texts[end].subject == texts[k].subject) ++end;
    std::vector<std::string> ats, values;
    for (size_t j = k; j < end; ++j) {
      if (!texts[j].at.empty()) ats.push_back(texts[j].at);
      values.push_back(texts[j].value);
    }
    parts.push_back(texts[k].subject + (ats.empty() ? "" : " at " + join(ats, ", ")) + " = " + join(values, ", "));
    k = end;
  }
  return join(parts, "; ");
}

}  // namespace

Verdict evaluate(const Claim& c, const OperandValue& value_of, const OperandName& describe, const ThresholdText& show_in) {
  const ThresholdText show = show_in ? show_in : ThresholdText(display_number);
  std::vector<double> v, than;
  std::vector<OperandText> shown, shown_than;
  bool missing = false;
  for (const auto& op : c.values) {
    const auto x = value_of(op);
    shown.push_back(describe(op, x));
    if (!x || !std::isfinite(*x)) missing = true;
    v.push_back(x.value_or(NAN));
  }
  for (const auto& op : c.than) {
    const auto x = value_of(op);
    shown_than.push_back(describe(op, x));
    if (!x || !std::isfinite(*x)) missing = true;
    than.push_back(x.value_or(NAN));
  }
  Verdict out;
  std::string test_text;
  bool holds = true;
  using T = ClaimTest;
  if (c.test == T::Equals) {
    test_text = "expected " + show(c.value);
    for (double x : v) holds = holds && close(x, c.value);
  } else if (c.test == T::AtLeast) {
    test_text = "expected >= " + show(c.value);
    for (double x : v) holds = holds && x >= c.value;
  } else if (c.test == T::AtMost) {
    test_text = "expected <= " + show(c.value);
    for (double x : v) holds = holds && x <= c.value;
  } else if (c.test == T::Between) {
    test_text = "expected in [" + show(c.range[0]) + ", " + show(c.range[1]) + "]";
    for (double x : v) holds = holds && x >= c.range[0] && x <= c.range[1];
  } else if (c.test == T::Increasing || c.test == T::Decreasing) {
    const bool up = c.test == T::Increasing;
    test_text = std::string("expected strictly ") + (up ? "increasing" : "decreasing") + " in this order";
    for (size_t k = 1; k < v.size(); ++k) holds = holds && (up ? v[k] > v[k - 1] : v[k] < v[k - 1]);
  } else if (c.test == T::LessThan) {
    for (size_t k = 0; k < v.size(); ++k) holds = holds && v[k] < than[k];
    if (v.size() == 1) {
      out.numbers = full(shown[0]) + ", " + full(shown_than[0]) + "; expected the first below the second";
    } else {
      out.numbers = grouped(shown) + "; " + grouped(shown_than) + "; expected each of the first below its partner in the second";
    }
  } else if (c.test == T::WithinFactor) {
    std::vector<std::string> paper, ratios;
    for (size_t k = 0; k < v.size(); ++k) {
      const double ratio = v[k] / c.paper[k];
      holds = holds && ratio >= 1 / c.factor && ratio <= c.factor;
      paper.push_back(show(c.paper[k]));
      ratios.push_back(display_number(ratio));
    }
    out.numbers = grouped(shown) + "; paper " + join(paper, ", ") + "; ratios " + join(ratios, ", ") +
                  ", expected each within a factor " + display_number(c.factor);
  } else if (c.test == T::RelativeSpreadAtMost) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    double mean = 0;
    for (double x : v) mean += x / double(v.size());
    const double spread = (*hi - *lo) / std::abs(mean);
    holds = spread <= c.value;
    test_text = "relative spread (max - min) / mean = " + display_number(spread) + ", expected <= " + display_number(c.value);
  }
  if (out.numbers.empty()) out.numbers = grouped(shown) + "; " + test_text;
  out.outcome = missing ? Outcome::NotMeasured : holds ? Outcome::Agrees : Outcome::Differs;
  return out;
}

}  // namespace brittle
