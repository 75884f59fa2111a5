#include "fuzz/fuzz_targets.hpp"

#include "core/errors.hpp"
#include "io/checkpoint.hpp"
#include "scene/derived.hpp"
#include "scene/scene.hpp"
#include "study/study_file.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace brittle::fuzz {

int scene_target(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Split off trailing override lines: "\n--set KEY=VALUE".
  std::string document = text;
  Overrides overrides;
  const std::string marker = "\n--set ";
  if (const auto first = text.find(marker); first != std::string::npos) {
    document = text.substr(0, first);
    std::size_t at = first;
    while (at != std::string::npos) {
      const auto next = text.find(marker, at + 1);
      const std::string line = text.substr(at + marker.size(), next == std::string::npos ? std::string::npos : next - at - marker.size());
      try {
        overrides.push_back(parse_override(line));
      } catch (const InputError&) {
        return 0;
      }
      at = next;
    }
  }
  try {
    const LoadedScene loaded = load_scene_text(document, "fuzz input", overrides);
    // Accepted: what follows from it must be computable (bounded: the schema caps the grid).
    if (loaded.scene.grid.nx * std::int64_t(loaded.scene.grid.ny) <= 200000) derive(loaded.scene);
    (void)loaded.resolved.dump();
  } catch (const InputError&) {
  }
  return 0;
}

const char* const kCheckpointScenes[2] = {
    R"({"name": "fuzzcp", "grid": {"nx": 14, "ny": 10},
  "loading": {"traction": 4e7}, "time": {"end": 2.5e-7},
  "outputs": {"snapshots": [1e-7, 2.5e-7], "fields": ["damage", "displacement"], "energies": {"every": 5e-8}}})",
    R"({"name": "fuzzcp", "grid": {"nx": 14, "ny": 10},
  "loading": {"mode": "preloaded", "traction": 4e7, "preload_fraction": 0.5, "rise_time": 1e-7}, "time": {"end": 2.5e-7},
  "outputs": {"snapshots": [2.5e-7], "fields": ["damage", "velocity"], "energies": {"every": 5e-8}}})"};

namespace {

// What reading a checkpoint of one of kCheckpointScenes expects.
struct CheckpointCase {
  LoadedScene scene;
  Derived derived;
  CheckpointIdentity id;
};

CheckpointCase checkpoint_case(const char* scene_text) {
  LoadedScene scene = load_scene_json(nlohmann::json::parse(scene_text), {});
  const Derived derived = derive(scene.scene);
  const CheckpointIdentity id{scene.resolved, "double", "fuzz"};
  return {std::move(scene), derived, id};
}

}  // namespace

int checkpoint_target(const std::uint8_t* data, std::size_t size) {
  static const CheckpointCase cases[2] = {checkpoint_case(kCheckpointScenes[0]), checkpoint_case(kCheckpointScenes[1])};
  static const std::string path = [] {
    char name[] = "/tmp/brittle-fuzz-checkpoint-XXXXXX";
    const int fd = mkstemp(name);
    if (fd >= 0) close(fd);
    return std::string(name);
  }();
  for (int sealed = 0; sealed < 2; ++sealed) {
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    if (sealed) {
      if (size <= 512) return 0;
      reseal_checkpoint_for_fuzzing(path);
    }
    for (const CheckpointCase& c : cases) {
      const Scene::Grid& grid = c.scene.scene.grid;
      const std::int64_t bond_bytes = c.derived.nodes * ((c.derived.stencil_size + 7) / 8);
      try {
        (void)read_checkpoint<double>(path, c.id, grid.nx, grid.ny, bond_bytes, c.derived.steps);
      } catch (const CheckpointError&) {
      }
    }
  }
  return 0;
}

int study_target(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  // A private copy of the repository's layout: TMP/studies/fuzz.json beside links to the real
  // studies/scenes and reference/, so the study's relative paths resolve as in studies/.
  static const fs::path study_path = [] {
    char name[] = "/tmp/brittle-fuzz-study-XXXXXX";
    const fs::path root = mkdtemp(name) ? fs::path(name) : fs::temp_directory_path() / "brittle-fuzz-study";
    const fs::path source(BRITTLE_SOURCE_DIR);
    std::error_code ignored;
    fs::create_directories(root / "studies", ignored);
    fs::create_directory_symlink(source / "studies" / "scenes", root / "studies" / "scenes", ignored);
    fs::create_directory_symlink(source / "reference", root / "reference", ignored);
    return root / "studies" / "fuzz.json";
  }();
  {
    std::ofstream out(study_path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    (void)load_study(study_path.string(), {});
  } catch (const InputError&) {
  }
  return 0;
}

Target target_by_name(const std::string& name) {
  if (name == "scene") return scene_target;
  if (name == "checkpoint") return checkpoint_target;
  if (name == "study") return study_target;
  return nullptr;
}

}  // namespace brittle::fuzz
