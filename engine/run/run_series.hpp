#pragma once
// The time series a run records (mirror pair, energies, crack) and how they are written:
// as datasets in NAME.h5 and as the summary's JSON sections.
#include "io/hdf5_file.hpp"
#include "io/recording.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace brittle {

nlohmann::json mirror_json(const RunSeries& series, const GridShape& grid, int probe_a, int probe_b);
// The first mirror-pair sample at which the damage fields of mirror nodes differ; none if never.
std::optional<double> mirror_damage_first_difference(const RunSeries& series);
// `persistence_radius`: a branch point counts from the first sample after which one lies
// within this distance of it at every later sample.
nlohmann::json crack_json(const RunSeries& series, const Scene::Outputs::Crack& options, double persistence_radius);
nlohmann::json energies_json(const RunSeries& series);
void write_series(H5File& file, const RunSeries& series);

// Tip speed (m/s) from path lengths sampled at `times`: the increment per time, then a moving
// average over a window of `smoothing` seconds centred on each sample.
std::vector<double> tip_speed(const std::vector<double>& times, const std::vector<double>& path_length, double smoothing);

}  // namespace brittle
