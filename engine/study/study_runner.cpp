#include "study/study_runner.hpp"

#include "core/build_info.hpp"
#include "core/errors.hpp"
#include "core/json_input.hpp"
#include "io/atomic_file.hpp"
#include "parallel/communicator.hpp"
#include "render/figures.hpp"
#include "render/gnuplot.hpp"
#include "run/run_summary.hpp"
#include "run/runner.hpp"
#include "scene/derived.hpp"
#include "study/causes.hpp"
#include "study/ledger.hpp"
#include "study/report_page.hpp"
#include "study/run_plan.hpp"
#include "study/up_to_date.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace brittle {
namespace fs = std::filesystem;

namespace {

// A run killed hard leaves its hidden temporary files (".NAME.h5.partial-PID"); remove those
// whose process is gone, so an interrupted study leaves no debris once it has resumed.
void remove_stale_partials(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".partial-");
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    const long pid = std::strtol(name.c_str() + at + 9, nullptr, 10);
    if (pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove(entry.path(), ec);
  }
}

class IndexLock {
 public:
  explicit IndexLock(const std::string& dir) {
    fd_ = ::open((fs::path(dir) / ".index.lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~IndexLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  IndexLock(const IndexLock&) = delete;
  IndexLock& operator=(const IndexLock&) = delete;

 private:
  int fd_ = -1;
};

// "rank 2", "ranks 0, 1, 3".
std::string ranks_text(const std::vector<int>& members) {
  std::string text = members.size() == 1 ? "rank" : "ranks";
  for (size_t i = 0; i < members.size(); ++i) text += (i ? ", " : " ") + std::to_string(members[i]);
  return text;
}

}  // namespace

std::vector<nlohmann::json> read_results(const std::string& reports_dir) {
  std::vector<nlohmann::json> results;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(reports_dir, ec)) {
    const fs::path file = entry.path() / "results.json";
    if (!entry.is_directory() || !fs::exists(file)) continue;
    try {
      std::ifstream in(file);
      results.push_back(nlohmann::json::parse(in));
    } catch (const nlohmann::json::exception&) {
      // A results file from another version of brittle: leave it out rather than fail.
    }
  }
  return results;
}

// The paper file the studies name (as seen from the reports directory; the first one in study
// order if they name several), its claims, and the causes file beside it.
struct PaperContext {
  std::vector<Claim> claims;
  Causes causes;
};

PaperContext paper_context(const std::string& paper_file) {
  PaperContext out;
  if (paper_file.empty() || !fs::exists(paper_file)) return out;
  out.claims = parse_paper_claims(read_json_input(paper_file, "paper.file"), paper_file);
  out.causes = load_causes((fs::path(paper_file).parent_path() / "causes.json").lexically_normal().string(), out.claims);
  return out;
}

std::string results_paper_file(const std::string& reports_dir, const std::vector<nlohmann::json>& results) {
  std::vector<const nlohmann::json*> sorted;
  for (const auto& r : results) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](const nlohmann::json* a, const nlohmann::json* b) {
    return std::make_pair(a->value("order", 0), a->value("name", "")) < std::make_pair(b->value("order", 0), b->value("name", ""));
  });
  for (const auto* r : sorted)
    if (r->contains("paper_file")) return (fs::path(reports_dir) / r->value("paper_file", "")).lexically_normal().string();
  return "";
}

void write_report_index(const std::string& reports_dir) {
  IndexLock lock(reports_dir);
  const std::vector<nlohmann::json> results = read_results(reports_dir);
  const PaperContext paper = paper_context(results_paper_file(reports_dir, results));
  const Ledger ledger = build_ledger(ledger_evaluations(results, paper.claims), paper.causes);
  // On the paper's grids every difference needs a cause or an "unexplained" entry; runs
  // overridden for every study (make quick) are not the paper's, so there the ledger only shows
  // what is missing.
  bool overridden = false;
  for (const auto& r : results) overridden = overridden || (r.contains("overrides") && !r.at("overrides").empty());
  if (!ledger.missing_causes.empty() && !overridden) {
    std::string list;
    for (const auto& m : ledger.missing_causes) list += "\n  " + m;
    throw InputError(paper.causes.file.empty() ? "causes" : paper.causes.file,
                     "no cause and no 'unexplained' entry for a difference, so " + (fs::path(reports_dir) / "README.md").string() +
                         " was not rewritten:" + list);
  }
  if (!ledger.rows.empty()) {  // the figure of an empty ledger would be an empty grid
    const std::string figure_dir = (fs::path(reports_dir) / "ledger").string();
    fs::create_directories(figure_dir);
    std::string csv;
    const GridPanel panel = ledger_figure(ledger, paper.causes, "ledger.csv", csv);
    write_file_atomically((fs::path(figure_dir) / "ledger.csv").string(), csv);
    draw_grid(figure_dir, "ledger.png", panel);
  }
  write_file_atomically((fs::path(reports_dir) / "README.md").string(),
                        report_index_markdown(results, ledger_markdown(ledger, paper.causes, "ledger/ledger.png")));
}

