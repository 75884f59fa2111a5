#include "study/study_runner.hpp"

#include "core/build_info.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "parallel/communicator.hpp"
#include "render/gnuplot.hpp"
#include "run/runner.hpp"
#include "study/report_page.hpp"
#include "study/up_to_date.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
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

}  // namespace

void write_report_index(const std::string& reports_dir) {
  IndexLock lock(reports_dir);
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
  write_file_atomically((fs::path(reports_dir) / "README.md").string(), report_index_markdown(results));
}

// The figures, verdicts and pages of a study whose runs are done.
void write_study_pages(const Study& study, const StudyOptions& options, const std::string& runs_dir,
                       const std::string& page_dir, std::ostream& log, StudyOutcome& outcome);

StudyOutcome run_study(const Study& study, const StudyOptions& options, std::ostream& log) {
  if (!gnuplot_available())
    throw InputError("gnuplot", "not found on PATH; the figures need it (Debian package gnuplot-nox, see scripts/install-deps.sh)");
  // Under mpirun the runs are spread over the ranks, one run per rank at a time, each on that
  // rank alone; rank 0 alone decides what to run, writes the pages and logs.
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
      remove_stale_partials(runs_dir);
    }
    out << "study " << study.name << ": " << count << " run" << (count == 1 ? "" : "s")
        << (options.only.empty() ? "" : " of " + std::to_string(study.runs.size()) + " (--only)") << " in " << runs_dir
        << ", engine " << std::string(build::engine_id).substr(0, 12) << "\n";
    size_t shown = 0;
    for (size_t k = 0; k < study.runs.size(); ++k) {
      if (!selected[k]) continue;
      const StudyRun& run = study.runs[k];
      const RunDecision d = decide_run(run, runs_dir, build::engine_id, options.force);
      decisions[k] = d.run ? '1' : '0';
      out << "[" << ++shown << "/" << count << "] " << run.name << ": " << (d.run ? "run, " : "skip, ") << d.reason << "\n";
    }
    out.flush();
  });
  ranks.broadcast(decisions, 0);
  together(ranks, [&] {
    int nth = 0;  // the runs to do, dealt out in order: the n-th to rank n % ranks
    for (size_t k = 0; k < study.runs.size(); ++k) {
      if (decisions[k] != '1' || nth++ % ranks.size() != ranks.rank()) continue;
      const StudyRun& run = study.runs[k];
      RunOptions ro;
      ro.out_dir = runs_dir;
      ro.threads = options.threads;
      ro.quiet = options.quiet || ranks.rank() != 0;  // one progress line on the terminal
      ro.force = true;  // whatever is there is stale or incomplete
      ro.processes = &solo();
      const auto summary = run_scene(run.scene, ro);
      std::ostringstream line;
      line << "    " << run.name << ": " << summary["steps"].get<long long>() << " steps in "
           << summary["wall_seconds"].get<double>() << " s";
      if (ranks.size() > 1) line << " (rank " << ranks.rank() << ")";
      log << line.str() + "\n" << std::flush;
    }
  });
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
  }
  fs::create_directories(page_dir);
  outcome.page = (fs::path(options.reports_dir) / (study.name + ".md")).string();
  write_file_atomically((fs::path(page_dir) / "results.json").string(), report_results(report).dump(2) + "\n");
  write_file_atomically(outcome.page, report_markdown(report));
  write_report_index(options.reports_dir);
  log << "study " << study.name << ": " << outcome.ran << " ran, " << outcome.skipped << " skipped; "
      << report.figures.size() << " figure" << (report.figures.size() == 1 ? "" : "s") << "; claims: " << outcome.agrees
      << " agree, " << outcome.differs << " differ" << (outcome.not_measured ? ", " + std::to_string(outcome.not_measured) + " not measured" : "")
      << "; page " << outcome.page << "\n";
}

}  // namespace brittle
