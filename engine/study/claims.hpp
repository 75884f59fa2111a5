#pragma once
// The paper's claims as checkable statements (reference/paper.json), and their verdicts on a
// study's runs. A claim names what it measures (operands: a quantity on a run, optionally at a
// time, or the value of a figure's function) and one test; the verdict is "agrees" if the test
// holds, "differs" if it does not, "not measured" if a value is missing, always with the numbers.
// A claim whose test was written after its runs had been seen is exploratory: its numbers are
// shown, it gets no verdict.
//
//   {"id": "4a-branches", "statement": "Fig. 4a: one branching, two lasting branches",
//    "interpretation": "how the words became the test", "source": "Sec. 3.1",
//    "fixed": "before_runs", "fixed_on": "2026-12-13",
//    "values": {"run": "fig4a", "quantity": "lasting_branches"}, "test": "equals", "value": 2}
//
// "fixed": before_runs | after_runs (exploratory), "fixed_on": the date the test was written.
// A claim that tests another claim's statement in another configuration names it:
// "statement_id": "<id>", "configuration": "float" | "authors_code" | "<mechanism name>"
// (default "paper"); the ledger puts both in that statement's row.
//
// Tests: equals | at_least | at_most (with "value"), between (with "range": [lo, hi]),
// increasing | decreasing (over the values, in order), less_than (values[i] < than[i]; optional
// "factor" f > 1: than[i] > f values[i], "margin" m > 0: than[i] - values[i] > m,
// "than_at_least" s: than[i] >= s; every part strict, so a tie never passes),
// within_factor (values[i] / paper[i] within [1/factor, factor]; "paper": a list or a path
// into the section such as "data.divergence.symmetric"), relative_spread_at_most
// ((max - min) / |mean| <= "value"), probability_at_least (the values are independent draws, such
// as stochastic rounding's runs of one scene; with k of the n values below "below", the one-sided
// Clopper-Pearson lower bound of the probability of a value below it, at "confidence", is at
// least "value": the statement is shown at that confidence, and a test that cannot show it
// differs). Values are SI, as the quantities measure them.
// Operands: {"run" | "runs", "quantity", "time" | "times"} expand to one value per run and
// time (a group's name in "runs" stands for its runs); {"figure": NAME, "at": x | "at_values":
// [...]} evaluate a function figure.
#include "core/name_table.hpp"
#include "study/run_outputs.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace brittle {

struct Operand {
  std::string run, quantity;    // a quantity on a run ...
  std::optional<double> time;
  std::string figure;           // ... or a function figure at `at`
  double at = 0;
  std::string path;             // where it was written, for messages
};

enum class ClaimTest {
  Equals, AtLeast, AtMost, Between, Increasing, Decreasing, LessThan, WithinFactor, RelativeSpreadAtMost,
  ProbabilityAtLeast
};
// "equals", "at_least", ...: the names a paper file uses.
const NameTable<ClaimTest>& claim_tests();

// When the claim's test was written: before its runs were looked at, or after (exploratory).
enum class Fixed { BeforeRuns, AfterRuns };
// "before_runs", "after_runs".
const NameTable<Fixed>& fixed_names();

struct Claim {
  std::string id, statement, interpretation, source;
  std::string section;                    // the paper file's section that holds it
  Fixed fixed = Fixed::BeforeRuns;
  std::string fixed_on;                   // YYYY-MM-DD
  std::string statement_id;               // the statement it tests (its own id unless it names another)
  std::string configuration = "paper";
  std::vector<Operand> values, than;
  ClaimTest test = ClaimTest::Equals;
  double value = 0;
  double range[2] = {0, 0};
  double factor = 1;                      // within_factor; less_than (1: plain <)
  double margin = 0;                      // less_than
  std::optional<double> than_at_least;    // less_than
  double below = 0, confidence = 0;       // probability_at_least
  std::vector<double> paper;
  std::string path;  // e.g. "fig4.claims[2]"
  bool borrowed = false;  // another section's claim, evaluated on a study's runs (claims_from)

  bool exploratory() const { return fixed == Fixed::AfterRuns; }
  // The name of this evaluation in pages and in the ledger: the id, and the configuration when
  // it is another section's claim evaluated on this study's runs ("4c-asymmetric@authors_code").
  std::string key() const;
};

// A study's named lists of runs (its "groups"): an operand's "runs" may name one.
using RunGroups = std::map<std::string, std::vector<std::string>>;

// Parses section["claims"]; `where` names the file for messages. Throws InputError.
std::vector<Claim> parse_claims(const nlohmann::json& section, const std::string& section_path, const std::string& where,
                                const RunGroups& groups = {});

// Every claim of every section of a paper file (a section is an object with "claims"), with the
// links between them checked: ids unique across the file, a statement_id names a claim of the
// file that states its statement itself (has no statement_id of its own). Throws InputError.
std::vector<Claim> parse_paper_claims(const nlohmann::json& paper, const std::string& where);

// A configuration name: lower-case letters, digits, '_' and '-'.
bool valid_configuration(const std::string& name);

// A copy of `claim` evaluated on other runs as another configuration of its statement: each
// operand's run replaced through `runs` (every run of the claim must be there).
Claim with_runs(const Claim& claim, const std::map<std::string, std::string>& runs, const std::string& configuration);
// The runs a claim reads, in order of first use.
std::vector<std::string> claim_runs(const Claim& claim);

// A number from the section by dotted path ("data.times"); throws InputError naming `key`.
std::vector<double> paper_numbers(const nlohmann::json& section, const std::string& dotted, const std::string& key);

enum class Outcome { Agrees, Differs, NotMeasured, Exploratory };
const char* outcome_name(Outcome o);

struct Verdict {
  Outcome outcome = Outcome::NotMeasured;
  // At most three measured values, as "what = v1, v2; what = v3" (the rest in `csv`).
  std::string numbers;
  bool complete = true;  // `numbers` shows every value the test read
  std::string test;      // what the values are tested against, in words
  std::string csv;       // every value the test read: role,run,quantity,at,value,paper,ratio
};

// Looks an operand's value up: a run quantity or a function figure.
using OperandValue = std::function<std::optional<double>(const Operand&)>;
// Describes an operand for the verdict line: what it is ("`fig4a` lasting branches"), when
// ("5 µs", or empty) and its value ("2"). Consecutive operands of one run and quantity are
// listed together: "`table1-symmetric` divergence at 5, 10 µs = 1e-15, 2e-15".
struct OperandText {
  std::string subject, at, value;
};
using OperandName = std::function<OperandText(const Operand&, std::optional<double>)>;

// Shows a threshold or paper number in the operands' unit ("19 us" for a time in s).
using ThresholdText = std::function<std::string(double)>;

Verdict evaluate(const Claim& claim, const OperandValue& value_of, const OperandName& describe,
                 const ThresholdText& show = nullptr);

}  // namespace brittle
