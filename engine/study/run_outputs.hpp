#pragma once
// A finished run as the study runner reads it: its summary (NAME.summary.json) and, on demand,
// snapshot fields from NAME.h5, with the crack tracker applied to a damage snapshot.
#include "discretization/grid.hpp"
#include "observers/crack_tracker.hpp"
#include "run/run_summary.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace brittle {

class RunOutputs {
 public:
  // Reads DIR/NAME.summary.json; throws RunFailure if it is missing or malformed.
  RunOutputs(const std::string& out_dir, const std::string& name);

  const std::string& name() const { return name_; }
  const nlohmann::json& summary() const { return summary_; }
  // The same summary typed: its keys as the run wrote them (run/run_summary.hpp).
  const RunSummary& typed_summary() const { return typed_; }
  const std::string& h5_path() const { return h5_; }
  const std::string& summary_path() const { return summary_path_; }
  GridShape grid() const;
  double time_step() const;
  double horizon() const;  // delta, m
  CrackOptions crack_options() const;

  // Index of the snapshot taken at `time` (within a hundredth of a step), if there is one.
  std::optional<int> snapshot_index(double time) const;
  std::vector<double> snapshot_times() const;
  // A snapshot field as doubles (node order n = j nx + i); throws RunFailure if absent.
  std::vector<double> field(const std::string& field, double time) const;
  // The crack tracker on the damage snapshot at `time` (computed once, then cached).
  const CrackState& crack_at(double time) const;
  // The damage the tracker reads at `time`: without the pre-cut bonds if they count as damage.
  std::vector<double> tracked_damage(double time) const;

  // The run this one is measured against (the study's "reference" key), or null. The study
  // runner sets it once every run's outputs are loaded.
  const RunOutputs* reference() const { return reference_; }
  void set_reference(const RunOutputs* reference) { reference_ = reference; }
  // The same scene without fracture (the study's "elastic_twin" key), or null: what the run's
  // fields would be had no bond broken, so that the difference is what the crack did.
  const RunOutputs* elastic_twin() const { return elastic_twin_; }
  void set_elastic_twin(const RunOutputs* twin) { elastic_twin_ = twin; }

 private:
  std::string name_, h5_, summary_path_;
  nlohmann::json summary_;
  RunSummary typed_;
  mutable std::map<double, CrackState> cracks_;
  const RunOutputs* reference_ = nullptr;
  const RunOutputs* elastic_twin_ = nullptr;
};

}  // namespace brittle
