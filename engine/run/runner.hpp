#pragma once
// `brittle run`: one scene from t = 0 to its end, with every output it asks for.
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace brittle {

struct RunOptions {
  std::string out_dir = ".";
  int threads = 0;     // 0: OpenMP's default (OMP_NUM_THREADS or all cores)
  bool quiet = false;  // no progress line
  bool force = false;  // overwrite existing outputs
};

// Runs the scene and writes DIR/NAME.h5, DIR/NAME.xmf and DIR/NAME.summary.json (each
// appears only when complete). Returns the summary.
nlohmann::json run_scene(const LoadedScene& scene, const RunOptions& options);

// The files a run writes.
struct RunPaths {
  std::string h5, xmf, summary;
};
RunPaths run_paths(const std::string& out_dir, const std::string& name);

}  // namespace brittle