// The figures, verdicts and pages of a study whose runs are done.
void write_study_pages(const Study& study, const StudyOptions& options, const std::string& runs_dir,
                       const std::string& page_dir, std::ostream& log, StudyOutcome& outcome);

// This rank's share of the runs to make (decisions[k] == '1'), in plan order (study/run_plan.hpp):
// a run planned on this rank alone it makes alone, a run planned on several it makes with them,
// on a communicator of their own. Under mpirun a rank goes on with its share after a failed run,
// since its groups wait for it, and throws the first failure once its share is done; after an
// interrupt it makes no more runs, and the groups it belongs to agree to skip theirs. One process
// stops at the first failure, as it always has.
namespace {
void make_share_of_runs(const Study& study, const std::string& decisions, const StudyOptions& options,
                        const std::string& runs_dir, Communicator& ranks, std::ostream& log) {
  std::vector<size_t> todo;
  std::vector<double> costs;
  std::vector<int> wanted;
  for (size_t k = 0; k < study.runs.size(); ++k) {
    if (decisions[k] != '1') continue;
    todo.push_back(k);
    wanted.push_back(study.runs[k].ranks);
    if (ranks.size() == 1) {
      costs.push_back(0.0);  // one process makes every run in study order whatever they cost
    } else {
      const Derived d = derive(study.runs[k].scene.scene);
      costs.push_back(double(d.bonds) * double(d.steps));  // bond updates: the loop's work
    }
  }
  std::exception_ptr first_failure;
  bool interrupted = false;
  for (const PlannedRun& planned : plan_runs(costs, wanted, ranks.size())) {
    if (!std::binary_search(planned.ranks.begin(), planned.ranks.end(), ranks.rank())) continue;
    const size_t k = todo[planned.run];
    const StudyRun& run = study.runs[k];
    std::unique_ptr<Communicator> group;
    if (planned.ranks.size() > 1) {
      group = ranks.subgroup(planned.ranks, int(k % 32768));
      if (group->any(interrupted)) continue;
    } else if (interrupted) {
      continue;
    }
    RunOptions ro;
    ro.out_dir = runs_dir;
    ro.threads = options.threads;
    ro.quiet = options.quiet || ranks.rank() != 0;  // one progress line on the terminal
    ro.force = true;  // whatever is there is stale or incomplete
    ro.processes = group ? group.get() : &solo();
    try {
      const RunSummary summary = summary_from_json(run_scene(run.scene, ro));
      if (ro.processes->rank() != 0) continue;
      std::ostringstream line;
      line << "    " << run.name << ": " << (long long)summary.steps.value() << " steps in " << summary.wall_seconds.value() << " s";
      if (ranks.size() > 1) line << " (" << ranks_text(planned.ranks) << ")";
      log << line.str() + "\n" << std::flush;
    } catch (const RunInterrupted&) {
      if (ranks.size() == 1) throw;
      interrupted = true;
      if (!first_failure) first_failure = std::current_exception();
    } catch (...) {
      if (ranks.size() == 1) throw;
      if (!first_failure) first_failure = std::current_exception();
    }
  }
  if (first_failure) std::rethrow_exception(first_failure);
}
}  // namespace

