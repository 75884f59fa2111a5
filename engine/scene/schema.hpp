#pragma once
// The scene schema: one row per key. The same table validates scenes, fills in defaults,
// accepts --set overrides, suggests the nearest key for a typo and prints the README's key list.
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace brittle {

enum class ValueKind { Integer, Number, Boolean, String, Choice, NumberList, ChoiceList, Point };

struct KeySpec {
  std::string path;             // dotted key, e.g. "grid.nx"
  ValueKind kind;
  nlohmann::json default_value; // null: required
  std::string allowed;          // human-readable allowed range, used in messages and docs
  std::vector<std::string> choices;  // for Choice / ChoiceList
  double min = 0, max = 0;      // for Integer / Number / NumberList items
  bool min_inclusive = true, max_inclusive = true;
  bool has_min = false, has_max = false;
  std::string doc;
  std::function<void(Scene&, const nlohmann::json&)> apply;
};

const std::vector<KeySpec>& scene_schema();
const KeySpec* find_key(const std::string& path);
// The known key closest to `path` (edit distance), for "did you mean" messages.
std::string nearest_key(const std::string& path, const std::vector<std::string>& known);

// Markdown table of every key (type, default, allowed values, meaning) for the README.
std::string schema_markdown();

}  // namespace brittle
