#include "study/claims.hpp"

#include "core/errors.hpp"
#include "study/draw_statistics.hpp"
#include "study/json_fields.hpp"
#include "study/quantities.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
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

namespace {

bool valid_date(const std::string& d) {
  if (d.size() != 10 || d[4] != '-' || d[7] != '-') return false;
  for (size_t k : {0, 1, 2, 3, 5, 6, 8, 9})
    if (!std::isdigit(static_cast<unsigned char>(d[k]))) return false;
  const int month = std::stoi(d.substr(5, 2)), day = std::stoi(d.substr(8, 2));
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

}  // namespace

bool valid_configuration(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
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
                       {"id", "statement", "interpretation", "source", "fixed", "fixed_on", "statement_id", "configuration",
                        "values", "test", "value", "range", "than", "factor", "margin", "than_at_least", "paper",
                        "below", "confidence"},
                       where);
    Claim c;
    c.path = path;
    c.section = section_path;
    c.id = f.text("id");
    if (std::find(ids.begin(), ids.end(), c.id) != ids.end()) f.fail("id", "duplicate claim id '" + c.id + "'");
    ids.push_back(c.id);
    c.statement = f.text("statement");
    c.interpretation = f.text_or("interpretation", "");
    c.source = f.text_or("source", "");
    c.fixed = f.choice("fixed", fixed_names(), "'fixed' (when the test was written)");
    c.fixed_on = f.text("fixed_on");
    if (!valid_date(c.fixed_on)) f.fail("fixed_on", "expected a date YYYY-MM-DD, got '" + c.fixed_on + "'");
    c.statement_id = f.text_or("statement_id", "");
    if (c.statement_id == c.id) f.fail("statement_id", "names the claim itself; leave it out for the paper's configuration");
    c.configuration = f.text_or("configuration", "paper");
    if (!valid_configuration(c.configuration))
      f.fail("configuration", "'" + c.configuration + "' may use only lower-case letters, digits, '_' and '-'");
    if (c.statement_id.empty() && c.configuration != "paper")
      f.fail("configuration", "a claim in another configuration than the paper's names its statement ('statement_id')");
    if (c.statement_id.empty()) c.statement_id = c.id;
    c.values = operands(f, "values", where, groups);
    using T = ClaimTest;
    c.test = f.choice("test", claim_tests(), "test");
    if (c.test == T::Equals || c.test == T::AtLeast || c.test == T::AtMost || c.test == T::RelativeSpreadAtMost)
      c.value = f.number("value");
    if (c.test == T::ProbabilityAtLeast) {
      c.value = f.number("value");
      if (!(c.value > 0 && c.value < 1)) f.fail("value", "a probability strictly between 0 and 1");
      c.below = f.number("below");
      c.confidence = f.number("confidence");
      if (!(c.confidence > 0 && c.confidence < 1)) f.fail("confidence", "a confidence strictly between 0 and 1");
    } else {
      for (const char* key : {"below", "confidence"})
        if (f.has(key)) f.fail(key, "only a probability_at_least test takes this key");
    }
    if (c.test == T::Between) {
      const auto r = f.numbers("range");
      if (r.size() != 2 || !(r[0] <= r[1])) f.fail("range", "expected [lo, hi] with lo <= hi");
      c.range[0] = r[0];
      c.range[1] = r[1];
    }
    if (c.test != T::LessThan)
      for (const char* key : {"margin", "than_at_least"})
        if (f.has(key)) f.fail(key, "only a less_than test takes this key");
    if (c.test == T::LessThan) {
      c.than = operands(f, "than", where, groups);
      if (c.than.size() != c.values.size())
        f.fail("than", "has " + std::to_string(c.than.size()) + " values for " + std::to_string(c.values.size()) + " in 'values'");
      if (f.has("factor")) {
        c.factor = f.number("factor");
        if (!(c.factor > 1)) f.fail("factor", "must be above 1 (than > factor x values)");
      }
      if (f.has("margin")) {
        c.margin = f.number("margin");
        if (!(c.margin > 0)) f.fail("margin", "must be above 0 (than - values > margin)");
      }
      c.than_at_least = f.number_if("than_at_least");
    }
    if (c.test == T::WithinFactor) {
      c.factor = f.number("factor");
      if (!(c.factor >= 1)) f.fail("factor", "must be at least 1");
      const json& p = f.at("paper");
      c.paper = p.is_string() ? paper_numbers(section, p.get<std::string>(), f.path("paper")) : f.numbers("paper");
      if (c.paper.size() != c.values.size())
        f.fail("paper", "has " + std::to_string(c.paper.size()) + " values for " + std::to_string(c.values.size()) + " in 'values'");
    } else if (c.test != T::LessThan && f.has("factor")) {
      f.fail("factor", "only within_factor and less_than tests take this key");
    }
    if ((c.test == T::Increasing || c.test == T::Decreasing) && c.values.size() < 2)
      f.fail("values", "a trend needs at least two values");
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Claim> parse_paper_claims(const json& paper, const std::string& where) {
  std::vector<Claim> all;
  if (!paper.is_object()) throw InputError("", "expected an object of sections in " + where);
  for (auto it = paper.begin(); it != paper.end(); ++it) {
    if (!it->is_object() || !it->contains("claims")) continue;
    auto claims = parse_claims(*it, it.key(), where);
    all.insert(all.end(), claims.begin(), claims.end());
  }
  std::map<std::string, const Claim*> by_id;
  for (const auto& c : all) {
    const auto [at, fresh] = by_id.emplace(c.id, &c);
    if (!fresh) throw InputError(c.path + ".id", "claim id '" + c.id + "' is also " + at->second->path + " in " + where);
  }
  std::vector<std::string> ids;
  for (const auto& [id, c] : by_id) ids.push_back(id);
  for (const auto& c : all) {
    if (c.statement_id == c.id) continue;
    const auto it = by_id.find(c.statement_id);
    if (it == by_id.end())
      throw InputError(c.path + ".statement_id", "no claim '" + c.statement_id + "' in " + where + "; " + did_you_mean(c.statement_id, ids));
    if (it->second->statement_id != it->second->id)
      throw InputError(c.path + ".statement_id", "'" + c.statement_id + "' itself tests the statement of '" +
                                                     it->second->statement_id + "'; name that one, in " + where);
  }
  return all;
}

std::string Claim::key() const { return borrowed ? id + "@" + configuration : id; }

Claim with_runs(const Claim& claim, const std::map<std::string, std::string>& runs, const std::string& configuration) {
  Claim out = claim;
  for (auto* list : {&out.values, &out.than})
    for (auto& op : *list)
      if (!op.run.empty()) op.run = runs.at(op.run);
  out.configuration = configuration;
  out.borrowed = true;
  return out;
}

std::vector<std::string> claim_runs(const Claim& claim) {
  std::vector<std::string> out;
  for (const auto* list : {&claim.values, &claim.than})
    for (const auto& op : *list)
      if (!op.run.empty() && std::find(out.begin(), out.end(), op.run) == out.end()) out.push_back(op.run);
  return out;
}

const NameTable<Fixed>& fixed_names() {
  static const NameTable<Fixed> table = {{Fixed::BeforeRuns, "before_runs"}, {Fixed::AfterRuns, "after_runs"}};
  return table;
}

const NameTable<ClaimTest>& claim_tests() {
  using T = ClaimTest;
  static const NameTable<ClaimTest> table = {
      {T::Equals, "equals"},         {T::AtLeast, "at_least"},           {T::AtMost, "at_most"},
      {T::Between, "between"},       {T::Increasing, "increasing"},      {T::Decreasing, "decreasing"},
      {T::LessThan, "less_than"},    {T::WithinFactor, "within_factor"}, {T::RelativeSpreadAtMost, "relative_spread_at_most"},
      {T::ProbabilityAtLeast, "probability_at_least"}};
  return table;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Agrees: return "agrees";
    case Outcome::Differs: return "differs";
    case Outcome::NotMeasured: return "not measured";
    case Outcome::Exploratory: return "exploratory";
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

// Indices of the smallest and the largest finite value (0, 0 if there is none).
std::pair<size_t, size_t> extremes(const std::vector<double>& v) {
  size_t lo = v.size(), hi = v.size();
  for (size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k])) continue;
    if (lo == v.size() || v[k] < v[lo]) lo = k;
    if (hi == v.size() || v[k] > v[hi]) hi = k;
  }
  return lo == v.size() ? std::make_pair(size_t(0), size_t(0)) : std::make_pair(lo, hi);
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string csv_number(double x) {
  if (!std::isfinite(x)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

// Every operand the test read, one row each: the claim's CSV beside its page.
std::string claim_csv(const Claim& c, const std::vector<double>& v, const std::vector<double>& than) {
  std::string out = "role,run,quantity,at,value,paper,ratio\n";
  auto row = [&](const char* role, const Operand& op, double x, double paper) {
    const bool figure = !op.figure.empty();
    out += std::string(role) + "," + csv_cell(figure ? op.figure : op.run) + "," + csv_cell(figure ? "function" : op.quantity) + "," +
           (figure ? csv_number(op.at) : op.time ? csv_number(*op.time) : std::string()) + "," + csv_number(x) + "," +
           csv_number(paper) + "," + (std::isfinite(paper) && paper != 0 ? csv_number(x / paper) : std::string()) + "\n";
  };
  for (size_t k = 0; k < c.values.size(); ++k) row("values", c.values[k], v[k], c.paper.empty() ? NAN : c.paper[k]);
  for (size_t k = 0; k < c.than.size(); ++k) row("than", c.than[k], than[k], NAN);
  return out;
}

// The values one list of operands reads, and their texts for the verdict line.
struct ReadOperands {
  std::vector<double> values;  // NaN where an operand has no value
  std::vector<OperandText> texts;
  bool missing = false;        // some operand has no finite value
};

ReadOperands read_operands(const std::vector<Operand>& operands, const OperandValue& value_of, const OperandName& describe) {
  ReadOperands out;
  for (const auto& op : operands) {
    const auto x = value_of(op);
    out.texts.push_back(describe(op, x));
    if (!x || !std::isfinite(*x)) out.missing = true;
    out.values.push_back(x.value_or(NAN));
  }
  return out;
}

// A verdict line shows at most three values (`complete` says whether that is all): of more,
// the smallest and the largest.
std::string smallest_largest(const std::vector<double>& x, const std::vector<OperandText>& texts) {
  const auto [lo, hi] = extremes(x);
  return "smallest: " + full(texts[lo]) + "; largest: " + full(texts[hi]);
}

bool within_bound(const Claim& c, double x) {
  switch (c.test) {
    case ClaimTest::Equals: return close(x, c.value);
    case ClaimTest::AtLeast: return x >= c.value;
    case ClaimTest::AtMost: return x <= c.value;
    default: return x >= c.range[0] && x <= c.range[1];
  }
}

std::string bound_words(const Claim& c, const ThresholdText& show) {
  switch (c.test) {
    case ClaimTest::Equals: return "equals " + show(c.value);
    case ClaimTest::AtLeast: return ">= " + show(c.value);
    case ClaimTest::AtMost: return "<= " + show(c.value);
    default: return "in [" + show(c.range[0]) + ", " + show(c.range[1]) + "]";
  }
}

// equals, at_least, at_most, between: every value against the claim's bound. Each of these
// fills the verdict's test, numbers and completeness, and returns whether the claim holds.
bool bound_test(const Claim& c, const ReadOperands& values, const ThresholdText& show, Verdict& out) {
  bool holds = true;
  for (double x : values.values) holds = holds && within_bound(c, x);
  const size_t n = values.values.size();
  out.test = (n > 1 ? "each " : "") + bound_words(c, show);
  out.complete = n <= 3;
  out.numbers = out.complete ? grouped(values.texts) : smallest_largest(values.values, values.texts);
  return holds;
}

// increasing, decreasing: each value against the one before it.
bool trend_test(const Claim& c, const ReadOperands& values, Verdict& out) {
  const std::vector<double>& v = values.values;
  const std::vector<OperandText>& shown = values.texts;
  const bool up = c.test == ClaimTest::Increasing;
  out.test = std::string("strictly ") + (up ? "increasing" : "decreasing") + " in this order";
  bool holds = true;
  size_t against = 0;  // first step against the trend (0: none)
  for (size_t k = 1; k < v.size(); ++k) {
    const bool step = up ? v[k] > v[k - 1] : v[k] < v[k - 1];
    if (!step && against == 0) against = k;
    holds = holds && step;
  }
  out.complete = v.size() <= 3;
  // An exploratory claim's numbers say nothing of its test: the first and the last value.
  if (out.complete) out.numbers = grouped(shown);
  else if (against && !c.exploratory()) out.numbers = "first step against the trend: " + grouped({shown[against - 1], shown[against]});
  else out.numbers = "first: " + full(shown.front()) + "; last: " + full(shown.back());
  return holds;
}

bool pair_below(const Claim& c, double value, double than) {
  bool ok = value < than;
  if (c.factor > 1) ok = ok && than > c.factor * value;
  if (c.margin > 0) ok = ok && than - value > c.margin;
  if (c.than_at_least) ok = ok && than >= *c.than_at_least;
  return ok;
}

std::string less_than_words(const Claim& c, size_t n, const ThresholdText& show) {
  std::string out = std::string(n > 1 ? "each " : "") + "first below the second";
  if (c.factor > 1) out += ", the second above " + display_number(c.factor) + " x the first";
  if (c.margin > 0) out += ", by more than " + show(c.margin);
  if (c.than_at_least) out += ", the second >= " + show(*c.than_at_least);
  return out;
}

// less_than: each value below its partner in `than`; the numbers show the pair closest to failing.
bool less_than_test(const Claim& c, const ReadOperands& values, const ReadOperands& than, const ThresholdText& show,
                    Verdict& out) {
  const std::vector<double>& v = values.values;
  const std::vector<double>& t = than.values;
  const size_t n = v.size();
  std::vector<double> closeness(n);  // than / values (all positive) or than - values: smallest = closest to failing
  bool positive = true;
  for (size_t k = 0; k < n; ++k) positive = positive && v[k] > 0 && t[k] > 0;
  bool holds = true;
  int in_order = 0;
  for (size_t k = 0; k < n; ++k) {
    const bool ok = pair_below(c, v[k], t[k]);
    in_order += ok;
    holds = holds && ok;
    closeness[k] = positive ? t[k] / v[k] : t[k] - v[k];
  }
  out.test = less_than_words(c, n, show);
  out.complete = n == 1;
  if (out.complete) {
    out.numbers = full(values.texts[0]) + "; " + full(than.texts[0]);
  } else {
    const size_t k = extremes(closeness).first;
    out.numbers = "closest pair: " + full(values.texts[k]) + "; " + full(than.texts[k]);
    if (!c.exploratory()) out.numbers += " (" + std::to_string(in_order) + " of " + std::to_string(n) + " pairs pass)";
  }
  return holds;
}

// within_factor: each value over the paper's number, within [1/factor, factor].
bool within_factor_test(const Claim& c, const ReadOperands& values, Verdict& out) {
  const std::vector<OperandText>& shown = values.texts;
  const size_t n = values.values.size();
  std::vector<double> ratios(n);
  std::vector<OperandText> ratio_texts;
  bool holds = true;
  for (size_t k = 0; k < n; ++k) {
    ratios[k] = values.values[k] / c.paper[k];
    holds = holds && ratios[k] >= 1 / c.factor && ratios[k] <= c.factor;
    ratio_texts.push_back({shown[k].subject + " / paper", shown[k].at, std::isfinite(ratios[k]) ? display_number(ratios[k]) : "n/a"});
  }
  out.test = std::string(n > 1 ? "each " : "") + "ours / paper within [1/" + display_number(c.factor) + ", " +
             display_number(c.factor) + "]";
  out.complete = n == 1;
  if (n == 1) out.numbers = full(shown[0]) + "; ours / paper = " + ratio_texts[0].value;
  else if (n <= 3) out.numbers = grouped(ratio_texts);
  else out.numbers = smallest_largest(ratios, ratio_texts);
  return holds;
}

// relative_spread_at_most: (max - min) / |mean| of the values against the claim's value.
bool spread_test(const Claim& c, const ReadOperands& values, Verdict& out) {
  const std::vector<double>& v = values.values;
  const auto [lo, hi] = extremes(v);
  double mean = 0;
  for (double x : v) mean += x / double(v.size());
  const double spread = (v[hi] - v[lo]) / std::abs(mean);
  out.test = "relative spread (max - min) / mean <= " + display_number(c.value);
  out.complete = v.size() <= 2;
  out.numbers = (out.complete ? grouped(values.texts) : smallest_largest(v, values.texts)) +
                "; relative spread = " + display_number(spread);
  return spread <= c.value;
}

// probability_at_least: k of the n values below `below`, and the exact (Clopper-Pearson) one-sided
// bounds of the probability at the claim's confidence: the lower one against the claim's value.
bool probability_test(const Claim& c, const ReadOperands& values, const ThresholdText& show, Verdict& out) {
  const std::vector<double>& v = values.values;
  const int n = int(v.size());
  int k = 0;
  for (double x : v) k += x < c.below;
  const ProbabilityBounds b = clopper_pearson(k, n, c.confidence);
  const std::string level = display_number(100 * c.confidence) + " %";
  out.test = "probability of a value below " + show(c.below) + " at least " + display_number(c.value) + " at " + level +
             " confidence (one-sided Clopper-Pearson bound)";
  out.complete = false;
  out.numbers = std::to_string(k) + " of " + std::to_string(n) + " below " + show(c.below) + "; probability between " +
                display_number(b.lower) + " and " + display_number(b.upper) + " (each bound at " + level + ")";
  return b.lower >= c.value;
}

// Runs the claim's test on the values read; returns whether it holds.
bool run_test(const Claim& c, const ReadOperands& values, const ReadOperands& than, const ThresholdText& show, Verdict& out) {
  switch (c.test) {
    case ClaimTest::Equals:
    case ClaimTest::AtLeast:
    case ClaimTest::AtMost:
    case ClaimTest::Between: return bound_test(c, values, show, out);
    case ClaimTest::Increasing:
    case ClaimTest::Decreasing: return trend_test(c, values, out);
    case ClaimTest::LessThan: return less_than_test(c, values, than, show, out);
    case ClaimTest::WithinFactor: return within_factor_test(c, values, out);
    case ClaimTest::RelativeSpreadAtMost: return spread_test(c, values, out);
    case ClaimTest::ProbabilityAtLeast: return probability_test(c, values, show, out);
    default: return true;
  }
}

}  // namespace

Verdict evaluate(const Claim& c, const OperandValue& value_of, const OperandName& describe, const ThresholdText& show_in) {
  const ThresholdText show = show_in ? show_in : ThresholdText(display_number);
  const ReadOperands values = read_operands(c.values, value_of, describe);
  const ReadOperands than = read_operands(c.than, value_of, describe);
  Verdict out;
  out.csv = claim_csv(c, values.values, than.values);
  const bool holds = run_test(c, values, than, show, out);
  const bool missing = values.missing || than.missing;
  out.outcome = c.exploratory() ? Outcome::Exploratory : missing ? Outcome::NotMeasured : holds ? Outcome::Agrees : Outcome::Differs;
  return out;
}

}  // namespace brittle
