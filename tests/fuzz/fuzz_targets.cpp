#include "fuzz/fuzz_targets.hpp"

#include "core/errors.hpp"
#include "scene/derived.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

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
  const auto doc = nlohmann::json::parse(document, nullptr, false);
  if (doc.is_discarded()) return 0;
  try {
    const LoadedScene loaded = load_scene_json(doc, overrides);
    // Accepted: what follows from it must be computable (bounded: the schema caps the grid).
    if (loaded.scene.grid.nx * std::int64_t(loaded.scene.grid.ny) <= 200000) derive(loaded.scene);
    (void)loaded.resolved.dump();
  } catch (const InputError&) {
  }
  return 0;
}

Target target_by_name(const std::string& name) {
  if (name == "scene") return scene_target;
  return nullptr;
}

}  // namespace brittle::fuzz
