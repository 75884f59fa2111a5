#pragma once
// The fast bond loop: the reference kernel's arithmetic (reference_kernel.hpp), bit for bit,
// on the uniform grid's stencil. It is composed of parts, each in its own file:
//
//   stencil_geometry.hpp  the stencil, x, y and |xi| as rows
//   bond_state.hpp        which bonds are intact (at both ends), damage, broken energy, breaks
//   schedule.hpp          what runs where: thread bands, column tiles, rebalancing
//   row_plan.hpp          a row's family order as pointers, the ring buffers between rows
//   pack_loop.hpp         one pack from geometry to force: stretch, fracture test, sums
//   energy_density.hpp    the strain energy density on the same plans
//
// Why its bits are the reference's is said where each part does its share: the per-bond
// arithmetic in pack_loop.hpp, the thread and tile splits in schedule.hpp, the order of the
// broken energies in bond_state.hpp.
#include "kernel/bond_state.hpp"
#include "kernel/energy_density.hpp"
#include "kernel/force_kernel.hpp"
#include "kernel/pack_loop.hpp"
#include "kernel/row_plan.hpp"
#include "kernel/schedule.hpp"
#include "kernel/simd.hpp"
#include "kernel/stencil_geometry.hpp"
#include "model/fracture_effects.hpp"

#include <omp.h>

#include <stdexcept>
#include <vector>

namespace brittle {

template <class S, class Acc> class FastKernel final : public ForceKernel<S> {
  using P = simd::Pack<S>;
  static constexpr int W = P::width;

 public:
  FastKernel(const KernelSetup& setup, const Grid<S>& grid, const LawConstants<S>& law)
      : geo_(make_stencil_geometry<S>(grid, setup.horizon_factor, W)), law_(law), threads_(setup.threads),
        bonds_(checked(geo_), setup.precrack, law), planner_(geo_, setup.order), schedule_(geo_, W) {}
  FastKernel(const FastKernel&) = delete;  // the parts refer to geo_
  FastKernel& operator=(const FastKernel&) = delete;

  void accelerations(const S* ux, const S* uy, const S* by, S* ax, S* ay) override {
    if (law_.numerics.stretch == StretchForm::Stable) accelerations_in<StretchForm::Stable>(ux, uy, by, ax, ay);
    else accelerations_in<StretchForm::Difference>(ux, uy, by, ax, ay);
  }

  void damage(std::vector<S>& out) const override { bonds_.damage(out, threads_); }
  void damage_excluding_precrack(std::vector<S>& out) const override { bonds_.damage_excluding_precrack(out, threads_); }
  void damage_of_nodes(std::vector<S>& out, std::int64_t begin, std::int64_t end, bool excluding_precrack) const override {
    bonds_.damage_of_nodes(out, begin, end, excluding_precrack, threads_);
  }
  std::int64_t bond_entries() const override { return bonds_.entries(); }
  std::int64_t broken_bonds() const override { return bonds_.broken_bonds(); }
  void energy_density(const S* ux, const S* uy, std::vector<Wide<S>>& out) const override {
    energy_density_(geo_, bonds_, planner_, schedule_, law_.c_volume, law_.numerics.stretch, threads_, ux, uy,
                    this->state_first_node(), out);
  }
  Wide<S> broken_bond_energy() const override { return bonds_.broken_bond_energy(); }
  Wide<S> broken_bond_energy_of_nodes(std::int64_t begin, std::int64_t end) const override {
    return bonds_.broken_bond_energy_of_nodes(begin, end);
  }
  std::int64_t broken_bond_ends_of_nodes(std::int64_t begin, std::int64_t end) const override {
    return bonds_.broken_bond_ends_of_nodes(begin, end);
  }
  void append_bond_state(std::vector<std::uint8_t>& bytes) const override { bonds_.append_canonical(bytes); }
  std::vector<S> broken_energy_per_node() const override { return bonds_.broken_energy_per_node(); }
  void restore_bond_state(const std::vector<std::uint8_t>& bits, const std::vector<S>& broken_energy) override {
    bonds_.restore_canonical(bits, broken_energy);
  }
  void set_rounding_clock(const RoundingClock& clock) override { clock_ = clock; }
  bool set_rows(int first, int end) override {
    schedule_.set_rows(first, end);
    return true;
  }
  std::vector<typename ForceKernel<S>::NodeBytes> bond_arrays(bool partners_read) override {
    return bonds_.arrays(partners_read);
  }

  // For tests: the schedule (bands, tiles), and whether the loops read |xi| as 16-bit steps
  // (stencil_geometry.hpp) with a way to make them read the scalar rows instead, the fallback
  // for grids whose steps do not fit.
  Schedule& schedule() { return schedule_; }
  bool reads_length_steps() const { return P::has_length_steps && geo_.steps_exact; }
  void read_lengths_as_scalars() { geo_.steps_exact = false; }

 private:
  // The schema allows horizon factors up to 8 (98 forward slots, four words of bond bits), so
  // a wider stencil is a caller's error, not a user's.
  static const StencilGeometry<S>& checked(const StencilGeometry<S>& geo) {
    if ((geo.half + 31) / 32 > kMaxBondWords) throw std::logic_error("fast kernel: more than 128 forward slots");
    return geo;
  }

  template <StretchForm F> void accelerations_in(const S* ux, const S* uy, const S* by, S* ax, S* ay) {
    switch (law_.fracture.model) {
      case FractureModel::None: run<NoFracture, false, F>(ux, uy, by, ax, ay); break;
      case FractureModel::Constant:
        if (law_.fracture.break_before_force) run<ConstantCritical, true, F>(ux, uy, by, ax, ay);
        else run<ConstantCritical, false, F>(ux, uy, by, ax, ay);
        break;
      case FractureModel::DamageDependent:
        if (law_.fracture.break_before_force) run<DamageDependentCritical, true, F>(ux, uy, by, ax, ay);
        else run<DamageDependentCritical, false, F>(ux, uy, by, ax, ay);
        break;
    }
  }

  template <class Effect, bool BreakFirst, StretchForm F> void run(const S* ux, const S* uy, const S* by, S* ax, S* ay) {
    const int threads = schedule_.threads_for(threads_);
    if (int(scratch_.size()) < threads) scratch_.resize(threads);
    schedule_.fit(threads);
    int team = threads;
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      if (t == 0) team = nt;  // fewer than asked inside another parallel region: the static split
      ThreadScratch<S>& sc = scratch_[t];
      if (sc.ring.size() != planner_.ring_size()) sc.ring.assign(planner_.ring_size(), S(0));  // padding stays zero
      sc.events.clear();
      const double start = omp_get_wtime();
      run_band<Effect, BreakFirst, F>(sc, schedule_.band_first(t, nt), schedule_.band_end(t, nt), ux, uy, by, ax, ay);
      schedule_.seconds(t) = omp_get_wtime() - start;
    }
    if constexpr (Effect::breaks) {
      for (const ThreadScratch<S>& sc : scratch_) bonds_.queue_breaks(sc.events);
      bonds_.apply_breaks();
    }
    schedule_.rebalance(team);
  }

