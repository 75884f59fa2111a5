#pragma once
// The fast kernel's bond state: which bonds are intact, kept at both ends, and what follows
// from it (damage, the damage-dependent s_crit, the broken bonds' energy), with the canonical
// save and restore that every kernel shares (ForceKernel::append_bond_state).
//
// Each bond is forward slot f of its lower end n and backward slot f of its upper end m
// (stencil_geometry.hpp); bit f % 32 of word f / 32 of n's forward bits and of m's backward
// bits says it is intact. Both ends hold a copy so that a thread writes only the bits of its
// own nodes (fast_kernel.hpp).
//
// Breaks found during an evaluation are recorded as events (node, position in the node's
// family order, energy) and applied afterwards sorted by node and position: the reference's
// order of additions to each node's broken energy. The damage-dependent s_crit is refreshed
// then for the nodes that lost bonds, so the next evaluation sees s_crit(D) of the end of this
// one, as the reference does.
#include "core/parallel.hpp"
#include "discretization/precrack.hpp"
#include "kernel/force_kernel.hpp"
#include "kernel/stencil_geometry.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace brittle {

// Words of bond bits per node and end: 128 forward slots. The schema's largest horizon factor
// (8) has 98 (FastKernel checks).
constexpr int kMaxBondWords = 4;

template <class S> struct BreakEvent {
  std::int64_t node;
  std::int32_t position;  // in the node's family order
  S energy;               // this end's half of the bond energy
  bool operator<(const BreakEvent& o) const { return node != o.node ? node < o.node : position < o.position; }
};

