#pragma once
// conventions.preset = authors_code: the value of every key the preset sets (docs/authors-code-conventions.md). A key
// the scene gives explicitly keeps its own value.
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace brittle {

inline const std::vector<std::pair<std::string, nlohmann::json>>& authors_code_preset() {
  static const std::vector<std::pair<std::string, nlohmann::json>> keys = {
      {"conventions.node_placement", "vertex"},  {"conventions.partial_volume", "linear"},
      {"conventions.micromodulus", "authors"},   {"conventions.edge_rows", "unbreakable"},
      {"conventions.damage_pair", "max_damage"}, {"conventions.damage_update", "in_loop"},
      {"precrack.counts_as_damage", true}};
  return keys;
}

}  // namespace brittle
