#pragma once
// What a run has recorded so far: the time series and the field snapshots, kept in memory in
// the run's scalar type until the outputs are written (so a checkpoint can carry them too),
// and the lossless JSON form of the series that a checkpoint stores.
#include "io/hdf5_file.hpp"
#include "observers/crack_tracker.hpp"
#include "observers/energies.hpp"
#include "observers/mirror_probe.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace brittle {

struct CrackSample {
  double time = 0;
  CrackState state;
};

struct RunSeries {
  std::vector<MirrorSample> mirror;
  std::vector<EnergySample> energies;
  std::vector<CrackSample> crack;
};

// The crack tracker's damage field, stored next to `damage` only when pre-cut bonds count as
// damage (kernel/force_kernel.hpp, damage_excluding_precrack).
inline constexpr const char* kTrackedDamageField = "damage_excluding_precrack";

template <class S> struct SnapshotField {
  std::string name;            // damage, displacement, velocity, energy_density, kTrackedDamageField
  std::vector<S> data;
  std::vector<hsize_t> dims;   // (ny, nx) or (ny, nx, 2)
};

template <class S> struct SnapshotRecord {
  double time = 0;
  std::int64_t step = 0;
  std::vector<SnapshotField<S>> fields;
};

template <class S> struct Recording {
  RunSeries series;
  std::vector<SnapshotRecord<S>> snapshots;
};

// Lossless JSON form of everything recorded (doubles round-trip exactly), for checkpoints.
nlohmann::json series_to_json(const RunSeries& series);
RunSeries series_from_json(const nlohmann::json& j);  // throws nlohmann::json::exception if malformed

}  // namespace brittle
