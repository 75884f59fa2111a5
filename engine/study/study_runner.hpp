#pragma once
// `brittle study`: run a study's scenes (skipping the up-to-date ones, so an interrupted study
// resumes where it stopped), then draw its figures, judge the paper's claims and write its
// page. Runs go to RUNS/STUDY/, the page to REPORTS/STUDY.md with its files in REPORTS/STUDY/,
// and REPORTS/README.md is rewritten to index every study found there.
#include "study/study_file.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace brittle {

struct StudyOptions {
  std::string runs_dir = "runs";
  std::string reports_dir = "reports";
  int threads = 0;     // per run; 0: OpenMP's default
  bool quiet = false;  // no progress lines from the runs
  bool force = false;  // rerun even the up-to-date runs
  // Run nothing: draw the figures, verdicts and page from the finished runs, whichever engine
  // build wrote them (study/up_to_date.hpp, decide_render); refused if a run is not finished.
  bool render_only = false;
  // Only these runs (names; empty: every run), and then no figures, verdicts or page: those are
  // the whole study's, drawn by a run of the whole study (which skips the runs done here).
  std::vector<std::string> only;
};

struct StudyOutcome {
  int ran = 0, skipped = 0;
  int agrees = 0, differs = 0, not_measured = 0, exploratory = 0;
  std::string page;
};

// `log` gets one line per run (what it does and why) and a last line with the verdicts.
StudyOutcome run_study(const Study& study, const StudyOptions& options, std::ostream& log);

// Rewrites REPORTS/README.md from every REPORTS/*/results.json (under a lock, so studies that
// finish at the same time under `make -j` do not lose each other's line): the ledger, drawn into
// REPORTS/ledger/, then the studies. Throws InputError, and leaves README.md as it was, if a
// difference on the paper's grids has no entry in the causes file.
void write_report_index(const std::string& reports_dir);

}  // namespace brittle
