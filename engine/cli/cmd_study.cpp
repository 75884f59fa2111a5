#include "cli/commands.hpp"
#include "scene/scene.hpp"
#include "study/study_file.hpp"
#include "study/study_listing.hpp"
#include "study/study_runner.hpp"

#include <iostream>
#include <memory>

namespace brittle {

void register_study(CLI::App& app) {
  struct Args {
    std::string study;
    std::vector<std::string> sets;
    StudyOptions options;
    bool list = false;
    std::vector<std::string> only;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "study", "Run a study (studies/*.json): its runs (skipping up-to-date ones), figures, verdicts and report page");
  cmd->add_option("study", args->study, "study file (JSON)")->required();
  cmd->add_option("--out", args->options.runs_dir, "runs directory; each study's runs go to OUT/STUDY/")->capture_default_str();
  cmd->add_option("--reports", args->options.reports_dir, "reports directory: STUDY.md, STUDY/, README.md")
      ->capture_default_str();
  cmd->add_option("--set", args->sets, "override a scene key in every run: KEY=VALUE (repeatable)");
  cmd->add_option("--threads", args->options.threads, "OpenMP threads per run (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--quiet", args->options.quiet, "no progress lines from the runs");
  cmd->add_flag("--force", args->options.force, "rerun every run, even the up-to-date ones");
  cmd->add_flag("--render-only", args->options.render_only,
                "run nothing: draw the page from the finished runs in OUT/STUDY/, whichever engine build wrote them "
                "(each run's engine is in the page's provenance table); exit 2 if a run is missing or ran another scene")
      ->excludes("--force");
  auto* only = cmd->add_option("--only", args->only,
                  "run only this run, or the runs of this group (repeatable), skipping the up-to-date ones; no figures, "
                  "verdicts or page: a run of the whole study draws them, skipping the runs done");
  only->excludes("--render-only");
  cmd->add_flag("--list", args->list,
                "print the study's runs (sweeps expanded: name, scene, label, overrides, reference, scene SHA-256) and its "
                "groups; run nothing, write nothing");
  cmd->callback([args]() {
    Overrides overrides;
    for (const auto& s : args->sets) overrides.push_back(parse_override(s));
    const Study study = load_study(args->study, overrides);  // validates everything before anything is written
    if (!args->only.empty()) args->options.only = study.runs_named(args->only, "--only");
    if (args->list) {
      std::cout << study_listing(study);
      return;
    }
    run_study(study, args->options, std::cout);
  });
}

}  // namespace brittle
