#pragma once
// The recorder: samples what the schedule asks for into a Recording (io/recording.hpp).
#include "io/recording.hpp"
#include "run/engine.hpp"
#include "run/output_schedule.hpp"
#include "run/run_series.hpp"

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
  Recorder(const Scene& scene, const Derived& derived, const Engine<S, Acc>& engine)
      : scene_(scene), engine_(engine), schedule_(make_schedule(scene, derived)),
        probe_a_(engine.grid().shape.nearest(scene.outputs.mirror_pair.a)),
        probe_b_(engine.grid().shape.nearest(scene.outputs.mirror_pair.b)),
        crack_options_{scene.outputs.crack.damage_threshold, scene.outputs.crack.min_branch_length, derived.delta} {}

  const RunSchedule& schedule() const { return schedule_; }
  int probe_a() const { return probe_a_; }
  int probe_b() const { return probe_b_; }

  // Whether record(step) samples anything.
  bool due(std::int64_t step) const {
    return schedule_.mirror(step) || schedule_.energies(step) || schedule_.crack(step) || schedule_.snapshot(step);
  }

  // Called on every rank of a split run: each computes its rows' energy density (the one
  // sample that costs a bond sweep) and rank 0, which holds the whole plate
  // (Engine::synchronize), samples the rest.
  void record(std::int64_t step, Recording<S>& rec) {
    const bool energies = schedule_.energies(step), snapshot = schedule_.snapshot(step);
    if (energies || (snapshot && scene_.wants_field(Field::EnergyDensity))) engine_.energy_density(density_);
    if (engine_.communicator() && engine_.communicator()->rank() != 0) return;
    const double t = double(step) * scene_.numerics.time_step;
    const GridShape& g = engine_.grid().shape;
    const auto& st = engine_.state();
    // The mirror probe, the crack tracker and a snapshot often fall on the same step (all
    // every 0.5 us by default): the damage field is computed once for all of them.
    bool have_damage = false;
    auto damage = [&]() -> const std::vector<S>& {
      if (!have_damage) engine_.kernel().damage(damage_);  // per node, no reduction
      have_damage = true;
      return damage_;
    };
    if (schedule_.mirror(step)) rec.series.mirror.push_back(sample_mirror(t, probe_a_, probe_b_, g, st, damage(), engine_.threads()));
    if (energies)
      rec.series.energies.push_back(
          energies_of(t, st, engine_.body_force(), engine_.law(), engine_.kernel(), density_, engine_.complementary_work()));
    if (schedule_.crack(step)) rec.series.crack.push_back({t, find_crack(g, as_double(crack_damage(damage)), crack_options_)});
    if (snapshot) rec.snapshots.push_back(snapshot_of(t, step, damage));
  }

  // What the crack tracker reads: the damage, but without the pre-cut bonds when they count as
  // damage (else the two rows along the pre-crack start at D = 20/48, above the threshold, and
  // the tracker takes the pre-crack for crack). With constant s_crit, counting them changes no
  // bit of the state, so the tracker then sees what it sees without them.
  template <class DamageField> const std::vector<S>& crack_damage(DamageField& damage) {
    if (!scene_.precrack.counts_as_damage) return damage();
    engine_.kernel().damage_excluding_precrack(crack_damage_);
    return crack_damage_;
  }

 private:
  template <class DamageField> SnapshotRecord<S> snapshot_of(double t, std::int64_t step, DamageField& damage) {
    const GridShape& g = engine_.grid().shape;
    const std::vector<hsize_t> plane{hsize_t(g.ny), hsize_t(g.nx)}, vectors{hsize_t(g.ny), hsize_t(g.nx), 2};
    const auto& st = engine_.state();
    SnapshotRecord<S> snap{t, step, {}};
    if (scene_.wants_field(Field::Damage)) {
      snap.fields.push_back({"damage", damage(), plane});
      // The study reads the crack from snapshots too (study/run_outputs.cpp): the tracker's field.
      if (scene_.precrack.counts_as_damage) snap.fields.push_back({kTrackedDamageField, crack_damage(damage), plane});
    }
    if (scene_.wants_field(Field::Displacement)) snap.fields.push_back({"displacement", interleave(st.ux, st.uy), vectors});
    if (scene_.wants_field(Field::Velocity)) snap.fields.push_back({"velocity", interleave(st.vx, st.vy), vectors});
    if (scene_.wants_field(Field::EnergyDensity)) {  // record() computed it
      std::vector<S> narrow(density_.size());
      for (size_t n = 0; n < density_.size(); ++n) narrow[n] = S(density_[n]);
      snap.fields.push_back({"energy_density", narrow, plane});
    }
    return snap;
  }

  const Scene& scene_;
  const Engine<S, Acc>& engine_;
  RunSchedule schedule_;
  int probe_a_, probe_b_;
  CrackOptions crack_options_;
  std::vector<S> damage_;
  std::vector<S> crack_damage_;
  std::vector<Wide<S>> density_;  // the energy density of this step's samples
};

}  // namespace brittle
