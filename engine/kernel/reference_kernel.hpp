#pragma once
// The reference bond loop: the straightforward gather over full bond lists, one entry per
// bond end, everything stored per entry. It is the definition of the arithmetic; the fast
// kernel must reproduce its bits, and tests compare the two.
#include "discretization/family.hpp"
#include "kernel/bond_conventions.hpp"
#include "core/parallel.hpp"
#include "core/single_precision.hpp"
#include "core/summation.hpp"
#include "kernel/force_kernel.hpp"
#include "model/bond_law.hpp"
#include "model/fracture_effects.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace brittle {

template <class S, class Acc> class ReferenceKernel final : public ForceKernel<S> {
 public:
  // `threads`: KernelSetup::threads (the family holds the rest of the set-up). `conventions`:
  // the authors' code's choices (docs/authors-code-conventions.md); the default is the paper's reading.
  // `row_nodes`: nodes per grid row, which a split into rows needs (set_rows); 0 for a kernel
  // that is never split.
  ReferenceKernel(Family<S> family, const LawConstants<S>& law, int threads = 0, BondConventions<S> conventions = {},
                  int row_nodes = 0)
      : family_(std::move(family)), law_(law), threads_(threads), row_nodes_(row_nodes), slots_(family_.stencil.size()),
        end_node_(std::int64_t(family_.initial_bonds.size())), conventions_(std::move(conventions)) {
    for (const S& w : conventions_.partner_weight) c_volume_entry_.push_back(law_.c_volume * w);
    intact_.assign(std::size_t(end_node_) * slots_, 0);
    for (std::int64_t n = 0; n < end_node_; ++n)
      for (std::int64_t e = family_.first[n]; e < family_.first[n + 1]; ++e) intact_[intact_at(n, e)] = 1;
    intact_count_ = family_.initial_bonds;
    broken_energy_.assign(family_.initial_bonds.size(), S(0));
    if (law_.fracture.model == FractureModel::DamageDependent) {
      node_critical_.resize(family_.initial_bonds.size());
      refresh_node_critical_stretch(0, end_node_);
    }
  }

  void accelerations(const S* ux, const S* uy, const S* by, S* ax, S* ay) override {
    if (law_.numerics.stretch == StretchForm::Stable) accelerations_in<StretchForm::Stable>(ux, uy, by, ax, ay);
    else accelerations_in<StretchForm::Difference>(ux, uy, by, ax, ay);
  }

  void damage(std::vector<S>& out) const override {
    const std::int64_t n_nodes = std::int64_t(intact_count_.size());
    out.resize(n_nodes);
    for (std::int64_t n = 0; n < n_nodes; ++n) out[n] = node_damage(int(n));
  }
  void damage_excluding_precrack(std::vector<S>& out) const override {
    const std::int64_t n_nodes = std::int64_t(intact_count_.size());
    out.resize(n_nodes);
    for (std::int64_t n = 0; n < n_nodes; ++n) out[n] = damage_of(int(n), family_.initial_bonds[n]);
  }

  void damage_of_nodes(std::vector<S>& out, std::int64_t begin, std::int64_t end, bool excluding_precrack) const override {
    out.resize(intact_count_.size());
    for (std::int64_t n = begin; n < end; ++n)
      out[n] = excluding_precrack ? damage_of(int(n), family_.initial_bonds[n]) : node_damage(int(n));
  }

  std::int64_t bond_entries() const override { return family_.entries(); }
  void set_rounding_clock(const RoundingClock& clock) override { clock_ = clock; }

  // Split into rows (run/distributed_engine.hpp): evaluate the nodes of rows [first, end) only.
  // Everything a node's evaluation writes is the node's own (its sums, its entries' bond state,
  // its broken energy and s_crit), and it reads of its partners only u and s_crit, which the halo
  // carries, so any split gives the same bits. The in-loop damage update is the exception: node
  // n reads the s_crit that the nodes before it refreshed in this same evaluation, a chain through
  // every node in index order, so it cannot be split (false: the engine says so).
  bool set_rows(int first, int end) override {
    if (row_nodes_ == 0 || in_loop_update()) return false;
    first_node_ = std::int64_t(first) * row_nodes_;
    end_node_ = std::int64_t(end) * row_nodes_;
    return true;
  }
  // Per node: the bond state of its entries (one byte per stencil slot), its intact count, its
  // broken energy, s_crit; or s_crit alone, the one its partners read.
  std::vector<typename ForceKernel<S>::NodeBytes> bond_arrays(bool partners_read) override {
    std::vector<typename ForceKernel<S>::NodeBytes> out;
    if (!partners_read) {
      out.push_back({intact_.data(), slots_});
      out.push_back({intact_count_.data(), sizeof(std::int32_t)});
      out.push_back({broken_energy_.data(), sizeof(S)});
    }
    if (!node_critical_.empty()) out.push_back({node_critical_.data(), sizeof(S)});
    return out;
  }

  std::int64_t broken_bonds() const override {
    std::int64_t broken_ends = 0;
    for (size_t n = 0; n < intact_count_.size(); ++n) broken_ends += family_.initial_bonds[n] - intact_count_[n];
    return broken_ends / 2;
  }

  void energy_density(const S* ux, const S* uy, std::vector<Wide<S>>& out) const override {
    // A split kernel: its own rows (the engine gathers the others').
    out.assign(intact_count_.size(), Wide<S>(0));
    const bool stable = law_.numerics.stretch == StretchForm::Stable, float_stretch = stretch_in_float();
    const std::int64_t first = first_node_, end = end_node_, o = this->state_first_node();
#pragma omp parallel for schedule(static) if (end - first >= kParallelMinNodes) num_threads(team_size(threads_))
    for (std::int64_t n = first; n < end; ++n) {
      Wide<S> w(0);
      for (std::int64_t e = family_.first[n]; e < family_.first[n + 1]; ++e) {
        if (!intact_[intact_at(n, e)]) continue;
        const S s = stable ? entry<StretchForm::Stable>(e, n, ux, uy, o, float_stretch).bond.value()
                           : entry<StretchForm::Difference>(e, n, ux, uy, o, float_stretch).bond.value();
        w += Wide<S>(doubled_bond_energy(c_volume_of(e), s, family_.xi_length[e]) / S(2));
      }
      out[n] = w / Wide<S>(2);
    }
  }

  Wide<S> broken_bond_energy() const override {
    Wide<S> total(0);
    for (const S& e : broken_energy_) total += Wide<S>(e);
    return total;
  }
  Wide<S> broken_bond_energy_of_nodes(std::int64_t begin, std::int64_t end) const override {
    Wide<S> total(0);
    for (std::int64_t n = begin; n < end; ++n) total += Wide<S>(broken_energy_[n]);
    return total;
  }
  std::int64_t broken_bond_ends_of_nodes(std::int64_t begin, std::int64_t end) const override {
    std::int64_t broken = 0;
    for (std::int64_t n = begin; n < end; ++n) broken += family_.initial_bonds[n] - intact_count_[n];
    return broken;
  }

  void append_bond_state(std::vector<std::uint8_t>& bytes) const override {
    const size_t slots = family_.stencil.size();
    const size_t per_node = (slots + 7) / 8;
    for (size_t n = 0; n + 1 < family_.first.size(); ++n) {
      std::vector<std::uint8_t> bits(per_node, 0);
      for (std::int64_t e = family_.first[n]; e < family_.first[n + 1]; ++e)
        if (intact_[intact_at(std::int64_t(n), e)]) bits[family_.slot[e] / 8] |= std::uint8_t(1u << (family_.slot[e] % 8));
      bytes.insert(bytes.end(), bits.begin(), bits.end());
    }
  }

  std::vector<S> broken_energy_per_node() const override { return broken_energy_; }

  void restore_bond_state(const std::vector<std::uint8_t>& bits, const std::vector<S>& broken_energy) override {
    const size_t per_node = (family_.stencil.size() + 7) / 8;
    const size_t n_nodes = intact_count_.size();
    if (bits.size() != n_nodes * per_node || broken_energy.size() != n_nodes)
      throw std::invalid_argument("bond state has the wrong size for this grid");
    std::vector<char> exists(family_.stencil.size());
    for (size_t n = 0; n < n_nodes; ++n) {
      auto bit = [&](unsigned slot) { return (bits[n * per_node + slot / 8] >> (slot % 8)) & 1u; };
      std::fill(exists.begin(), exists.end(), 0);
      std::int32_t intact = 0;
      for (std::int64_t e = family_.first[n]; e < family_.first[n + 1]; ++e) {
        exists[family_.slot[e]] = 1;
        const std::uint8_t on = std::uint8_t(bit(family_.slot[e]));
        intact_[intact_at(std::int64_t(n), e)] = on;
        intact += on;
      }
      for (unsigned slot = 0; slot < exists.size(); ++slot)
        if (bit(slot) && !exists[slot])
          throw std::invalid_argument("bond state marks a bond intact that the grid does not have (node " +
                                      std::to_string(n) + ")");
      intact_count_[n] = intact;
    }
    broken_energy_ = broken_energy;
    if (!node_critical_.empty()) refresh_node_critical_stretch(0, std::int64_t(n_nodes));
  }

 private:
  S c_volume_of(std::int64_t e) const { return c_volume_entry_.empty() ? law_.c_volume : c_volume_entry_[e]; }
  bool breakable(std::int64_t n, std::int32_t m) const {
    return conventions_.unbreakable.empty() || !(conventions_.unbreakable[n] || conventions_.unbreakable[m]);
  }

  S node_damage(int n) const {
    return damage_of(n, family_.initial_bonds[n] + (law_.precrack.counts_as_damage ? family_.precrack_bonds[n] : 0));
  }
  S damage_of(int n, std::int32_t total) const {
    if (total == 0) return S(0);
    return S(1) - S(intact_count_[n]) / S(total);
  }

  // Entry e of node n's bond state: one byte per stencil slot and node, so that the state is a
  // per-node array of fixed size, as a split run moves and gathers it.
  std::size_t intact_at(std::int64_t n, std::int64_t e) const { return std::size_t(n) * slots_ + family_.slot[e]; }
  bool in_loop_update() const {
    return law_.fracture.model == FractureModel::DamageDependent && conventions_.update == DamageUpdate::InLoop;
  }

  // Damage-dependent s_crit of nodes [first, end) from their damage now: at the end of each
  // evaluation, so it is frozen for the whole next one (LAMMPS's s0_new idea; loop order cannot
  // matter), and a split run's halo carries the value the partners read.
  void refresh_node_critical_stretch(std::int64_t first, std::int64_t end) {
#pragma omp parallel for schedule(static) if (end - first >= kParallelMinNodes) num_threads(team_size(threads_))
    for (std::int64_t n = first; n < end; ++n) node_critical_[n] = law_.damage_dependent(node_damage(int(n)));
  }

  template <StretchForm F> void accelerations_in(const S* ux, const S* uy, const S* by, S* ax, S* ay) {
    switch (law_.fracture.model) {
      case FractureModel::None: loop<NoFracture, F>(ux, uy, by, ax, ay); break;
      case FractureModel::Constant: loop<ConstantCritical, F>(ux, uy, by, ax, ay); break;
      case FractureModel::DamageDependent:
        loop<DamageDependentCritical, F>(ux, uy, by, ax, ay);
        // The in-loop update has refreshed each node's s_crit already, after its own breaks.
        if (!in_loop_update()) refresh_node_critical_stretch(first_node_, end_node_);
        break;
    }
  }

  // The stretch of entry e of node n: eta = u_j - u_i computed first, then xi + eta, so the same
  // operations on negated operands from the other end give the same bits (model/bond_law.hpp).
  template <StretchForm F> struct Entry {
    S rx, ry, length;
    BondStretch<ScalarLanes<S>, F> bond;
  };
  // `float_stretch`: numerics.single_precision_part = stretch, read once by the caller's loop;
  // ux and uy hold the nodes from `o` on (ForceKernel::set_state_first_node).
  template <StretchForm F>
  Entry<F> entry(std::int64_t e, std::int64_t n, const S* ux, const S* uy, std::int64_t o, bool float_stretch) const {
    const std::int32_t m = family_.partner[e];
    const S ex = ux[m - o] - ux[n - o];
    const S ey = uy[m - o] - uy[n - o];
    Entry<F> b;
    b.rx = family_.xi_x[e] + ex;
    b.ry = family_.xi_y[e] + ey;
    b.length = sqrt(b.rx * b.rx + b.ry * b.ry);
    b.bond = bond_stretch<F, ScalarLanes<S>>(family_.xi_x[e], family_.xi_y[e], family_.xi_length[e], ex, ey, b.length);
    if (float_stretch) store_as_float(b.bond);
    return b;
  }
  bool stretch_in_float() const { return conventions_.single_part == SinglePrecisionPart::Stretch; }
  // numerics.single_precision_part = stretch: s is a float variable (the difference form; the
  // stable form's parts stay in S).
  static void store_as_float(BondStretch<ScalarLanes<S>, StretchForm::Difference>& b) { b.s = stored_as_float(b.s); }
  static void store_as_float(BondStretch<ScalarLanes<S>, StretchForm::Stable>&) {}

  // numerics.single_precision_part = force_sums: the running sum is a float variable (plain sums
  // only; the scene refuses the compensated accumulator with it).
  static void store_sum_as_float(Acc& sum) {
    if constexpr (std::is_same_v<Acc, PlainSum<S>>) sum.sum = stored_as_float(sum.sum);
  }

  template <class Effect, StretchForm F>
  void loop(const S* ux, const S* uy, const S* by, S* ax, S* ay) {
    const std::int64_t first = first_node_, end = end_node_, o = this->state_first_node();
    const S density = law_.density, s0 = law_.s0;
    const bool break_before_force = law_.fracture.break_before_force;
    // In-loop damage (the authors' code's convention 6): node n's s_crit is refreshed as soon as its loop ends, so later
    // nodes see it; that order is the loop's, so the loop runs on one thread (same bits for any
    // thread count). Bond state is per entry, so a bond can break at one end only.
    const bool in_loop = Effect::reads_node_critical && conventions_.update == DamageUpdate::InLoop;
    const bool float_sums = conventions_.single_part == SinglePrecisionPart::ForceSums, float_stretch = stretch_in_float();
    const S* s0_scale = conventions_.s0_scale.empty() ? nullptr : conventions_.s0_scale.data();  // per-node horizons
    const RoundingKind node_kind(clock_, RoundingSiteKind::NodeSum), bond_kind(clock_, RoundingSiteKind::Bond);
#pragma omp parallel for schedule(static) if (end - first >= kParallelMinNodes && !in_loop) num_threads(team_size(threads_))
    for (std::int64_t n = first; n < end; ++n) {
      std::int32_t broke = 0;
      {
        // Stochastic rounding (core/stochastic_rounding.hpp): a node's sums and its a = F / rho
        // are one site, each bond's evaluation another, named by its two ends, so that both ends
        // evaluate it with the same draws on negated operands and get negated terms.
        [[maybe_unused]] const RoundingSite<S> node_site = node_rounding_site<S>(node_kind, n);
        Acc fx, fy;
        for (std::int64_t e = family_.first[n]; e < family_.first[n + 1]; ++e) {
          if constexpr (Effect::breaks) {
            if (!intact_[intact_at(n, e)]) continue;
          }
          const std::int32_t m = family_.partner[e];
          S tx, ty;
          {
            [[maybe_unused]] const RoundingSite<S> bond_site = bond_rounding_site<S>(bond_kind, n, m);
            const Entry<F> b = entry<F>(e, n, ux, uy, o, float_stretch);
            if constexpr (Effect::breaks) {
              S critical = Effect::template critical<ScalarLanes<S>>(
                  s0, [&] { return std::pair{node_critical_[n], node_critical_[m]}; }, conventions_.pair);
              // Per-node horizons: this end's own s0_i times the factor of eq. 11 (node_critical_ holds
              // s0 times it), as the authors' code multiplies its node's critical strain.
              if (s0_scale) critical = critical * s0_scale[n];
              if (exceeds(b.bond, critical) && breakable(n, m)) {
                // Irreversible. This end's half of the bond energy (a diagnostic: rounded to nearest).
                const S s_broken = b.bond.value();
                intact_[intact_at(n, e)] = 0;
                ++broke;
                {
                  const RoundToNearest<S> nearest;
                  broken_energy_[n] += broken_end_energy(c_volume_of(e), law_.volume, s_broken, family_.xi_length[e]);
                }
                if (break_before_force) continue;
                // Default: the bond still pulls in this evaluation and is gone from the next.
              }
            }
            const S coefficient = force_coefficient(b.bond, c_volume_of(e), b.length);
            tx = coefficient * b.rx;
            ty = coefficient * b.ry;
          }
          fx.add(tx);
          fy.add(ty);
          if (float_sums) store_sum_as_float(fx), store_sum_as_float(fy);
        }
        ax[n - o] = fx.value() / density;
        ay[n - o] = (fy.value() + by[n - o]) / density;
      }
      if constexpr (Effect::breaks) intact_count_[n] -= broke;
      if (in_loop) node_critical_[n] = law_.damage_dependent(node_damage(int(n)));
    }
  }

  Family<S> family_;
  LawConstants<S> law_;
  int threads_;
  int row_nodes_;                          // nodes per grid row (0: never split)
  std::size_t slots_;                      // stencil slots: bytes of intact_ per node
  std::int64_t first_node_ = 0, end_node_; // the nodes this kernel evaluates: all, or a split's rows
  RoundingClock clock_;                    // this evaluation's (stochastic rounding only)
  std::vector<std::uint8_t> intact_;       // per node and stencil slot: the entry's bond is intact
  std::vector<std::int32_t> intact_count_; // per node
  std::vector<S> broken_energy_;           // per node, this end's share
  std::vector<S> node_critical_;           // per node, damage-dependent model only
  BondConventions<S> conventions_;
  std::vector<S> c_volume_entry_;          // per entry c V_j beta_j; empty: law_.c_volume for all
};

}  // namespace brittle
