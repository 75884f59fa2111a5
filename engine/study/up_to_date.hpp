#pragma once
// Whether a study run must (re)run. A run is complete when its summary exists: `brittle run`
// writes NAME.summary.json last and atomically, so an interrupted run has none. A complete run
// is up to date when its summary records the same resolved scene (scene_sha256) and the same
// engine build (provenance.engine_id, see cmake/build_info.cmake) and its other outputs exist.
#include "study/study_file.hpp"

#include <string>

namespace brittle {

struct RunDecision {
  bool run = true;
  std::string reason;  // for the log: why it runs, or why it is skipped
};

RunDecision decide_run(const StudyRun& run, const std::string& out_dir, const std::string& engine_id, bool force);

// For `brittle study --render-only`: whether the finished outputs of `run` can be drawn as they
// are, whatever engine build wrote them (each page's provenance table names it). They can if
// the summary's scene is this run's scene: the same scene_sha256, or, for a summary written
// before a scene key was added, its recorded scene resolved by this build (the new keys at
// their defaults) has this run's hash. Not `run` in the decision means: draw it as it is.
RunDecision decide_render(const StudyRun& run, const std::string& out_dir);

}  // namespace brittle
