#pragma once
// run_typed<S, Acc>: the body of `brittle run` for one arithmetic; included only by
// run/instantiate.cpp, which dispatches the scene's run-time choice to it.
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "io/checkpoint.hpp"
#include "io/progress.hpp"
#include "run/engine.hpp"
#include "run/interrupt.hpp"
#include "run/memory_limit.hpp"
#include "run/recorder.hpp"
#include "run/runner.hpp"
#include "run/write_outputs.hpp"
#include "scene/derived.hpp"
#include "scene/rank_memory.hpp"


#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

namespace brittle {

// One row's share of the stability check: whether its u and v are finite, and its sums of
// |v|^2 and b . u (the kinetic energy and the work of the loads, without their constant factors).
template <class S> struct StabilityShare {
  Wide<S> kinetic{0}, work{0};
  char finite = 1;
};

template <class S>
std::vector<StabilityShare<S>> stability_shares(const GridShape& g, int first, int end, const State<S>& st,
                                                const NodeField<S>& body_force_y, int threads) {
  using W = Wide<S>;
  return row_shares<StabilityShare<S>>(g.ny, first, end, g.nx, [&](int j) {
    StabilityShare<S> s;
    const std::int64_t begin = g.index(0, j), stop = begin + g.nx;
    for (const auto* field : {&st.ux, &st.uy, &st.vx, &st.vy})
      for (std::int64_t n = begin; n < stop; ++n)
        if (!(abs((*field)[n]) <= std::numeric_limits<S>::max())) s.finite = 0;
    for (std::int64_t n = begin; n < stop; ++n) {
      s.kinetic += W(st.vx[n]) * W(st.vx[n]) + W(st.vy[n]) * W(st.vy[n]);
      s.work += W(body_force_y[n]) * W(st.uy[n]);
    }
    return s;
  }, threads);
}

// Energy can only come from the loads: kinetic + elastic + broken-bond energy = work of the
// loads, all terms >= 0, so the kinetic energy never exceeds that work (Velocity-Verlet's
// bounded truncation error aside: (h^2/8) sum m |a|^2, at most the potential energy below the
// stability bound). A kinetic energy ten times the work means the integration is unstable,
// even while every value is still finite. Summed by rows, combined in row order, so the
// decision is the same for any thread count and any split into ranks. Empty if stable, else
// what went wrong.
template <class S> std::string instability_of(const std::vector<StabilityShare<S>>& rows, const S& density, const S& volume) {
  using W = Wide<S>;
  W kinetic(0), work(0);
  for (const StabilityShare<S>& s : rows) {
    if (!s.finite) return "the state became non-finite";
    kinetic += s.kinetic;
    work += s.work;
  }
  kinetic *= W(0.5) * W(density);
  const W bound = W(10) * (work > W(0) ? work : W(0));
  if (kinetic * W(volume) > bound * W(volume) + W(1e-30)) return "the kinetic energy exceeded ten times the work of the loads";
  return "";
}

// The latest usable checkpoint of DIR/NAME for this run (read_first_usable_checkpoint), with one
// warning line naming the files passed over and why.
template <class S>
Checkpoint<S> load_usable_checkpoint(const std::string& dir_and_name, const CheckpointIdentity& id, const GridShape& g,
                                     std::int64_t bond_bytes, std::int64_t total_steps, bool warn = true) {
  std::string skipped;
  Checkpoint<S> cp = read_first_usable_checkpoint(
      dir_and_name,
      [&](const std::string& path) {
        Checkpoint<S> c = read_checkpoint<S>(path, id, g.nx, g.ny, bond_bytes, total_steps);
        if (c.build != id.build)
          throw CheckpointError("written by a different build (" + c.build +
                                "); resume with that build, or rerun from the start");
        return c;
      },
      &skipped);
  if (warn && !skipped.empty())
    std::fprintf(stderr, "brittle: warning: resuming from an older checkpoint; %s\n", skipped.c_str());
  return cp;
}

// About how many bytes NAME.h5 will take: its plate-sized datasets (scene/rank_memory.hpp) and
// 1 MiB for the rest (metadata, the scene, the series).
inline std::uint64_t output_bytes_estimate(const Scene& scene, const Derived& d) {
  return std::uint64_t(rank_memory(scene, d, 1).output_file) + (1u << 20);
}

// Write failures (a full disk, a file-size limit) are problems of the output directory.
template <class F> auto writing_outputs(const std::string& dir, F&& write) {
  try {
    return write();
  } catch (const RunFailure& e) {
    throw InputError("--out", "cannot write the outputs in '" + dir + "' (is it full?): " + e.what());
  }
}

// Before a run, on rank 0: an output directory that takes the run's files, with the stale
// partial files of an earlier run gone and nothing overwritten without --force.
template <class S>
void prepare_out_dir(const Scene& scene, const Derived& derived, const RunOptions& options, const RunPaths& paths,
                     const std::string& dir_and_name) {
  ensure_writable_directory(options.out_dir, "--out");
  ensure_free_space(options.out_dir, output_bytes_estimate(scene, derived), "--out");
  remove_stale_partials(options.out_dir, scene.name);
  if (!options.force)
    for (const auto& p : {paths.h5, paths.xmf, paths.summary})
      if (std::filesystem::exists(p)) throw InputError("--out", "'" + p + "' exists; pass --force to overwrite it");
  // A signal writes a checkpoint in any run, and a finished run removes its checkpoints: both
  // need the two names free for files.
  const auto cps = checkpoint_paths(dir_and_name);
  for (const auto& p : {cps.latest, cps.previous})
    if (std::filesystem::exists(p) && !std::filesystem::is_regular_file(p))
      throw InputError("--out", "'" + p + "' is not a file; the run's checkpoints are written there: move it away");
}

// The engine and the recording at this step, for a checkpoint.
template <class S, class Acc>
Checkpoint<S> checkpoint_of(const Engine<S, Acc>& engine, const Recording<S>& rec, double loop_seconds) {
  Checkpoint<S> cp;
  cp.step = engine.steps_done();
  cp.loop_seconds = loop_seconds;
  cp.state = engine.state();
  cp.complementary_work = engine.complementary_work_per_node();
  engine.kernel().append_bond_state(cp.bond_bits);
  cp.broken_energy = engine.kernel().broken_energy_per_node();
  cp.recording = rec;
  return cp;
}

// A complete run's checkpoints have done their job.
inline void remove_checkpoints(const std::string& dir_and_name) {
  const auto cps = checkpoint_paths(dir_and_name);
  std::filesystem::remove(cps.latest);
  std::filesystem::remove(cps.previous);
}

// The engine and the recording as the checkpoint left them.
template <class S, class Acc> void resume_from(Engine<S, Acc>& engine, Recording<S>& rec, Checkpoint<S>&& cp) {
  try {
    engine.kernel().restore_bond_state(cp.bond_bits, cp.broken_energy);
  } catch (const std::invalid_argument& e) {
    throw InputError("--resume", std::string("checkpoint bond state does not fit the scene: ") + e.what());
  }
  engine.restore(std::move(cp.state), cp.step, std::move(cp.complementary_work));
  rec = std::move(cp.recording);
}

// Throws RunFailure, on every rank of a split run, if the state at `step` is non-finite or its
// kinetic energy unbounded. Every rank checks its own rows; rank 0 decides from every row's share.
template <class S, class Acc>
void check_stable(const Engine<S, Acc>& engine, const Derived& derived, std::int64_t step, double dt, Communicator& processes) {
  const GridShape& g = engine.grid().shape;
  const auto own = engine.own_rows();
  auto shares = stability_shares(g, own.first, own.end, engine.state(), engine.body_force(), engine.threads());
  engine.row_shares_to_root(shares);
  on_root(processes, [&] {
    const std::string problem = instability_of(shares, engine.law().density, engine.law().volume);
    if (problem.empty()) return;
    std::ostringstream msg;
    msg << problem << " by step " << step << " (t = " << step * dt * 1e6 << " us): the integration is unstable (time step "
        << dt << " s, stability bound " << derived.stable_time_step << " s). No output was written.";
    throw RunFailure(msg.str());
  });
}

// x of the main tip at the last crack sample (NaN before there is one): the progress line's.
template <class S> double leading_tip_x(const Recording<S>& rec) {
  const auto& crack = rec.series.crack;
  return crack.empty() || crack.back().state.tips.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                          : crack.back().state.tips.front().x;
}

// The timing of a finished run but its wall time.
template <class S, class Acc>
RunTiming run_timing(const Engine<S, Acc>& engine, int threads, int ranks, double loop_seconds) {
  RunTiming timing;
  timing.loop_seconds = loop_seconds;
  timing.threads = team_size(threads);
  timing.ranks = ranks;
  const auto& c = engine.communication();
  timing.communication = {c.halo_seconds, c.gather_seconds, c.sample_seconds, c.row_moves, c.plate_gathers, engine.rank_rows(),
                          {}, {}};
  if (Communicator* comm = engine.communicator()) {  // a collective: every rank of a split run comes here
    for (const double n : comm->gather_all(double(engine.state().nodes())))
      timing.communication.state_nodes.push_back(std::int64_t(n));  // exact: below 2^53
    for (const double n : comm->gather_all(double(c.largest_state_nodes)))
      timing.communication.largest_state_nodes.push_back(std::int64_t(n));
  }
  return timing;
}

template <class S, class Acc> nlohmann::json run_typed(const LoadedScene& loaded, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  const Scene& scene = loaded.scene;
  const Derived derived = derive(scene);
  const RunPaths paths = run_paths(options.out_dir, scene.name);
  const std::string dir_and_name = (std::filesystem::path(options.out_dir) / scene.name).string();

  Communicator& processes = options.processes ? *options.processes : world();
  const bool root = processes.rank() == 0;
  check_memory_fits(scene, derived, processes);  // before any file is written
  on_root(processes, [&] { prepare_out_dir<S>(scene, derived, options, paths, dir_and_name); });  // rank 0 alone writes
  Engine<S, Acc> engine(scene, options.threads, &processes);
  Recorder<S, Acc> recorder(scene, derived, engine);
  Recording<S> rec;
  const CheckpointIdentity id{loaded.resolved, scalar_name<S>(), current_build_identity()};
  const std::int64_t total_steps = recorder.schedule().total_steps;
  const std::int64_t bond_bytes = derived.nodes * ((derived.stencil_size + 7) / 8);
  double earlier_loop_seconds = 0;
  if (options.resume) {
    Checkpoint<S> cp = load_usable_checkpoint<S>(dir_and_name, id, engine.grid().shape, bond_bytes, total_steps, root);
    earlier_loop_seconds = cp.loop_seconds;
    resume_from(engine, rec, std::move(cp));
  } else {
    if (engine.communicator() && recorder.needs_plate(0)) engine.synchronize(Engine<S, Acc>::Gather::Samples);
    recorder.record(0, rec);
  }
  auto save = [&](double loop_seconds) {
    on_root(processes, [&] {
      const Checkpoint<S> cp = checkpoint_of(engine, rec, loop_seconds);
      writing_outputs(options.out_dir, [&] { write_checkpoint(checkpoint_paths(dir_and_name), id, cp); });
    });
  };

  const double dt = scene.numerics.time_step;
  Progress progress(scene.name, total_steps, dt, !options.quiet && root);
  InterruptGuard interrupts;
  constexpr std::int64_t kFiniteCheckEvery = 20;  // an unstable run grows geometrically; 20 steps catch it early
  std::int64_t broken_bonds = 0;  // for the progress line: as of the last check
  // The count is a collective on a split run, so whether to count is decided once, the same on
  // every rank: whether rank 0 shows the line (the other ranks of a study run quiet).
  const bool count_broken_bonds = scene.has_fracture() && processes.any(root && !options.quiet);
  const auto loop_start = Clock::now();
  auto loop_seconds = [&]() { return earlier_loop_seconds + std::chrono::duration<double>(Clock::now() - loop_start).count(); };
  while (engine.steps_done() < total_steps) {
    engine.step();
    const std::int64_t step = engine.steps_done();
    const bool check_due = step % kFiniteCheckEvery == 0 || step == total_steps;
    const bool checkpoint_due = step < total_steps && options.checkpoint_every > 0 && step % options.checkpoint_every == 0;
    bool interrupted = InterruptGuard::requested();
    if (engine.communicator()) {  // split over ranks: rank 0 gets the whole plate to save it or take a snapshot
      interrupted = check_due && engine.communicator()->any(interrupted);
      const bool saving = checkpoint_due || interrupted || step == total_steps;
      if (saving || recorder.needs_plate(step))
        engine.synchronize(saving ? Engine<S, Acc>::Gather::Everything : Engine<S, Acc>::Gather::Samples);
    }
    if (check_due) {
      check_stable(engine, derived, step, dt, processes);
      if (count_broken_bonds) broken_bonds = engine.broken_bonds();  // at the check, which every rank reaches
    }
    recorder.record(step, rec);
    if (progress.due(step)) progress.show(step, broken_bonds, leading_tip_x(rec));
    if (checkpoint_due) save(loop_seconds());
    if (step < total_steps && interrupted) {
      save(loop_seconds());
      progress.finish();
      throw RunInterrupted("stopped by signal " + std::to_string(InterruptGuard::signal_number()) + " at step " +
                           std::to_string(step) + "; checkpoint written; continue with: brittle run --resume " +
                           dir_and_name);
    }
  }
  progress.finish();

  RunTiming timing = run_timing(engine, options.threads, processes.size(), loop_seconds());
  timing.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  nlohmann::json summary;
  on_root(processes, [&] {
    summary = writing_outputs(options.out_dir,
                              [&] { return write_run_outputs(paths, loaded, derived, engine, recorder, rec, timing); });
  });
  if (root && (options.checkpoint_every > 0 || options.resume)) remove_checkpoints(dir_and_name);
  return summary;
}

}  // namespace brittle
