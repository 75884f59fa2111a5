#include "study/run_outputs.hpp"

#include "core/errors.hpp"
#include "io/hdf5_file.hpp"
#include "io/recording.hpp"
#include "run/runner.hpp"
#include "study/same_sample_time.hpp"

#include <cmath>
#include <fstream>

namespace brittle {

RunOutputs::RunOutputs(const std::string& out_dir, const std::string& name) : name_(name) {
  const RunPaths paths = run_paths(out_dir, name);
  h5_ = paths.h5;
  summary_path_ = paths.summary;
  std::ifstream in(summary_path_);
  if (!in) throw RunFailure("run " + name + " has no summary " + summary_path_);
  try {
    summary_ = nlohmann::json::parse(in);
    typed_ = summary_from_json(summary_);
  } catch (const nlohmann::json::exception& e) {
    throw RunFailure("summary " + summary_path_ + " is malformed: " + e.what());
  }
}

GridShape RunOutputs::grid() const {
  GridShape g;
  if (!typed_.nx || !typed_.ny) throw RunFailure("summary " + summary_path_ + " has no grid size (nx, ny)");
  g.nx = *typed_.nx;
  g.ny = *typed_.ny;
  g.dx = summary_.at("derived").at("dx").get<double>();
  g.dy = summary_.at("derived").value("dy", 0.0);  // only vertex grids (conventions.node_placement = vertex) write it
  return g;
}

double RunOutputs::time_step() const { return summary_.at("scene").at("numerics").at("time_step").get<double>(); }
double RunOutputs::horizon() const { return summary_.at("derived").at("delta").get<double>(); }

CrackOptions RunOutputs::crack_options() const {
  const auto& crack = summary_.at("scene").at("outputs").at("crack");
  return {crack.at("damage_threshold").get<double>(), crack.at("min_branch_length").get<double>(), horizon()};
}

std::vector<double> RunOutputs::snapshot_times() const {
  return summary_.at("scene").at("outputs").at("snapshots").get<std::vector<double>>();
}

std::optional<int> RunOutputs::snapshot_index(double time) const {
  // The run numbers its snapshots 0, 1, ... in time order, as the resolved scene lists them.
  const auto times = snapshot_times();
  for (size_t k = 0; k < times.size(); ++k)
    if (same_sample_time(times[k], time, time_step())) return int(k);
  return std::nullopt;
}

std::vector<double> RunOutputs::field(const std::string& field, double time) const {
  const auto k = snapshot_index(time);
  if (!k) throw RunFailure("run " + name_ + " has no snapshot at t = " + std::to_string(time * 1e6) + " us");
  const H5File file(h5_, H5File::Mode::ReadOnly);
  const std::string group = "/snapshots/" + std::to_string(*k);
  const double stored = file.read<double>(group + "/time").at(0);
  if (!same_sample_time(stored, time, time_step()))
    throw RunFailure(h5_ + ": snapshot " + std::to_string(*k) + " is at another time than its scene says");
  // Wider-than-double runs also store a double copy (`_f64`); narrower ones convert on reading.
  const std::string wide = group + "/" + field + "_f64";
  const std::string path = file.exists(wide) ? wide : group + "/" + field;
  if (!file.exists(path)) throw RunFailure(h5_ + " has no field " + field + " at t = " + std::to_string(time * 1e6) + " us");
  return file.read<double>(path);
}

const CrackState& RunOutputs::crack_at(double time) const {
  auto it = cracks_.find(time);
  if (it == cracks_.end()) it = cracks_.emplace(time, find_crack(grid(), tracked_damage(time), crack_options())).first;
  return it->second;
}

std::vector<double> RunOutputs::tracked_damage(double time) const {
  const bool counts_precrack = summary_.at("scene").at("precrack").value("counts_as_damage", false);
  return field(counts_precrack ? kTrackedDamageField : "damage", time);
}

}  // namespace brittle