template <class S> class BondState {
 public:
  BondState(const StencilGeometry<S>& geo, bool precrack, const LawConstants<S>& law)
      : geo_(geo), law_(law), nodes_(std::int64_t(geo.nx) * geo.ny), words_((geo.half + 31) / 32) {
    const int nx = geo.nx, ny = geo.ny, F = geo.half;
    forward_bits_.assign(std::size_t(words_) * nodes_, 0u);
    backward_bits_.assign(std::size_t(words_) * nodes_, 0u);
    initial_bonds_.assign(nodes_, 0);
    precrack_bonds_.assign(nodes_, 0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int f = 0; f < F; ++f) {
          const Offset o = geo.forward[f];
          const int i2 = i + o.di, j2 = j + o.dj;
          if (i2 < 0 || i2 >= nx || j2 >= ny) continue;
          const std::int64_t n = std::int64_t(j) * nx + i, m = std::int64_t(j2) * nx + i2;
          if (precrack && bond_crosses_precrack(nx, ny, i, j, i2, j2)) {
            ++precrack_bonds_[n];
            ++precrack_bonds_[m];
            continue;
          }
          forward_bits_[std::size_t(f / 32) * nodes_ + n] |= 1u << (f % 32);
          backward_bits_[std::size_t(f / 32) * nodes_ + m] |= 1u << (f % 32);
          ++initial_bonds_[n];
          ++initial_bonds_[m];
        }
    initial_forward_bits_ = forward_bits_;
    initial_backward_bits_ = backward_bits_;
    for (std::int32_t b : initial_bonds_) entries_ += b;
    broken_energy_.assign(nodes_, S(0));
    if (law_.fracture.model == FractureModel::DamageDependent) {
      node_critical_.resize(nodes_);
      refresh_all_critical();
    }
  }

  std::int64_t nodes() const { return nodes_; }
  int words() const { return words_; }
  std::int64_t entries() const { return entries_; }

  // Word w of the nodes' forward (backward) bits: element [n] is node n's.
  const std::uint32_t* forward_words(int w) const { return forward_bits_.data() + std::size_t(w) * nodes_; }
  const std::uint32_t* backward_words(int w) const { return backward_bits_.data() + std::size_t(w) * nodes_; }
  // A bond broke: clear its bit at one end (only the thread that owns node n calls these).
  void clear_forward(unsigned word, std::int64_t n, std::uint32_t bit) { forward_bits_[std::size_t(word) * nodes_ + n] &= ~bit; }
  void clear_backward(unsigned word, std::int64_t n, std::uint32_t bit) { backward_bits_[std::size_t(word) * nodes_ + n] &= ~bit; }
  // Per node, the damage-dependent s_crit of this evaluation (nullptr for the other models).
  const S* critical() const { return node_critical_.empty() ? nullptr : node_critical_.data(); }

  std::int32_t intact(std::int64_t n) const {
    std::int32_t c = 0;
    for (int w = 0; w < words_; ++w)
      c += __builtin_popcount(forward_bits_[std::size_t(w) * nodes_ + n]) +
           __builtin_popcount(backward_bits_[std::size_t(w) * nodes_ + n]);
    return c;
  }
  S node_damage(std::int64_t n) const {
    return damage_of(n, initial_bonds_[n] + (law_.precrack.counts_as_damage ? precrack_bonds_[n] : 0));
  }
  S damage_of(std::int64_t n, std::int32_t total) const {
    if (total == 0) return S(0);
    return S(1) - S(intact(n)) / S(total);
  }
  void damage(std::vector<S>& out, int threads) const {
    out.resize(nodes_);
#pragma omp parallel for schedule(static) num_threads(team_size(threads))
    for (std::int64_t n = 0; n < nodes_; ++n) out[n] = node_damage(n);  // each node on its own: no reduction
  }
  void damage_excluding_precrack(std::vector<S>& out, int threads) const {
    out.resize(nodes_);
#pragma omp parallel for schedule(static) num_threads(team_size(threads))
    for (std::int64_t n = 0; n < nodes_; ++n) out[n] = damage_of(n, initial_bonds_[n]);
  }
  void damage_of_nodes(std::vector<S>& out, std::int64_t begin, std::int64_t end, bool excluding_precrack, int threads) const {
    out.resize(nodes_);
#pragma omp parallel for schedule(static) if (end - begin >= kParallelMinNodes) num_threads(team_size(threads))
    for (std::int64_t n = begin; n < end; ++n) out[n] = excluding_precrack ? damage_of(n, initial_bonds_[n]) : node_damage(n);
  }
  Wide<S> broken_bond_energy_of_nodes(std::int64_t begin, std::int64_t end) const {
    Wide<S> total(0);
    for (std::int64_t n = begin; n < end; ++n) total += Wide<S>(broken_energy_[n]);
    return total;
  }
  std::int64_t broken_bond_ends_of_nodes(std::int64_t begin, std::int64_t end) const {
    std::int64_t broken = 0;
    for (std::int64_t n = begin; n < end; ++n) broken += initial_bonds_[n] - intact(n);
    return broken;
  }
  std::int64_t broken_bonds() const {
    std::int64_t intact_ends = 0;
    for (std::int64_t n = 0; n < nodes_; ++n) intact_ends += intact(n);
    return (entries_ - intact_ends) / 2;
  }
  Wide<S> broken_bond_energy() const {
    Wide<S> total(0);
    for (const S& e : broken_energy_) total += Wide<S>(e);
    return total;
  }
  const std::vector<S>& broken_energy_per_node() const { return broken_energy_; }

  // Every per-node array (each word of the bits at both ends, the broken energies, s_crit),
  // or only s_crit, the one the partners' evaluations read (ForceKernel::bond_arrays).
  std::vector<typename ForceKernel<S>::NodeBytes> arrays(bool partners_read) {
    std::vector<typename ForceKernel<S>::NodeBytes> out;
    if (!partners_read) {
      for (int w = 0; w < words_; ++w) {
        out.push_back({forward_bits_.data() + std::size_t(w) * nodes_, sizeof(std::uint32_t)});
        out.push_back({backward_bits_.data() + std::size_t(w) * nodes_, sizeof(std::uint32_t)});
      }
      out.push_back({broken_energy_.data(), sizeof(S)});
    }
    if (!node_critical_.empty()) out.push_back({node_critical_.data(), sizeof(S)});
    return out;
  }

  // The events of one thread of this evaluation, then all of them in the reference's order.
  void queue_breaks(const std::vector<BreakEvent<S>>& events) { events_.insert(events_.end(), events.begin(), events.end()); }
  void apply_breaks() {
    if (events_.empty()) return;
    std::sort(events_.begin(), events_.end());
    for (const BreakEvent<S>& e : events_) broken_energy_[e.node] += e.energy;
    if (law_.fracture.model == FractureModel::DamageDependent)
      for (const BreakEvent<S>& e : events_) node_critical_[e.node] = law_.damage_dependent(node_damage(e.node));
    events_.clear();
  }

  // Canonical bits: per node, one bit per search-order slot s, s >= F the forward slot s - F,
  // s < F the backward slot F - 1 - s (the stencil is antisymmetric).
  void append_canonical(std::vector<std::uint8_t>& bytes) const {
    const int K = geo_.slots, F = geo_.half;
    const std::size_t per_node = std::size_t(K + 7) / 8;
    for (std::int64_t n = 0; n < nodes_; ++n) {
      std::uint8_t bits[32] = {};
      for (int s = 0; s < K; ++s) {
        const bool on = s >= F ? bit_of(forward_bits_, n, s - F) : bit_of(backward_bits_, n, F - 1 - s);
        if (on) bits[s / 8] |= std::uint8_t(1u << (s % 8));
      }
      bytes.insert(bytes.end(), bits, bits + per_node);
    }
  }

  // The canonical bits hold each bond at both ends; this state keeps one copy per end as well,
  // so a state whose two ends disagree (only a crafted file can have one) is refused.
  void restore_canonical(const std::vector<std::uint8_t>& bits, const std::vector<S>& broken_energy) {
    const int K = geo_.slots, F = geo_.half;
    const std::size_t per_node = std::size_t(K + 7) / 8;
    if (bits.size() != std::size_t(nodes_) * per_node || broken_energy.size() != std::size_t(nodes_))
      throw std::invalid_argument("bond state has the wrong size for this grid");
    auto bit = [&](std::int64_t n, int slot) { return (bits[std::size_t(n) * per_node + slot / 8] >> (slot % 8)) & 1u; };
    std::vector<std::uint32_t> forward(forward_bits_.size(), 0u), backward(backward_bits_.size(), 0u);
    for (std::int64_t n = 0; n < nodes_; ++n)
      for (int s = 0; s < K; ++s) {
        if (!bit(n, s)) continue;
        const bool is_forward = s >= F;
        const int f = is_forward ? s - F : F - 1 - s;
        const std::size_t at = std::size_t(f / 32) * nodes_ + n;
        const std::uint32_t mask = 1u << (f % 32);
        if (!((is_forward ? initial_forward_bits_ : initial_backward_bits_)[at] & mask))
          throw std::invalid_argument("bond state marks a bond intact that the grid does not have (node " +
                                      std::to_string(n) + ")");
        (is_forward ? forward : backward)[at] |= mask;
      }
    const int nx = geo_.nx;
    for (std::int64_t n = 0; n < nodes_; ++n)
      for (int f = 0; f < F; ++f) {
        const std::size_t at = std::size_t(f / 32) * nodes_ + n;
        const std::uint32_t mask = 1u << (f % 32);
        if (!(initial_forward_bits_[at] & mask)) continue;
        const std::int64_t m = n + std::int64_t(geo_.forward[f].dj) * nx + geo_.forward[f].di;
        const std::size_t at_m = std::size_t(f / 32) * nodes_ + m;
        if (bool(forward[at] & mask) != bool(backward[at_m] & mask))
          throw std::invalid_argument("bond state gives the two ends of a bond different states (nodes " +
                                      std::to_string(n) + ", " + std::to_string(m) + ")");
      }
    forward_bits_ = std::move(forward);
    backward_bits_ = std::move(backward);
    broken_energy_ = broken_energy;
    if (law_.fracture.model == FractureModel::DamageDependent) refresh_all_critical();
  }

 private:
  bool bit_of(const std::vector<std::uint32_t>& bits, std::int64_t n, int f) const {
    return (bits[std::size_t(f / 32) * nodes_ + n] >> (f % 32)) & 1u;
  }
  void refresh_all_critical() {
    for (std::int64_t n = 0; n < nodes_; ++n) node_critical_[n] = law_.damage_dependent(node_damage(n));
  }

  const StencilGeometry<S>& geo_;
  LawConstants<S> law_;
  std::int64_t nodes_ = 0, entries_ = 0;
  int words_ = 1;
  std::vector<std::uint32_t> forward_bits_, backward_bits_;                  // [word][node]: intact, at each end
  std::vector<std::uint32_t> initial_forward_bits_, initial_backward_bits_;  // the bonds the grid has
  std::vector<std::int32_t> initial_bonds_, precrack_bonds_;
  std::vector<S> broken_energy_;  // per node, this end's shares, in the order they broke
  std::vector<S> node_critical_;  // per node, damage-dependent model only
  std::vector<BreakEvent<S>> events_;
};

}  // namespace brittle
