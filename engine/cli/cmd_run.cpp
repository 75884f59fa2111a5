#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "run/runner.hpp"
#include "scene/scene.hpp"

#include <cstdio>
#include <memory>

namespace brittle {

void register_run(CLI::App& app) {
  struct Args {
    std::string scene;
    std::vector<std::string> sets;
    RunOptions options;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("run", "Run a scene: writes DIR/NAME.h5, DIR/NAME.xmf, DIR/NAME.summary.json");
  cmd->add_option("scene", args->scene, "scene file (JSON)")->required();
  cmd->add_option("--out", args->options.out_dir, "output directory (created if missing)")->capture_default_str();
  cmd->add_option("--threads", args->options.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--set", args->sets, "override a scene key: KEY=VALUE (repeatable)");
  cmd->add_flag("--quiet", args->options.quiet, "no progress line");
  cmd->add_flag("--force", args->options.force, "overwrite existing outputs");
  cmd->callback([args]() {
    Overrides overrides;
    for (const auto& s : args->sets) overrides.push_back(parse_override(s));
    const LoadedScene scene = load_scene_file(args->scene, overrides);
    const auto summary = run_scene(scene, args->options);
    if (!args->options.quiet)
      std::printf("%s: %lld steps, %lld bonds, %.2f s (%.3f ns per bond update, %d threads), state %s\n",
                  summary["name"].get<std::string>().c_str(), (long long)summary["steps"].get<long long>(),
                  (long long)summary["bonds"].get<long long>(), summary["wall_seconds"].get<double>(),
                  summary["ns_per_bond_update"].get<double>(), summary["threads"].get<int>(),
                  summary["state_sha256"].get<std::string>().substr(0, 16).c_str());
  });
}

}  // namespace brittle