StudyOutcome run_study(const Study& study, const StudyOptions& options, std::ostream& log) {
  if (!gnuplot_available())
    throw InputError("gnuplot", "not found on PATH; the figures need it (Debian package gnuplot-nox, see scripts/install-deps.sh)");
  // Under mpirun the runs are spread over the ranks, each on its planned ranks (one unless the
  // study file gives it more); rank 0 alone decides what to run, writes the pages and logs.
  Communicator& ranks = world();
  std::ostringstream elsewhere;
  std::ostream& out = ranks.rank() == 0 ? log : elsewhere;
  const std::string runs_dir = (fs::path(options.runs_dir) / study.name).string();
  const std::string page_dir = (fs::path(options.reports_dir) / study.name).string();
  StudyOutcome outcome;
  std::string decisions(study.runs.size(), '0');  // '1': run k runs
  std::vector<bool> selected(study.runs.size(), options.only.empty());
  for (size_t k = 0; k < study.runs.size(); ++k)
    for (const auto& name : options.only) selected[k] = selected[k] || study.runs[k].name == name;
  const size_t count = size_t(std::count(selected.begin(), selected.end(), true));
  on_root(ranks, [&] {
    ensure_writable_directory(options.reports_dir, "--reports");
    if (!study.runs.empty()) {
      ensure_writable_directory(runs_dir, "--out");
      if (!options.render_only) remove_stale_partials(runs_dir);
    }
    out << "study " << study.name << ": " << count << " run" << (count == 1 ? "" : "s")
        << (options.only.empty() ? "" : " of " + std::to_string(study.runs.size()) + " (--only)") << " in " << runs_dir
        << ", engine " << std::string(build::engine_id).substr(0, 12) << "\n";
    size_t shown = 0;
    for (size_t k = 0; k < study.runs.size(); ++k) {
      if (!selected[k]) continue;
      const StudyRun& run = study.runs[k];
      const RunDecision d =
          options.render_only ? decide_render(run, runs_dir) : decide_run(run, runs_dir, build::engine_id, options.force);
      if (options.render_only && d.run) throw InputError("--render-only", "run " + run.name + ": " + d.reason);
      decisions[k] = d.run ? '1' : '0';
      out << "[" << ++shown << "/" << count << "] " << run.name << ": " << (d.run ? "run, " : "skip, ") << d.reason << "\n";
    }
    out.flush();
  });
  ranks.broadcast(decisions, 0);
  together(ranks, [&] { make_share_of_runs(study, decisions, options, runs_dir, ranks, log); });
  for (size_t k = 0; k < study.runs.size(); ++k)
    if (selected[k]) (decisions[k] == '1' ? outcome.ran : outcome.skipped) += 1;
  if (!options.only.empty()) {
    on_root(ranks, [&] {
      out << "study " << study.name << ": " << outcome.ran << " ran, " << outcome.skipped << " skipped of the " << count
          << " selected; no page (--only): `brittle study " << study.file << "` draws it, skipping the runs done\n";
    });
    return outcome;
  }
  on_root(ranks, [&] { write_study_pages(study, options, runs_dir, page_dir, out, outcome); });
  return outcome;
}

void write_study_pages(const Study& study, const StudyOptions& options, const std::string& runs_dir,
                       const std::string& page_dir, std::ostream& log, StudyOutcome& outcome) {
  RunSet runs;
  for (const auto& run : study.runs) runs.emplace(run.name, RunOutputs(runs_dir, run.name));
  // References are measured against once both runs exist (the study file checked they name runs).
  for (const auto& run : study.runs) {
    if (!run.reference.empty()) runs.at(run.name).set_reference(&runs.at(run.reference));
    if (!run.elastic_twin.empty()) runs.at(run.name).set_elastic_twin(&runs.at(run.elastic_twin));
  }
  StudyReport report;
  report.study = &study;
  report.runs = &runs;
  for (const auto& fig : study.figures) report.figures.push_back(draw_figure(study, fig, runs, page_dir));
  report.claims = judge_claims(study, runs);
  for (const auto& c : report.claims) {
    outcome.agrees += c.verdict.outcome == Outcome::Agrees;
    outcome.differs += c.verdict.outcome == Outcome::Differs;
    outcome.not_measured += c.verdict.outcome == Outcome::NotMeasured;
    outcome.exploratory += c.verdict.outcome == Outcome::Exploratory;
  }
  fs::create_directories(page_dir);
  outcome.page = (fs::path(options.reports_dir) / (study.name + ".md")).string();
  if (!study.paper_file.empty())
    report.paper_file = fs::relative(fs::absolute(study.paper_file), fs::absolute(options.reports_dir)).lexically_normal().string();
  // results.json first: the page links the causes of its differences to every study's claims.
  write_file_atomically((fs::path(page_dir) / "results.json").string(), report_results(report).dump(2) + "\n");
  const PaperContext paper = paper_context(study.paper_file);
  report.causes = &paper.causes;
  report.evaluations = ledger_evaluations(read_results(options.reports_dir), paper.claims);
  fs::remove_all(fs::path(page_dir) / "claims");  // CSVs of an earlier page
  for (const auto& c : report.claims)
    if (!c.verdict.complete) {
      const fs::path csv = fs::path(options.reports_dir) / claim_csv_path(study, *c.claim);
      fs::create_directories(csv.parent_path());
      write_file_atomically(csv.string(), c.verdict.csv);
    }
  write_file_atomically(outcome.page, report_markdown(report));
  write_report_index(options.reports_dir);
  log << "study " << study.name << ": " << outcome.ran << " ran, " << outcome.skipped << " skipped; "
      << report.figures.size() << " figure" << (report.figures.size() == 1 ? "" : "s") << "; claims: " << outcome.agrees
      << " agree, " << outcome.differs << " differ" << (outcome.exploratory ? ", " + std::to_string(outcome.exploratory) + " exploratory" : "")
      << (outcome.not_measured ? ", " + std::to_string(outcome.not_measured) + " not measured" : "")
      << "; page " << outcome.page << "\n";
}

}  // namespace brittle
