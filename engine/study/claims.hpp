#pragma once
// The paper's claims as checkable statements (reference/paper.json), and their verdicts on a
// study's runs. A claim names what it measures (operands: a quantity on a run, optionally at a
// time, or the value of a figure's function) and one test; the verdict is "agrees" if the test
// holds, "differs" if it does not, "not measured" if a value is missing, always with the numbers.
//
//   {"id": "4a-branches", "statement": "Fig. 4a: one branching, two lasting branches",
//    "interpretation": "how the words became the test", "source": "Sec. 3.1",
//    "values": {"run": "fig4a", "quantity": "lasting_branches"}, "test": "equals", "value": 2}
//
// Tests: equals | at_least | at_most (with "value"), between (with "range": [lo, hi]),
// increasing | decreasing (over the values, in order), less_than (values[i] < than[i]),
// within_factor (values[i] / paper[i] within [1/factor, factor]; "paper": a list or a path
// into the section such as "data.divergence.symmetric"), relative_spread_at_most
// ((max - min) / |mean| <= "value"). Values are SI, as the quantities measure them.
// Operands: {"run" | "runs", "quantity", "time" | "times"} expand to one value per run and
// time (a group's name in "runs" stands for its runs); {"figure": NAME, "at": x | "at_values": [...]} evaluate a function figure.
#include "study/name_table.hpp"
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
  Equals, AtLeast, AtMost, Between, Increasing, Decreasing, LessThan, WithinFactor, RelativeSpreadAtMost
};
// "equals", "at_least", ...: the names a paper file uses.
const NameTable<ClaimTest>& claim_tests();

struct Claim {
  std::string id, statement, interpretation, source;
  // Optional: "before_runs" (a test fixed before its runs were looked at) or "after_runs"
  // (exploratory), the date, the id of the statement it tests and a short name of the
  // configuration it is tested on.
  std::string fixed, fixed_on, statement_id, configuration;
  std::vector<Operand> values, than;
  ClaimTest test = ClaimTest::Equals;
  double value = 0;
  double range[2] = {0, 0};
  double factor = 1;
  std::vector<double> paper;
  std::string path;  // e.g. "fig4.claims[2]"
};

// A study's named lists of runs (its "groups"): an operand's "runs" may name one.
using RunGroups = std::map<std::string, std::vector<std::string>>;

// Parses section["claims"]; `where` names the file for messages. Throws InputError.
std::vector<Claim> parse_claims(const nlohmann::json& section, const std::string& section_path, const std::string& where,
                                const RunGroups& groups = {});

// A number from the section by dotted path ("data.times"); throws InputError naming `key`.
std::vector<double> paper_numbers(const nlohmann::json& section, const std::string& dotted, const std::string& key);

enum class Outcome { Agrees, Differs, NotMeasured };
const char* outcome_name(Outcome o);

struct Verdict {
  Outcome outcome = Outcome::NotMeasured;
  std::string numbers;  // the measured values and the test, in words
};

// Looks an operand's value up: a run quantity or a function figure.
using OperandValue = std::function<std::optional<double>(const Operand&)>;
// Describes an operand for the verdict line: what it is ("fig4a lasting branches"), when
// ("5 µs", or empty) and its value ("2"). Consecutive operands of one run and quantity are
// listed together: "table1-symmetric divergence at 5, 10 µs = 1e-15, 2e-15".
struct OperandText {
  std::string subject, at, value;
};
using OperandName = std::function<OperandText(const Operand&, std::optional<double>)>;

// Shows a threshold or paper number in the operands' unit ("19 us" for a time in s).
using ThresholdText = std::function<std::string(double)>;

Verdict evaluate(const Claim& claim, const OperandValue& value_of, const OperandName& describe,
                 const ThresholdText& show = nullptr);

}  // namespace brittle
