#pragma once
// The recorder: samples what the schedule asks for into a Recording (io/recording.hpp).
#include "io/recording.hpp"
#include "run/engine.hpp"
#include "run/output_schedule.hpp"
#include "run/run_series.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace brittle {

template <class S> std::vector<double> as_double(const std::vector<S>& v) {
  std::vector<double> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = to_double(v[i]);
  return out;
}
// A double field is already double: no field-sized copy (callers pass fields that outlive the call).
inline const std::vector<double>& as_double(const std::vector<double>& v) { return v; }

template <class S> std::vector<S> interleave(const std::vector<S>& x, const std::vector<S>& y) {
  std::vector<S> out(2 * x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    out[2 * i] = x[i];
    out[2 * i + 1] = y[i];
  }
  return out;
}

// Records whatever the schedule asks for at `step` (called after the step is taken).
template <class S, class Acc> class Recorder {
 public:
  Recorder(const Scene& scene, const Derived& derived, Engine<S, Acc>& engine)
      : scene_(scene), engine_(engine), schedule_(make_schedule(scene, derived)),
        probe_a_(engine.grid().shape.nearest(scene.outputs.mirror_pair.a)),
        probe_b_(engine.grid().shape.nearest(scene.outputs.mirror_pair.b)),
        crack_options_{scene.outputs.crack.damage_threshold, scene.outputs.crack.min_branch_length, derived.delta} {}

  const RunSchedule& schedule() const { return schedule_; }
  int probe_a() const { return probe_a_; }
  int probe_b() const { return probe_b_; }

  // Whether record(step) samples anything, and whether it needs the plate on rank 0
  // (Engine::synchronize): only a snapshot does.
  bool due(std::int64_t step) const {
    return schedule_.mirror(step) || schedule_.energies(step) || schedule_.crack(step) || schedule_.snapshot(step);
  }
  bool needs_plate(std::int64_t step) const { return schedule_.snapshot(step); }

  // Called on every rank of a split run. Each rank computes its own rows' shares of the energies
  // and mirror measures and its own damaged nodes, and rank 0 combines them in row order
  // (Engine::row_shares_to_root): the same bits as one process, and no rank receives the plate. A
  // snapshot is rank 0's, from the plate synchronize() gave it.
  void record(std::int64_t step, Recording<S>& rec) {
    const bool energies = schedule_.energies(step), snapshot = schedule_.snapshot(step);
    const bool mirror = schedule_.mirror(step), crack = schedule_.crack(step);
    if (!energies && !snapshot && !mirror && !crack) return;
    const bool root = !engine_.communicator() || engine_.communicator()->rank() == 0;
    const double t = double(step) * scene_.numerics.time_step;
    const GridShape& g = engine_.grid().shape;
    const auto& st = engine_.state();
    const auto own = engine_.own_rows();
    const std::int64_t first_node = std::int64_t(own.first) * g.nx, end_node = std::int64_t(own.end) * g.nx;
    const bool density_in_snapshot = snapshot && scene_.wants_field(Field::EnergyDensity);
    if (energies || density_in_snapshot) engine_.energy_density(density_, density_in_snapshot);
    if (energies) {
      const EnergyFields<S> fields{st, engine_.body_force(), engine_.law(), engine_.kernel(), density_,
                                   engine_.complementary_work_per_node()};
      auto shares = energy_shares<S>(g, own.first, own.end, fields, engine_.threads());
      engine_.row_shares_to_root(shares);
      if (root) rec.series.energies.push_back(energies_from_shares(t, shares, engine_.initial_complementary_work()));
    }
    // The mirror probe, the crack tracker and a snapshot often fall on the same step (all
    // every 0.5 us by default): the damage of this rank's rows is computed once for all of them.
    // A snapshot's damage on a split run's rank 0 is the plate's, from the bonds synchronize()
    // gave it, which holds its own rows' too.
    const bool damage_in_snapshot = snapshot && scene_.wants_field(Field::Damage);
    if (damage_in_snapshot && root && engine_.communicator()) engine_.kernel().damage(damage_);
    else if (mirror || crack || damage_in_snapshot) engine_.kernel().damage_of_nodes(damage_, first_node, end_node, false);
    if (mirror) {
      const MirrorImages<S> images = engine_.exchange_mirror_rows(damage_);
      auto shares = mirror_shares(g, own.first, own.end, st, damage_, images, engine_.threads());
      struct Probe {
        S uy_a, uy_b;
      };
      std::vector<Probe> probe(std::size_t(g.ny), Probe{S(0), S(0)});  // the probe's values, in their owners' rows
      for (int j = own.first; j < own.end; ++j) {
        if (g.row(probe_a_) == j) probe[std::size_t(j)].uy_a = st.uy[probe_a_];
        if (g.row(probe_b_) == j) probe[std::size_t(j)].uy_b = st.uy[probe_b_];
      }
      engine_.row_shares_to_root(shares);
      engine_.row_shares_to_root(probe);
      if (root)
        rec.series.mirror.push_back(mirror_sample_of(t, probe[std::size_t(g.row(probe_a_))].uy_a,
                                                     probe[std::size_t(g.row(probe_b_))].uy_b, shares));
    }
    if (crack) {
      std::vector<int> damaged;  // this rank's nodes at or above the threshold, in index order
      const std::vector<S>& field = own_crack_damage(first_node, end_node);
      for (std::int64_t n = first_node; n < end_node; ++n)
        if (to_double(field[n]) >= crack_options_.threshold) damaged.push_back(int(n));
      if (engine_.communicator()) {
        const std::string all =
            engine_.bytes_to_root(std::string(reinterpret_cast<const char*>(damaged.data()), damaged.size() * sizeof(int)));
        damaged.resize(all.size() / sizeof(int));
        if (!all.empty()) std::memcpy(damaged.data(), all.data(), all.size());
      }
      if (root) rec.series.crack.push_back({t, find_crack(g, damage_field_of(g, damaged), crack_options_)});
    }
    if (snapshot && root) rec.snapshots.push_back(snapshot_of(t, step));
  }

  // What the crack tracker reads of nodes [first, end): the damage, but without the pre-cut bonds
  // when they count as damage (else the two rows along the pre-crack start at D = 20/48, above
  // the threshold, and the tracker takes the pre-crack for crack). With constant s_crit,
  // counting them changes no bit of the state, so the tracker then sees what it sees without
  // them. damage_ already holds the damage of these nodes.
  const std::vector<S>& own_crack_damage(std::int64_t first, std::int64_t end) {
    if (!scene_.precrack.counts_as_damage) return damage_;
    engine_.kernel().damage_of_nodes(crack_damage_, first, end, true);
    return crack_damage_;
  }

 private:
  SnapshotRecord<S> snapshot_of(double t, std::int64_t step) {
    const GridShape& g = engine_.grid().shape;
    const std::vector<hsize_t> plane{hsize_t(g.ny), hsize_t(g.nx)}, vectors{hsize_t(g.ny), hsize_t(g.nx), 2};
    const auto& st = engine_.state();
    SnapshotRecord<S> snap{t, step, {}};
    if (scene_.wants_field(Field::Damage)) {
      snap.fields.push_back({"damage", damage_, plane});
      // The study reads the crack from snapshots too (study/run_outputs.cpp): the tracker's field.
      if (scene_.precrack.counts_as_damage) {
        engine_.kernel().damage_excluding_precrack(crack_damage_);
        snap.fields.push_back({kTrackedDamageField, crack_damage_, plane});
      }
    }
    if (scene_.wants_field(Field::Displacement)) snap.fields.push_back({"displacement", interleave(st.ux.values(), st.uy.values()), vectors});
    if (scene_.wants_field(Field::Velocity)) snap.fields.push_back({"velocity", interleave(st.vx.values(), st.vy.values()), vectors});
    if (scene_.wants_field(Field::EnergyDensity)) {  // record() computed it
      std::vector<S> narrow(density_.size());
      for (size_t n = 0; n < density_.size(); ++n) narrow[n] = S(density_[n]);
      snap.fields.push_back({"energy_density", narrow, plane});
    }
    return snap;
  }

  const Scene& scene_;
  Engine<S, Acc>& engine_;
  RunSchedule schedule_;
  int probe_a_, probe_b_;
  CrackOptions crack_options_;
  std::vector<S> damage_;        // this rank's rows (and their mirror images); the plate for a snapshot
  std::vector<S> crack_damage_;  // the same without the pre-cut bonds (precrack.counts_as_damage)
  std::vector<Wide<S>> density_;  // the energy density of this step's samples
};

}  // namespace brittle
