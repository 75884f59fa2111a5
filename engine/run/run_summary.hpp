#pragma once
// NAME.summary.json as one type: the run writes it last (its presence marks a complete run) and
// the study reads it back. The run's own numbers are typed fields; the sections other modules
// write whole (derived quantities, the resolved scene, provenance, the preload, the mirror-pair,
// crack and energy series) stay their JSON, spelled by the modules that write them.
// A summary from an older build may lack any key: reading leaves such a field empty (nullopt),
// and each reader decides what an absent value means.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace brittle {

struct RunSummary {
  std::optional<std::string> name, description, scene_sha256;
  std::optional<std::string> scalar, order, accumulator, frame, kernel, fracture_model;
  std::optional<bool> break_before_force;
  std::optional<int> nx, ny;
  std::optional<std::int64_t> steps;
  std::optional<double> end_time;  // s: steps x dt
  std::optional<std::int64_t> bonds, broken_bonds;
  std::optional<int> threads, ranks;
  std::optional<double> loop_seconds;  // stepping only (all sessions of a resumed run)
  std::optional<double> wall_seconds;  // the last invocation, set up to outputs

  // Only in runs on more than one rank: rank 0's seconds in the halo exchanges and the gathers,
  // and how the ranks' rows moved (how often, the last split's first rows).
  struct Communication {
    double halo_seconds = 0, gather_seconds = 0;
    double sample_seconds = 0;  // the checks' and samples' exchanges (mirror rows, per-row results), without the gathers
    std::int64_t row_moves = 0;
    std::int64_t plate_gathers = 0;  // how often rank 0 received the plate (snapshots, checkpoints, the end)
    std::vector<int> rank_rows;
    // Per rank: the nodes its engine arrays (u, v, a, the body force, C) held at the end, and
    // at most during the run (rank 0 holds the plate; the others their rows and halo rows).
    std::vector<std::int64_t> state_nodes, largest_state_nodes;
  };
  std::optional<Communication> communication;

  std::optional<double> ns_per_bond_update;
  std::optional<std::string> state_sha256;
  // First mirror-pair sample time with mirror-asymmetric damage; the file holds null when there
  // is none (an older summary may not hold the key: nullopt too).
  std::optional<double> mirror_damage_first_difference;

  // The sections written whole by other modules.
  std::optional<nlohmann::json> derived, scene, provenance, preload, mirror_pair, crack, energies;
};

// The summary as the file holds it (dumped with two-space indent and a final newline).
nlohmann::json summary_to_json(const RunSummary& summary);
// Throws nlohmann::json::exception on a key of the wrong type.
RunSummary summary_from_json(const nlohmann::json& json);

}  // namespace brittle
