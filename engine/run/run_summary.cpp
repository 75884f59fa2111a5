#include "run/run_summary.hpp"

#include <type_traits>

namespace brittle {
namespace {

using json = nlohmann::json;

template <class T>
void put(json& j, const char* key, const std::optional<T>& value) {
  if (value) j[key] = *value;
}

// A number the run could not compute (NaN) is written as null: read back as nullopt.
template <class T>
void take(const json& j, const char* key, std::optional<T>& value) {
  if (!j.contains(key)) return;
  if constexpr (std::is_same_v<T, double>)
    if (j.at(key).is_null()) return;
  value = j.at(key).get<T>();
}

}  // namespace

json summary_to_json(const RunSummary& s) {
  json j = json::object();
  put(j, "name", s.name);
  put(j, "description", s.description);
  put(j, "scene_sha256", s.scene_sha256);
  put(j, "scalar", s.scalar);
  put(j, "order", s.order);
  put(j, "accumulator", s.accumulator);
  put(j, "frame", s.frame);
  put(j, "kernel", s.kernel);
  put(j, "fracture_model", s.fracture_model);
  put(j, "break_before_force", s.break_before_force);
  put(j, "nx", s.nx);
  put(j, "ny", s.ny);
  put(j, "steps", s.steps);
  put(j, "end_time", s.end_time);
  put(j, "bonds", s.bonds);
  put(j, "broken_bonds", s.broken_bonds);
  put(j, "threads", s.threads);
  put(j, "ranks", s.ranks);
  put(j, "loop_seconds", s.loop_seconds);
  put(j, "wall_seconds", s.wall_seconds);
  if (const auto& c = s.communication) {
    j["communication_seconds"] = {{"halo", c->halo_seconds}, {"gather", c->gather_seconds}, {"samples", c->sample_seconds}};
    j["rank_rows"] = {{"moves", c->row_moves}, {"last_starts", c->rank_rows}};
    if (!c->state_nodes.empty()) {
      j["rank_rows"]["state_nodes"] = c->state_nodes;
      j["rank_rows"]["largest_state_nodes"] = c->largest_state_nodes;
    }
    j["plate_gathers"] = c->plate_gathers;
  }
  put(j, "ns_per_bond_update", s.ns_per_bond_update);
  put(j, "state_sha256", s.state_sha256);
  put(j, "derived", s.derived);
  put(j, "scene", s.scene);
  put(j, "provenance", s.provenance);
  put(j, "preload", s.preload);
  put(j, "mirror_pair", s.mirror_pair);
  j["mirror_damage_first_difference"] = s.mirror_damage_first_difference ? json(*s.mirror_damage_first_difference) : json(nullptr);
  put(j, "crack", s.crack);
  put(j, "energies", s.energies);
  return j;
}

RunSummary summary_from_json(const json& j) {
  RunSummary s;
  take(j, "name", s.name);
  take(j, "description", s.description);
  take(j, "scene_sha256", s.scene_sha256);
  take(j, "scalar", s.scalar);
  take(j, "order", s.order);
  take(j, "accumulator", s.accumulator);
  take(j, "frame", s.frame);
  take(j, "kernel", s.kernel);
  take(j, "fracture_model", s.fracture_model);
  take(j, "break_before_force", s.break_before_force);
  take(j, "nx", s.nx);
  take(j, "ny", s.ny);
  take(j, "steps", s.steps);
  take(j, "end_time", s.end_time);
  take(j, "bonds", s.bonds);
  take(j, "broken_bonds", s.broken_bonds);
  take(j, "threads", s.threads);
  take(j, "ranks", s.ranks);
  take(j, "loop_seconds", s.loop_seconds);
  take(j, "wall_seconds", s.wall_seconds);
  if (j.contains("communication_seconds") && j.contains("rank_rows")) {
    const json &seconds = j.at("communication_seconds"), &rows = j.at("rank_rows");
    s.communication = RunSummary::Communication{seconds.at("halo").get<double>(), seconds.at("gather").get<double>(),
                                                seconds.value("samples", 0.0), rows.at("moves").get<std::int64_t>(), j.value("plate_gathers", std::int64_t(0)),
                                                rows.at("last_starts").get<std::vector<int>>(),
                                                rows.value("state_nodes", std::vector<std::int64_t>()),
                                                rows.value("largest_state_nodes", std::vector<std::int64_t>())};
  }
  take(j, "ns_per_bond_update", s.ns_per_bond_update);
  take(j, "state_sha256", s.state_sha256);
  take(j, "derived", s.derived);
  take(j, "scene", s.scene);
  take(j, "provenance", s.provenance);
  take(j, "preload", s.preload);
  take(j, "mirror_pair", s.mirror_pair);
  take(j, "mirror_damage_first_difference", s.mirror_damage_first_difference);
  take(j, "crack", s.crack);
  take(j, "energies", s.energies);
  return s;
}

}  // namespace brittle
