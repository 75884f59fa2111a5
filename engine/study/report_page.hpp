#pragma once
// A study's Markdown page (reports/NAME.md) and its machine-readable twin
// (reports/NAME/results.json): the paper's claims, our figures and numbers, one verdict per
// claim, provenance. Nothing on the page changes unless a run or a figure did: dates and wall
// times come from the runs' summaries, never from the time the page was written.
#include "study/causes.hpp"
#include "study/claims.hpp"
#include "study/ledger.hpp"
#include "study/study_figures.hpp"
#include "study/study_file.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace brittle {

struct ClaimResult {
  const Claim* claim = nullptr;
  Verdict verdict;
};

struct StudyReport {
  const Study* study = nullptr;
  const RunSet* runs = nullptr;
  std::vector<RenderedFigure> figures;
  std::vector<ClaimResult> claims;
  // For the causes of this page's differences: the causes file and every study's evaluations
  // (to link the pages that measure them).
  const Causes* causes = nullptr;
  std::vector<LedgerEvaluation> evaluations;
  std::string paper_file;  // the paper file as seen from the reports directory ("" without one)
};

// Evaluates every claim of the study on its runs.
std::vector<ClaimResult> judge_claims(const Study& study, const RunSet& runs);

// The grids of the runs a claim reads ("404 x 162", or "203 x 82, 404 x 162"; "" for none).
std::string claim_grid(const Study& study, const Claim& claim);
// Where a claim's every value goes when the page shows only three: STUDY/claims/NAME.csv.
std::string claim_csv_path(const Study& study, const Claim& claim);

std::string report_markdown(const StudyReport& report);
nlohmann::json report_results(const StudyReport& report);

// reports/README.md: the ledger (its Markdown, from ledger_markdown) and below it one line per
// study from every DIR/*/results.json, in study order.
std::string report_index_markdown(const std::vector<nlohmann::json>& results, const std::string& ledger);

}  // namespace brittle
