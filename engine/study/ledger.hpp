#pragma once
// The ledger: one row per statement of the paper, from every study's results.json (the verdicts
// of the claims, never typed by hand), with the verdict in the paper's configuration, in float,
// with the authors' code's conventions and in any other configuration, and for each difference
// the measured cause of reference/causes.json (or "unexplained"). It opens reports/README.md,
// drawn as a table and as a figure (statements down, configurations across).
#include "render/figures.hpp"
#include "study/causes.hpp"
#include "study/claims.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace brittle {

// The version of results.json that records each claim's test, grid and configuration.
inline constexpr int kResultsFormat = 2;

// One claim evaluated on one study's runs, as results.json records it (completed from the
// paper file for results written before results.json carried it).
struct LedgerEvaluation {
  std::string key, claim, statement_id, statement, source, configuration, grid, verdict, page;
  std::vector<std::string> runs;
  bool stale = false;  // from a results file written before claims recorded their tests (page to regenerate)
};

// Every evaluation in the results, by key ("ID" or "ID@CONFIGURATION"), in study order. A
// claim the paper file marks exploratory shows "exploratory" whatever an older results.json says.
std::vector<LedgerEvaluation> ledger_evaluations(const std::vector<nlohmann::json>& results, const std::vector<Claim>& paper_claims);

struct LedgerRow {
  std::string statement_id;
  std::vector<LedgerEvaluation> evaluations;  // its own claim first when the reports have it
  bool has_own_claim = false;
  const LedgerEvaluation& first() const { return evaluations.front(); }
};

struct Ledger {
  std::vector<LedgerRow> rows;
  std::vector<LedgerEvaluation> evaluations;  // all, for links from the causes
  // Differing evaluations that the causes file does not explain, one line each.
  std::vector<std::string> missing_causes;
};

Ledger build_ledger(const std::vector<LedgerEvaluation>& evaluations, const Causes& causes);

// The front of reports/README.md: counts, the figure (FIGURE, relative to the reports
// directory), the table, and each difference's cause with links to the claims that measure it.
std::string ledger_markdown(const Ledger& ledger, const Causes& causes, const std::string& figure);

// "[ID](page.md) on `run`: verdict" for a claim named in the causes file.
std::string claim_reference(const std::string& reference, const std::vector<LedgerEvaluation>& evaluations,
                            const std::string& page_prefix = "");

// The figure: a row per statement, a column per configuration; `data_csv` gets the CSV it reads.
GridPanel ledger_figure(const Ledger& ledger, const Causes& causes, const std::string& data_file, std::string& data_csv);

}  // namespace brittle
