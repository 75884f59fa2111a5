#include "study/up_to_date.hpp"

#include "run/runner.hpp"

#include <filesystem>
#include <fstream>

namespace brittle {
namespace fs = std::filesystem;

namespace {
std::string short_id(const std::string& id) { return id.substr(0, 12); }
}  // namespace

RunDecision decide_run(const StudyRun& run, const std::string& out_dir, const std::string& engine_id, bool force) {
  const RunPaths paths = run_paths(out_dir, run.name);
  if (force) return {true, "--force"};
  if (!fs::exists(paths.summary))
    return {true, fs::exists(paths.h5) ? "interrupted before its summary was written" : "not run yet"};
  nlohmann::json summary;
  try {
    std::ifstream in(paths.summary);
    summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return {true, "its summary is unreadable"};
  }
  const std::string scene = summary.value("scene_sha256", "");
  const std::string engine = summary.contains("provenance") ? summary["provenance"].value("engine_id", "") : "";
  if (scene != run.scene_sha256)
    return {true, "scene changed (summary " + short_id(scene) + ", now " + short_id(run.scene_sha256) + ")"};
  if (engine != engine_id)
    return {true, "engine build changed (summary " + (engine.empty() ? std::string("has none") : short_id(engine)) +
                      ", this build " + short_id(engine_id) + ")"};
  for (const auto& p : {paths.h5, paths.xmf})
    if (!fs::exists(p)) return {true, "output " + p + " is missing"};
  return {false, "up to date (scene " + short_id(scene) + ", engine " + short_id(engine) + ")"};
}

}  // namespace brittle
