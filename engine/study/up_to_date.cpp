#include "study/up_to_date.hpp"

#include "core/errors.hpp"
#include "run/run_summary.hpp"
#include "run/runner.hpp"
#include "run/scene_hash.hpp"

#include <filesystem>
#include <fstream>
#include <optional>

namespace brittle {
namespace fs = std::filesystem;

namespace {
std::string short_id(const std::string& id) { return id.substr(0, 12); }

// A run's summary, or nothing if it cannot be parsed.
std::optional<RunSummary> read_summary(const std::string& path) {
  try {
    std::ifstream in(path);
    return summary_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string engine_of(const RunSummary& summary) {
  return summary.provenance ? summary.provenance->value("engine_id", "") : "";
}
}  // namespace

RunDecision decide_run(const StudyRun& run, const std::string& out_dir, const std::string& engine_id, bool force) {
  const RunPaths paths = run_paths(out_dir, run.name);
  if (force) return {true, "--force"};
  if (!fs::exists(paths.summary))
    return {true, fs::exists(paths.h5) ? "interrupted before its summary was written" : "not run yet"};
  const auto read = read_summary(paths.summary);
  if (!read) return {true, "its summary is unreadable"};
  const RunSummary& summary = *read;
  const std::string scene = summary.scene_sha256.value_or("");
  const std::string engine = engine_of(summary);
  if (scene != run.scene_sha256)
    return {true, "scene changed (summary " + short_id(scene) + ", now " + short_id(run.scene_sha256) + ")"};
  if (engine != engine_id)
    return {true, "engine build changed (summary " + (engine.empty() ? std::string("has none") : short_id(engine)) +
                      ", this build " + short_id(engine_id) + ")"};
  for (const auto& p : {paths.h5, paths.xmf})
    if (!fs::exists(p)) return {true, "output " + p + " is missing"};
  return {false, "up to date (scene " + short_id(scene) + ", engine " + short_id(engine) + ")"};
}

RunDecision decide_render(const StudyRun& run, const std::string& out_dir) {
  const RunPaths paths = run_paths(out_dir, run.name);
  const auto missing = [&](const std::string& why) {
    return RunDecision{true, why + "; --render-only draws finished runs only: run the study without it"};
  };
  for (const auto& p : {paths.summary, paths.h5, paths.xmf})
    if (!fs::exists(p)) return missing("output " + p + " is missing");
  const auto read = read_summary(paths.summary);
  if (!read) return missing("its summary is unreadable");
  const RunSummary& summary = *read;
  const std::string engine = engine_of(summary);
  const std::string drawn = "drawn as it is (engine " + (engine.empty() ? std::string("not recorded") : short_id(engine)) + ")";
  if (summary.scene_sha256.value_or("") == run.scene_sha256) return {false, drawn};
  if (!summary.scene) return missing("its summary records another scene and not the scene itself");
  try {
    if (scene_sha256(load_scene_json(*summary.scene, {})) == run.scene_sha256)
      return {false, drawn + ", its recorded scene with this build's defaults for keys it predates"};
  } catch (const InputError& e) {
    return missing(std::string("its recorded scene does not load in this build (") + e.what() + ")");
  }
  return missing("scene changed (summary " + short_id(summary.scene_sha256.value_or("")) + ", now " + short_id(run.scene_sha256) + ")");
}

}  // namespace brittle
