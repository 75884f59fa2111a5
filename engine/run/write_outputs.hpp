#pragma once
// The end of a run: NAME.h5 (scene, provenance, grid, snapshots, series), NAME.xmf and, last,
// NAME.summary.json — each written under a temporary name and renamed when complete.
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/provenance.hpp"
#include "io/state_hash.hpp"
#include "io/xdmf.hpp"
#include "run/recorder.hpp"
#include "run/run_summary.hpp"
#include "run/runner.hpp"
#include "run/scene_hash.hpp"
#include "scene/derived.hpp"

#include <filesystem>

namespace brittle {

struct RunTiming {
  double loop_seconds = 0;  // stepping only (all sessions of a resumed run)
  double wall_seconds = 0;  // this invocation, set up to outputs
  int threads = 0;
  int ranks = 1;  // processes (MPI ranks), each with `threads` threads
  // ranks > 1: rank 0's wall time in the halo exchanges (waits for the other ranks included) and
  // in the gathers to rank 0 (Engine::Communication), how often the ranks' rows moved toward the
  // faster ranks, and the last split
  RunSummary::Communication communication;
};

template <class S, class Acc>
RunSummary run_summary(const LoadedScene& loaded, const Derived& derived, const Engine<S, Acc>& engine,
                       const Recorder<S, Acc>& recorder, const Recording<S>& rec, const RunTiming& timing) {
  const Scene& scene = loaded.scene;
  const GridShape& g = engine.grid().shape;
  const std::int64_t steps = engine.steps_done(), bonds = engine.bond_entries();
  RunSummary s;
  s.name = scene.name;
  s.description = scene.description;
  s.scene_sha256 = scene_sha256(loaded);
  s.scalar = scalar_name<S>();
  s.order = order_name(scene.numerics.order);
  s.accumulator = accumulator_name(Acc::kind);
  s.frame = frame_name(scene.grid.frame);
  s.kernel = kernel_name(scene.numerics.kernel);
  s.fracture_model = fracture_model_name(scene.fracture.model);
  s.break_before_force = scene.fracture.break_before_force;
  s.nx = g.nx;
  s.ny = g.ny;
  s.steps = steps;
  s.end_time = double(steps) * scene.numerics.time_step;
  s.bonds = bonds;
  s.broken_bonds = engine.kernel().broken_bonds();
  s.threads = timing.threads;
  s.ranks = timing.ranks;
  s.loop_seconds = timing.loop_seconds;
  s.wall_seconds = timing.wall_seconds;
  if (timing.ranks > 1)
    s.communication = timing.communication;
  s.ns_per_bond_update = steps > 0 && bonds > 0 ? timing.loop_seconds * 1e9 / (double(steps) * double(bonds)) : 0.0;
  s.state_sha256 = state_sha256(engine.state(), engine.kernel());
  s.derived = derived_json(derived);
  s.scene = loaded.resolved;
  s.provenance = build_provenance();
  if (engine.preload()) s.preload = preload_summary_json(*engine.preload(), preload_solver_settings());
  s.mirror_pair = mirror_json(rec.series, g, recorder.probe_a(), recorder.probe_b());
  s.mirror_damage_first_difference = mirror_damage_first_difference(rec.series);
  if (scene.has_fracture()) s.crack = crack_json(rec.series, scene.outputs.crack, 2 * derived.delta);
  if (recorder.schedule().energy_every) s.energies = energies_json(rec.series);
  return s;
}

template <class S, class Acc>
void write_h5(const std::string& path, const RunSummary& summary, const Engine<S, Acc>& engine,
              const Recording<S>& rec, std::vector<XdmfSnapshot>& xdmf) {
  H5File file(path, H5File::Mode::Create);
  const GridShape& g = engine.grid().shape;
  file.attribute("/", "name", *summary.name);
  file.attribute("/", "scene", summary.scene->dump());
  file.attribute("/", "derived", summary.derived->dump());
  file.attribute("/", "provenance", summary.provenance->dump());
  for (auto it = summary.provenance->begin(); it != summary.provenance->end(); ++it)
    file.attribute("/", it.key(), it->is_string() ? it->template get<std::string>() : it->dump());
  file.attribute("/", "scalar", *summary.scalar);
  file.attribute("/", "accumulator", *summary.accumulator);
  file.attribute("/", "order", *summary.order);
  file.attribute("/", "frame", *summary.frame);
  file.attribute("/", "kernel", *summary.kernel);
  file.attribute("/", "state_sha256", *summary.state_sha256);
  file.attribute("/", "threads", std::int64_t(*summary.threads));
  file.attribute("/", "ranks", std::int64_t(*summary.ranks));
  const std::vector<hsize_t> plane{hsize_t(g.ny), hsize_t(g.nx)};
  const std::vector<double> x = as_double(engine.grid().x), y = as_double(engine.grid().y);
  file.write("/grid/x", x, plane);
  file.write("/grid/y", y, plane);
  file.write("/grid/x_native", engine.grid().x, plane);
  file.write("/grid/y_native", engine.grid().y, plane);
  const std::vector<hsize_t> xyz{hsize_t(g.ny), hsize_t(g.nx), 3};
  std::vector<double> points;
  for (size_t n = 0; n < x.size(); ++n) points.insert(points.end(), {x[n], y[n], 0.0});
  file.write(xdmf_geometry_dataset(), points, xyz);
  constexpr bool wide = sizeof(S) > sizeof(double);  // viewers cannot read long double or binary128
  for (size_t k = 0; k < rec.snapshots.size(); ++k) {
    const auto& snap = rec.snapshots[k];
    const std::string group = "/snapshots/" + std::to_string(k);
    file.write<std::int64_t>(group + "/step", {snap.step}, {1});
    file.write<double>(group + "/time", {snap.time}, {1});
    XdmfSnapshot view{snap.time, {}};
    for (const auto& f : snap.fields) {
      const std::string dataset = group + "/" + f.name;
      file.write(dataset, f.data, f.dims);
      if constexpr (wide) file.write(dataset + "_f64", as_double(f.data), f.dims);
      const int precision = int(std::min(sizeof(S), sizeof(double)));
      if (f.dims.size() == 3) {  // a vector: viewers get an (x, y, 0) copy in a type they read
        if constexpr (wide) file.write(dataset + "_xyz", with_zero_z(as_double(f.data)), xyz);
        else file.write(dataset + "_xyz", with_zero_z(f.data), xyz);
        view.fields.push_back({f.name, dataset + "_xyz", 3, precision});
      } else {
        view.fields.push_back({f.name, dataset + (wide ? "_f64" : ""), 1, precision});
      }
    }
    xdmf.push_back(view);
  }
  write_series(file, rec.series);
  file.save(path);
}

template <class S, class Acc>
nlohmann::json write_run_outputs(const RunPaths& paths, const LoadedScene& loaded, const Derived& derived,
                                 const Engine<S, Acc>& engine, const Recorder<S, Acc>& recorder, const Recording<S>& rec,
                                 const RunTiming& timing) {
  const RunSummary summary = run_summary(loaded, derived, engine, recorder, rec, timing);
  std::vector<XdmfSnapshot> xdmf;
  PendingFile h5(paths.h5);
  write_h5(h5.temp_path(), summary, engine, rec, xdmf);
  h5.commit();
  const GridShape& g = engine.grid().shape;
  write_file_atomically(paths.xmf, xdmf_document(std::filesystem::path(paths.h5).filename().string(), g.nx, g.ny, xdmf));
  const nlohmann::json json = summary_to_json(summary);
  write_file_atomically(paths.summary, json.dump(2) + "\n");  // last: its presence marks a complete run
  return json;
}

}  // namespace brittle
