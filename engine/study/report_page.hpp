#pragma once
// A study's Markdown page (reports/NAME.md) and its machine-readable twin
// (reports/NAME/results.json): the paper's claims, our figures and numbers, one verdict per
// claim, provenance. Nothing on the page changes unless a run or a figure did: dates and wall
// times come from the runs' summaries, never from the time the page was written.
#include "study/claims.hpp"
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
};

// Evaluates every claim of the study on its runs.
std::vector<ClaimResult> judge_claims(const Study& study, const RunSet& runs);

std::string report_markdown(const StudyReport& report);
nlohmann::json report_results(const StudyReport& report);

// reports/README.md from every DIR/*/results.json: one line per study, in study order.
std::string report_index_markdown(const std::vector<nlohmann::json>& results);

}  // namespace brittle
