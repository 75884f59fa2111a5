#pragma once
// run_typed<S, Acc>: the body of `brittle run` for one arithmetic; included only by
// run/instantiate.cpp, which dispatches the scene's run-time choice to it.
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/progress.hpp"
#include "io/provenance.hpp"
#include "io/sha256.hpp"
#include "io/state_hash.hpp"
#include "io/xdmf.hpp"
#include "observers/crack_tracker.hpp"
#include "observers/energies.hpp"
#include "observers/mirror_probe.hpp"
#include "run/engine.hpp"
#include "run/run_series.hpp"
#include "run/runner.hpp"
#include "scene/derived.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

namespace brittle {

template <class S> bool state_is_finite(const State<S>& st) {
  for (const auto* field : {&st.ux, &st.uy, &st.vx, &st.vy})
    for (const S& v : *field)
      if (!(abs(v) <= std::numeric_limits<S>::max())) return false;
  return true;
}

template <class S> std::vector<double> as_double(const std::vector<S>& v) {
  std::vector<double> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = to_double(v[i]);
  return out;
}

template <class S> std::vector<S> interleave(const std::vector<S>& x, const std::vector<S>& y) {
  std::vector<S> out(2 * x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    out[2 * i] = x[i];
    out[2 * i + 1] = y[i];
  }
  return out;
}

// Writes one field of a snapshot in the run's type; for types wider than double also a double
// copy (`_f64`) for viewers, which cannot read long double or binary128.
template <class S>
void write_field(H5File& file, const std::string& group, const std::string& name, const std::vector<S>& data,
                 std::vector<hsize_t> dims, int components, XdmfSnapshot& xdmf) {
  file.write(group + "/" + name, data, dims);
  constexpr bool wide = sizeof(S) > sizeof(double);
  if constexpr (wide) file.write(group + "/" + name + "_f64", as_double(data), dims);
  xdmf.fields.push_back({name, group + "/" + name + (wide ? "_f64" : ""), components, int(std::min(sizeof(S), sizeof(double)))});
}

template <class S, class Acc> nlohmann::json run_typed(const LoadedScene& loaded, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  const Scene& scene = loaded.scene;
  const Derived derived = derive(scene);
  const RunPaths paths = run_paths(options.out_dir, scene.name);

  ensure_writable_directory(options.out_dir, "--out");
  if (!options.force)
    for (const auto& p : {paths.h5, paths.xmf, paths.summary})
      if (std::filesystem::exists(p))
        throw InputError("--out", "'" + p + "' exists; pass --force to overwrite it");
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();

  PendingFile h5_out(paths.h5);
  auto file = std::make_unique<H5File>(h5_out.temp_path(), H5File::Mode::Create);

  Engine<S, Acc> engine(scene);
  const GridShape& g = engine.grid().shape;
  const double dt = scene.numerics.time_step;
  const std::int64_t total_steps = derived.steps;

  const nlohmann::json provenance = build_provenance();
  file->attribute("/", "name", scene.name);
  file->attribute("/", "scene", loaded.resolved.dump());
  file->attribute("/", "derived", derived_json(derived).dump());
  file->attribute("/", "provenance", provenance.dump());
  for (auto it = provenance.begin(); it != provenance.end(); ++it)
    file->attribute("/", it.key(), it->is_string() ? it->template get<std::string>() : it->dump());
  file->attribute("/", "scalar", std::string(ScalarTraits<S>::name));
  file->attribute("/", "accumulator", std::string(Acc::name));
  file->attribute("/", "order", std::string(order_name(scene.numerics.order)));
  file->attribute("/", "frame", std::string(frame_name(scene.grid.frame)));
  file->attribute("/", "kernel", std::string(kernel_name(scene.numerics.kernel)));
  file->attribute("/", "threads", std::int64_t(threads));
  const std::vector<hsize_t> plane{hsize_t(g.ny), hsize_t(g.nx)};
  const std::vector<hsize_t> vectors{hsize_t(g.ny), hsize_t(g.nx), 2};
  file->write("/grid/x", as_double(engine.grid().x), plane);
  file->write("/grid/y", as_double(engine.grid().y), plane);
  file->write("/grid/x_native", engine.grid().x, plane);
  file->write("/grid/y_native", engine.grid().y, plane);

  // What to record, and when (every output time is a whole number of steps: the schema checks).
  const auto& out = scene.outputs;
  std::set<std::int64_t> snapshot_steps;
  for (double t : out.snapshots) snapshot_steps.insert(step_of(t, dt));
  std::set<std::int64_t> mirror_steps;
  if (out.mirror_pair.enabled) {
    const std::int64_t every = steps_between(out.mirror_pair.every, dt);
    for (std::int64_t s = every; s <= total_steps; s += every) mirror_steps.insert(s);
    for (double t : {5e-6, 10e-6, 30e-6, 40e-6}) {  // Table 1's times, whatever the interval
      const std::int64_t s = step_of(t, dt);
      if (s <= total_steps && std::abs(s * dt - t) < 1e-6 * dt) mirror_steps.insert(s);
    }
  }
  const std::int64_t crack_every = scene.has_fracture() ? steps_between(out.crack.every, dt) : 0;
  const std::int64_t energy_every = out.energies.every > 0 ? steps_between(out.energies.every, dt) : 0;
  const int probe_a = g.nearest(out.mirror_pair.a), probe_b = g.nearest(out.mirror_pair.b);
  CrackOptions crack_options{out.crack.damage_threshold, out.crack.min_branch_length, derived.delta};

  RunSeries series;
  std::vector<XdmfSnapshot> xdmf;
  std::vector<S> damage;
  auto crack_now = [&]() {
    engine.kernel().damage(damage);
    return find_crack(g, as_double(damage), crack_options);
  };
  auto record = [&](std::int64_t step) {
    const double t = double(step) * dt;
    if (mirror_steps.count(step)) series.mirror.push_back(sample_mirror(t, probe_a, probe_b, g, engine.state()));
    if (energy_every && step % energy_every == 0)
      series.energies.push_back(
          sample_energies(t, engine.state(), engine.body_force(), engine.law(), engine.kernel()));
    if (crack_every && step > 0 && step % crack_every == 0) series.crack.push_back({t, crack_now()});
    if (snapshot_steps.count(step)) {
      const std::string group = "/snapshots/" + std::to_string(xdmf.size());
      XdmfSnapshot snap{t, {}};
      file->write<std::int64_t>(group + "/step", {step}, {1});
      file->write<double>(group + "/time", {t}, {1});
      const auto& st = engine.state();
      if (scene.wants_field(Field::Damage)) {
        engine.kernel().damage(damage);
        write_field(*file, group, "damage", damage, plane, 1, snap);
      }
      if (scene.wants_field(Field::Displacement))
        write_field(*file, group, "displacement", interleave(st.ux, st.uy), vectors, 2, snap);
      if (scene.wants_field(Field::Velocity))
        write_field(*file, group, "velocity", interleave(st.vx, st.vy), vectors, 2, snap);
      if (scene.wants_field(Field::EnergyDensity)) {
        std::vector<Wide<S>> density;
        engine.kernel().energy_density(st.ux.data(), st.uy.data(), density);
        std::vector<S> narrow(density.size());
        for (size_t n = 0; n < density.size(); ++n) narrow[n] = S(density[n]);
        write_field(*file, group, "energy_density", narrow, plane, 1, snap);
      }
      xdmf.push_back(snap);
    }
  };

  Progress progress(scene.name, total_steps, dt, !options.quiet);
  constexpr std::int64_t kFiniteCheckEvery = 20;  // an unstable run grows geometrically; 20 steps catch it early
  record(0);
  const auto loop_start = Clock::now();
  while (engine.steps_done() < total_steps) {
    engine.step();
    const std::int64_t step = engine.steps_done();
    if ((step % kFiniteCheckEvery == 0 || step == total_steps) && !state_is_finite(engine.state())) {
      std::ostringstream msg;
      msg << "the state became non-finite by step " << step << " (t = " << step * dt * 1e6
          << " us); the time step " << dt << " s is probably unstable (bound " << derived.stable_time_step
          << " s). No output was written.";
      throw RunFailure(msg.str());
    }
    record(step);
    if (progress.due(step)) {
      const double tip_x = series.crack.empty() || series.crack.back().state.tips.empty()
                               ? std::numeric_limits<double>::quiet_NaN()
                               : series.crack.back().state.tips.front().x;
      progress.show(step, scene.has_fracture() ? engine.kernel().broken_bonds() : 0, tip_x);
    }
  }
  const double loop_seconds = std::chrono::duration<double>(Clock::now() - loop_start).count();
  progress.finish();

  nlohmann::json summary;
  summary["name"] = scene.name;
  summary["description"] = scene.description;
  summary["scene_sha256"] = sha256_hex(loaded.resolved.dump());
  summary["scalar"] = ScalarTraits<S>::name;
  summary["order"] = order_name(scene.numerics.order);
  summary["accumulator"] = Acc::name;
  summary["frame"] = frame_name(scene.grid.frame);
  summary["kernel"] = kernel_name(scene.numerics.kernel);
  summary["fracture_model"] = fracture_model_name(scene.fracture.model);
  summary["break_before_force"] = scene.fracture.break_before_force;
  summary["nx"] = g.nx;
  summary["ny"] = g.ny;
  summary["steps"] = total_steps;
  summary["end_time"] = double(total_steps) * dt;
  summary["bonds"] = engine.bond_entries();
  summary["broken_bonds"] = engine.kernel().broken_bonds();
  summary["threads"] = threads;
  summary["loop_seconds"] = loop_seconds;
  summary["ns_per_bond_update"] =
      total_steps > 0 && engine.bond_entries() > 0 ? loop_seconds * 1e9 / (double(total_steps) * double(engine.bond_entries())) : 0.0;
  summary["state_sha256"] = state_sha256(engine.state(), engine.kernel());
  summary["derived"] = derived_json(derived);
  summary["scene"] = loaded.resolved;
  summary["provenance"] = provenance;
  summary["mirror_pair"] = mirror_json(series, g, probe_a, probe_b);
  if (scene.has_fracture()) summary["crack"] = crack_json(series, out.crack, 2 * derived.delta);
  if (energy_every) summary["energies"] = energies_json(series);

  write_series(*file, series);
  file.reset();  // close before the rename
  h5_out.commit();
  write_file_atomically(paths.xmf, xdmf_document(std::filesystem::path(paths.h5).filename().string(), g.nx, g.ny, xdmf));
  summary["wall_seconds"] = std::chrono::duration<double>(Clock::now() - wall_start).count();
  write_file_atomically(paths.summary, summary.dump(2) + "\n");  // last: its presence marks a complete run
  return summary;
}

}  // namespace brittle
