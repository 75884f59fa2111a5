#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "run/run_summary.hpp"
#include "run/runner.hpp"
#include "scene/scene.hpp"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

namespace brittle {

void register_run(CLI::App& app) {
  struct Args {
    std::string scene;
    std::vector<std::string> sets;
    std::string resume;
    RunOptions options;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("run", "Run a scene: writes DIR/NAME.h5, DIR/NAME.xmf, DIR/NAME.summary.json");
  cmd->add_option("scene", args->scene, "scene file (JSON); not with --resume");
  cmd->add_option("--out", args->options.out_dir, "output directory (created if missing)")->capture_default_str();
  cmd->add_option("--threads", args->options.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--set", args->sets, "override a scene key: KEY=VALUE (repeatable)");
  cmd->add_flag("--quiet", args->options.quiet, "no progress line");
  cmd->add_flag("--force", args->options.force, "overwrite existing outputs");
  cmd->add_option("--checkpoint-every", args->options.checkpoint_every,
                   "write DIR/NAME.checkpoint.h5 every N steps (SIGINT/SIGTERM always write one and stop)")
      ->check(CLI::Range(std::int64_t(1), std::numeric_limits<std::int64_t>::max()));
  cmd->add_option("--resume", args->resume, "continue the run DIR/NAME from its latest usable checkpoint");
  cmd->callback([args]() {
    Overrides overrides;
    for (const auto& s : args->sets) overrides.push_back(parse_override(s));
    RunOptions options = args->options;
    LoadedScene scene;
    if (!args->resume.empty()) {
      if (!args->scene.empty()) throw InputError("--resume", "takes the scene from the checkpoint; give no scene file");
      if (!overrides.empty()) throw InputError("--set", "cannot change the scene of a run being resumed");
      scene = scene_of_checkpoint(args->resume);
      options.resume = true;
      options.out_dir = std::filesystem::path(args->resume).parent_path().string();
      if (options.out_dir.empty()) options.out_dir = ".";
      if (std::filesystem::path(args->resume).filename().string() != scene.scene.name)
        throw InputError("--resume", "the checkpoint belongs to run '" + scene.scene.name + "', not '" +
                                         std::filesystem::path(args->resume).filename().string() + "'");
    } else {
      if (args->scene.empty()) throw InputError("scene", "give a scene file, or --resume DIR/NAME");
      scene = load_scene_file(args->scene, overrides);
    }
    const auto json = run_scene(scene, options);
    if (args->options.quiet || json.is_null()) return;  // rank 0 has the summary
    const RunSummary summary = summary_from_json(json);
    std::printf("%s: %lld steps, %lld bonds, %.2f s (%.3f ns per bond update, %d threads), state %s\n",
                summary.name.value().c_str(), (long long)summary.steps.value(), (long long)summary.bonds.value(),
                summary.wall_seconds.value(), summary.ns_per_bond_update.value(), summary.threads.value(),
                summary.state_sha256.value().substr(0, 16).c_str());
  });
}

}  // namespace brittle