  // Band [j0, j1): its rows bottom to top, once per column tile.
  template <class Effect, bool BreakFirst, StretchForm F>
  void run_band(ThreadScratch<S>& sc, int j0, int j1, const S* ux, const S* uy, const S* by, S* ax, S* ay) {
    PackLoop<S, Acc, F> loop(geo_, bonds_, planner_, schedule_, law_, clock_);
    const std::int64_t u_first = this->state_first_node();
    const typename PackLoop<S, Acc, F>::Constants k = loop.constants(u_first);
    if (sc.plans_j0 != j0 || sc.plans_j1 != j1 || sc.plans_ux != ux || sc.plans_uy != uy || sc.plans_u_first != u_first ||
        sc.plans_ring != sc.ring.data()) {
      sc.plans.resize(j1 - j0);
      for (int j = j0; j < j1; ++j) planner_.plan_row(sc.plans[j - j0], sc, j, j0, ux, uy, u_first, bonds_.critical());
      sc.plans_j0 = j0, sc.plans_j1 = j1, sc.plans_ux = ux, sc.plans_uy = uy, sc.plans_u_first = u_first;
      sc.plans_ring = sc.ring.data();
    }
    const int tile = schedule_.tile_blocks();
    for (int b0 = 0; b0 < geo_.blocks; b0 += tile) {
      const int b1 = std::min(b0 + tile, geo_.blocks);
      for (int j = j0; j < j1; ++j) {
        const RowPlan<S>& plan = sc.plans[j - j0];
        if (schedule_.interior_pack(b0)) loop.template same_row_ahead<Effect, BreakFirst, true>(sc, plan, j, j1, b0, ux, uy, k);
        else loop.template same_row_ahead<Effect, BreakFirst, false>(sc, plan, j, j1, b0, ux, uy, k);
        for (int block = b0; block < b1; ++block) {
          if (block + 1 < b1) {
            if (schedule_.interior_pack(block + 1))
              loop.template same_row_ahead<Effect, BreakFirst, true>(sc, plan, j, j1, block + 1, ux, uy, k);
            else loop.template same_row_ahead<Effect, BreakFirst, false>(sc, plan, j, j1, block + 1, ux, uy, k);
          }
          const int edge = schedule_.tile_edge(block, tile);
          const std::vector<TermRun>& runs = edge < 0 ? plan.runs : plan.edge_runs[edge];
          if (schedule_.interior_pack(block))
            loop.template sum_pack<Effect, BreakFirst, true>(sc, plan, runs, j, j1, block, ux, uy, by, ax, ay, k);
          else loop.template sum_pack<Effect, BreakFirst, false>(sc, plan, runs, j, j1, block, ux, uy, by, ax, ay, k);
        }
      }
    }
  }

  StencilGeometry<S> geo_;
  LawConstants<S> law_;
  int threads_;  // KernelSetup::threads
  BondState<S> bonds_;
  RowPlanner<S> planner_;
  Schedule schedule_;
  std::vector<ThreadScratch<S>> scratch_;           // per thread
  RoundingClock clock_;                             // this evaluation's (stochastic rounding only)
  mutable EnergyDensity<S> energy_density_;         // its per-thread buffers (energy_density is const)
};

}  // namespace brittle
