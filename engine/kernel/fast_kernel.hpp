#pragma once
// The fast bond loop: the reference kernel's arithmetic (reference_kernel.hpp), bit for bit,
// on the uniform grid's stencil. Why the bits cannot change:
//
// * One evaluation per bond. A bond is evaluated by its lower end (its "forward" slot, see
//   stencil_geometry.hpp) and its force term is used with a minus sign at the other end. The
//   reference's per-entry values are exactly antisymmetric: eta = u_m - u_n and xi = x_m - x_n
//   negate exactly, so does r = xi + eta (round-to-nearest is symmetric), |r| = sqrt(rx rx + ry ry),
//   |xi|, s and c V s / |r| are the same bits from both ends, so the other end's term
//   coef * (-r) is exactly -(coef * r). The fracture test s > s_crit is the same from both ends
//   (min(s_crit(D_i), s_crit(D_j)) picks the same positive value in either order). A test checks
//   all of this against the reference for every configuration.
// * Every node sums its own terms in its own family order with its own accumulator. Rows are
//   processed bottom to top; the terms of the bonds a row owns wait in small ring buffers (one
//   per forward slot, dj + 1 rows deep) until the partner row, at most `radius` rows up, adds them.
// * Missing bonds (edges, pre-crack) and broken ones contribute a +-0 term instead of being
//   skipped, so whole packs of nodes run the same instructions. That is the same sum: one that
//   starts at +0 is never -0 (x + y is -0 only when both are -0), so sum + (+-0) == sum; in
//   KahanSum t == sum, and comp += (sum - t) + (+-0) adds +0, leaving comp unchanged. (Only a
//   non-finite sum would differ, through inf - inf in the compensation; such a run is stopped
//   as non-finite either way.)
// * Packs: W neighbouring nodes of a row at once (simd.hpp); each lane is the scalar arithmetic.
// * Threads: each thread owns a band of rows and processes it bottom to top. The first rows of a
//   band need terms of bonds owned by the band below; rather than wait for them, the upper end
//   evaluates such a "crossing" bond itself, exactly as the reference does at every end. Each node
//   keeps the intact bits of all its bonds (both ends hold a copy), and a thread writes only the
//   bits of its own nodes, so nothing one thread writes during a step is read by another:
//   no atomics, no reductions, the same bits for any thread count.
// * Breaks are rare. Each is recorded as (node, position in the node's order, energy) and the
//   broken-bond energies are added after the loop sorted by node and position, which is the
//   reference's order of additions. Damage-dependent s_crit values are refreshed then for the
//   nodes that lost bonds, so the next evaluation sees s_crit(D) of the end of this one.
#include "core/errors.hpp"
#include "discretization/precrack.hpp"
#include "kernel/force_kernel.hpp"
#include "kernel/reference_kernel.hpp"  // the fracture effect tags NoFracture, ConstantCritical, ...
#include "kernel/simd.hpp"
#include "kernel/stencil_geometry.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace brittle {

// std::vector storage on 64-byte boundaries (one AVX-512 register, one cache line).
template <class T> struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U> CacheAligned(const CacheAligned<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U> bool operator==(const CacheAligned<U>&) const { return true; }
  template <class U> bool operator!=(const CacheAligned<U>&) const { return false; }
};
template <class T> using AlignedVector = std::vector<T, CacheAligned<T>>;

template <class S, class Acc> class FastKernel final : public ForceKernel<S> {
  using P = simd::Pack<S>;
  using V = typename P::V;
  using M = typename P::M;
  using Words = typename P::Words;
  static constexpr int W = P::width;
  static constexpr int kMaxWords = 4;  // 128 forward slots: horizon factors up to 9

  // With one lane the scalar accumulator itself; with packs its lane-wise twin.
  struct ScalarSum {
    Acc acc;
    void add(const S& x) { acc.add(x); }
    void add_negated(const S& x) { acc.add(-x); }
    S value() const { return acc.value(); }
  };
  using Sum = std::conditional_t<W == 1, ScalarSum, simd::LaneSum<P, Acc::kind>>;

 public:
  FastKernel(const Scene& scene, const Grid<S>& grid, const LawConstants<S>& law)
      : geo_(make_stencil_geometry<S>(grid, scene.grid.horizon_factor, W)), law_(law) {
    const int nx = geo_.nx, ny = geo_.ny, F = geo_.half;
    nodes_ = std::int64_t(nx) * ny;
    words_ = (F + 31) / 32;
    if (words_ > kMaxWords) throw InputError("numerics.kernel", "the fast kernel handles horizon factors up to 9");
    forward_bits_.assign(std::size_t(words_) * nodes_, 0u);
    backward_bits_.assign(std::size_t(words_) * nodes_, 0u);
    initial_bonds_.assign(nodes_, 0);
    precrack_bonds_.assign(nodes_, 0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int f = 0; f < F; ++f) {
          const Offset o = geo_.forward[f];
          const int i2 = i + o.di, j2 = j + o.dj;
          if (i2 < 0 || i2 >= nx || j2 >= ny) continue;
          const std::int64_t n = std::int64_t(j) * nx + i, m = std::int64_t(j2) * nx + i2;
          if (scene.precrack.enabled && bond_crosses_precrack(nx, ny, i, j, i2, j2)) {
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
    entries_ = 0;
    for (std::int32_t b : initial_bonds_) entries_ += b;
    broken_energy_.assign(nodes_, S(0));
    if (law_.model == FractureModel::DamageDependent) {
      node_critical_.resize(nodes_);
      for (std::int64_t n = 0; n < nodes_; ++n) node_critical_[n] = law_.damage_dependent(node_damage(n));
    }
    // Family orders: position p of a node visits search slot order_[o][p] (o = 0 search, 1 mirrored).
    mirrored_ = scene.numerics.order == FamilyOrder::Mirrored;
    for (int o = 0; o < 2; ++o) {
      order_[o].resize(geo_.slots);
      position_[o].resize(geo_.slots);
      for (int p = 0; p < geo_.slots; ++p) {
        const Offset s = geo_.stencil[p];
        order_[o][p] = o == 0 ? p : stencil_index(geo_.stencil, s.di, -s.dj);
      }
      for (int p = 0; p < geo_.slots; ++p) position_[o][order_[o][p]] = p;
    }
    ring_row_.resize(F);
    std::int64_t rows = 0;
    for (int f = 0; f < F; ++f) {
      ring_row_[f] = rows;
      rows += geo_.forward[f].dj + 1;
    }
    ring_rows_ = rows;
  }

  void accelerations(const S* ux, const S* uy, const S* by, S* ax, S* ay) override {
    switch (law_.model) {
      case FractureModel::None: run<NoFracture, false>(ux, uy, by, ax, ay); break;
      case FractureModel::Constant:
        if (law_.break_before_force) run<ConstantCritical, true>(ux, uy, by, ax, ay);
        else run<ConstantCritical, false>(ux, uy, by, ax, ay);
        break;
      case FractureModel::DamageDependent:
        if (law_.break_before_force) run<DamageDependentCritical, true>(ux, uy, by, ax, ay);
        else run<DamageDependentCritical, false>(ux, uy, by, ax, ay);
        break;
    }
  }

  void damage(std::vector<S>& out) const override {
    out.resize(nodes_);
#pragma omp parallel for schedule(static)
    for (std::int64_t n = 0; n < nodes_; ++n) out[n] = node_damage(n);  // each node on its own: no reduction
  }

  std::int64_t bond_entries() const override { return entries_; }

  std::int64_t broken_bonds() const override {
    std::int64_t intact_ends = 0;
    for (std::int64_t n = 0; n < nodes_; ++n) intact_ends += intact(n);
    return (entries_ - intact_ends) / 2;
  }

  void energy_density(const S* ux, const S* uy, std::vector<Wide<S>>& out) const override;

  Wide<S> broken_bond_energy() const override {
    Wide<S> total(0);
    for (const S& e : broken_energy_) total += Wide<S>(e);
    return total;
  }

  void append_bond_state(std::vector<std::uint8_t>& bytes) const override {
    const int K = geo_.slots, F = geo_.half;
    const std::size_t per_node = std::size_t(K + 7) / 8;
    for (std::int64_t n = 0; n < nodes_; ++n) {
      std::uint8_t bits[32] = {};
      for (int s = 0; s < K; ++s) {
        const bool on = s >= F ? forward_bit(n, s - F) : backward_bit(n, F - 1 - s);
        if (on) bits[s / 8] |= std::uint8_t(1u << (s % 8));
      }
      bytes.insert(bytes.end(), bits, bits + per_node);
    }
  }

  std::vector<S> broken_energy_per_node() const override { return broken_energy_; }

  // For tests: the bands of the next evaluation (the first row of each, then ny), so that a
  // test can move them at every step; rebalancing goes on from there. Ignored if the thread
  // team turns out to have another size.
  void set_band_starts(std::vector<int> starts) {
    if (starts.size() < 2 || starts.front() != 0 || starts.back() != geo_.ny || !std::is_sorted(starts.begin(), starts.end()))
      throw std::invalid_argument("band starts must rise from 0 to ny");
    band_starts_ = std::move(starts);
    band_seconds_.assign(band_starts_.size() - 1, 0.0);
    steps_since_move_ = 0;
  }
  const std::vector<int>& band_starts() const { return band_starts_; }

  // For tests: whether the loops read |xi| as 16-bit steps (stencil_geometry.hpp), and a way to
  // make them read the scalar rows instead, the fallback for grids whose steps do not fit.
  bool reads_length_steps() const { return P::has_length_steps && geo_.steps_exact; }
  void read_lengths_as_scalars() { geo_.steps_exact = false; }

  // For tests: column tiles of `blocks` packs (0: the automatic width, tile_blocks()).
  void set_tile_blocks(int blocks) { tile_blocks_override_ = std::max(0, blocks); }
  int tile_count() const { return (geo_.blocks + tile_blocks() - 1) / tile_blocks(); }

  // The canonical bits hold each bond at both ends; this kernel keeps one copy per end as well,
  // so a state whose two ends disagree (only a crafted file can have one) is refused.
  void restore_bond_state(const std::vector<std::uint8_t>& bits, const std::vector<S>& broken_energy) override {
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
    if (law_.model == FractureModel::DamageDependent)
      for (std::int64_t n = 0; n < nodes_; ++n) node_critical_[n] = law_.damage_dependent(node_damage(n));
  }

 private:
  // What one position of a row's family order does for a pack of nodes.
  enum class Kind : std::uint8_t {
    Skip,          // the partner row is off the grid: no entry
    OwnCompute,    // forward slot, partner in a row above: evaluate, keep the term for the partner
    OwnLoad,       // forward slot in the same row: evaluated just ahead (see run_band), reload it
    PartnerLoad,   // backward slot: the partner evaluated it; add its term negated
    CrossCompute,  // backward slot whose partner row belongs to another thread: evaluate here
  };
  struct RowTerm {
    Kind kind = Kind::Skip;
    int f = 0;                 // forward slot of the bond
    int column = 0;            // partner column - this column
    int partner_row = 0;
    unsigned word = 0;         // the bond's bit: word f / 32 of the node's bits, mask 1 << f % 32
    std::uint32_t bit = 0;
    // Compute kinds: element [i] belongs to the partner of (or the bond of) column i.
    const S* ux = nullptr;     // partner's u
    const S* uy = nullptr;
    const S* x = nullptr;      // partner's x
    const S* critical = nullptr;
    const S* length = nullptr; // the bond's |xi|
    const std::int16_t* length_steps = nullptr;  // the same as steps (StencilGeometry::steps_exact)
    std::int64_t length_base = 0;
    S xi_y{0};
    const S* tx = nullptr;     // loads: the x term for column i at tx[i], the y term `pitch` later
    S* wx = nullptr;           // OwnCompute: where the term waits for the partner row (y: `pitch` later)
  };
  struct BreakEvent {
    std::int64_t node;
    std::int32_t position;
    S energy;
    bool operator<(const BreakEvent& o) const { return node != o.node ? node < o.node : position < o.position; }
  };
  // Consecutive positions of one kind and one bond-bit word: the pack loop switches once per run,
  // not per position, so the branches in front of the divider are loop branches the predictor
  // learns, and a run's bond bits stay in a register (picked per bond from the pack's words,
  // they were a load per bond: 2-5 % of the plain loop, bench/notes.md).
  struct Run {
    Kind kind;
    unsigned word;   // the positions' word of bond bits (RowTerm::word)
    int begin, end;  // positions [begin, end) of Scratch::terms
  };
  // A row's family order resolved into pointers (plan_row).
  struct RowPlan {
    std::vector<RowTerm> terms, same_row;
    std::vector<Run> runs;     // the row's positions in order, Skip positions left out
    // The same for a pack at a column tile's edge (run_band): partner terms whose owners may lie
    // in another tile are evaluated here. [0] the tile's first pack (owners to the left),
    // [1] its last pack (owners to the right), [2] a one-pack tile (both).
    std::vector<Run> edge_runs[3];
  };
  struct Scratch {
    AlignedVector<S> ring;     // per forward slot, dj + 1 rows of (x terms, y terms), each `pitch` long
    std::vector<BreakEvent> events;
    // The band's row plans, reused from step to step while the band and the arrays stay the same.
    std::vector<RowPlan> plans;
    int plans_j0 = -1, plans_j1 = -1;
    const S* plans_ux = nullptr;
    const S* plans_uy = nullptr;
    const S* plans_ring = nullptr;
    double seconds = 0;        // this thread's time in the last evaluation (rebalance)
  };
  // A pack of nodes of one row: their lanes of u, x, s_crit and bond bits.
  struct NodePack {
    int i0 = 0, count = 0;
    V ux, uy, x, critical;
    Words forward[kMaxWords], backward[kMaxWords];
  };
  struct Bond {
    V fx, fy, s, length;
    M broke;
  };

  int order_of_row(int j) const { return mirrored_ && j < geo_.ny / 2 ? 1 : 0; }
  bool forward_bit(std::int64_t n, int f) const { return (forward_bits_[std::size_t(f / 32) * nodes_ + n] >> (f % 32)) & 1u; }
  bool backward_bit(std::int64_t n, int f) const { return (backward_bits_[std::size_t(f / 32) * nodes_ + n] >> (f % 32)) & 1u; }
  std::int32_t intact(std::int64_t n) const {
    std::int32_t c = 0;
    for (int w = 0; w < words_; ++w)
      c += __builtin_popcount(forward_bits_[std::size_t(w) * nodes_ + n]) +
           __builtin_popcount(backward_bits_[std::size_t(w) * nodes_ + n]);
    return c;
  }
  S node_damage(std::int64_t n) const {
    const std::int32_t total = initial_bonds_[n] + (law_.precrack_counts_as_damage ? precrack_bonds_[n] : 0);
    if (total == 0) return S(0);
    return S(1) - S(intact(n)) / S(total);
  }
  std::size_t ring_size() const { return std::size_t(ring_rows_) * 2 * geo_.pitch; }
  S* ring_x(Scratch& sc, int f, int row) const {
    const int depth = geo_.forward[f].dj + 1;
    return sc.ring.data() + std::size_t(ring_row_[f] + row % depth) * 2 * geo_.pitch + geo_.lead;
  }

  // The |xi| of t's bond for column i at [i] of t.length (and of t.length_steps): slot t.f from
  // its lower end in row `row`, whose column is `shift` columns from this end's.
  void set_length(RowTerm& t, int row, int shift) const {
    t.length = geo_.length(t.f, row) + shift;
    if (geo_.steps_exact) {
      t.length_steps = geo_.length_step(t.f, row) + shift;
      t.length_base = geo_.length_step_base(t.f, row);
    }
  }

  // The row's family order resolved into pointers: band [j0, j1) is this thread's.
  void plan_row(RowPlan& plan, Scratch& sc, int j, int j0, const S* ux, const S* uy) const {
    const int K = geo_.slots, F = geo_.half, nx = geo_.nx, ny = geo_.ny;
    const auto& order = order_[order_of_row(j)];
    plan.terms.resize(K);
    plan.same_row.clear();
    for (int p = 0; p < K; ++p) {
      const int s = order[p];
      RowTerm& t = plan.terms[p];
      const bool own = s >= F;
      t.f = own ? s - F : F - 1 - s;
      const Offset o = geo_.forward[t.f];
      t.column = own ? o.di : -o.di;
      t.partner_row = own ? j + o.dj : j - o.dj;
      if (t.partner_row < 0 || t.partner_row >= ny) {
        t.kind = Kind::Skip;
        continue;
      }
      t.word = unsigned(t.f) / 32;
      t.bit = 1u << (unsigned(t.f) % 32);
      const std::int64_t partner0 = std::int64_t(t.partner_row) * nx + t.column;  // partner of column 0
      t.ux = ux + partner0;
      t.uy = uy + partner0;
      t.x = geo_.x() + t.column;
      t.critical = node_critical_.empty() ? nullptr : node_critical_.data() + partner0;
      t.xi_y = geo_.xi_y(j, t.partner_row - j);
      if (own) {
        t.kind = o.dj == 0 ? Kind::OwnLoad : Kind::OwnCompute;
        set_length(t, j, 0);
        t.wx = ring_x(sc, t.f, j);
        t.tx = t.wx;
        if (o.dj == 0) {
          if (t.word != 0) throw std::logic_error("fast kernel: a same-row slot outside bond word 0");  // see same_row_ahead
          plan.same_row.push_back(t);
        }
      } else if (t.partner_row < j0) {
        t.kind = Kind::CrossCompute;
        set_length(t, t.partner_row, -o.di);
      } else {
        t.kind = Kind::PartnerLoad;
        t.tx = ring_x(sc, t.f, t.partner_row) - o.di;
        set_length(t, t.partner_row, -o.di);  // for tile edges, where it is evaluated here
      }
    }
    auto runs_of = [&](std::vector<Run>& runs, int edge) {
      runs.clear();
      for (int p = 0; p < K; ++p) {
        const Kind kind = edge < 0 ? plan.terms[p].kind : tile_edge_kind(plan.terms[p], edge);
        if (kind == Kind::Skip) continue;
        const unsigned word = plan.terms[p].word;
        if (!runs.empty() && runs.back().kind == kind && runs.back().word == word && runs.back().end == p) ++runs.back().end;
        else runs.push_back({kind, word, p, p + 1});
      }
    };
    runs_of(plan.runs, -1);
    for (int edge = 0; edge < 3; ++edge) runs_of(plan.edge_runs[edge], edge);
  }

  // Column tiles: run_band sweeps the band's rows once per tile of `tile_blocks()` packs, so that
  // the ring rows, |xi| rows and u rows one row pass touches stay in the core's L2 cache on wide
  // grids (a row pass of an 803-wide double grid touches about 0.9 MB). A pack at a tile's edge
  // has partners whose owners belong to the neighbouring tile, whose terms this sweep has not
  // computed: it evaluates those bonds itself, as a band's first rows do (the same bits). Only
  // the first and last pack of a tile have such partners when a pack is at least `radius` wide.
  int tile_blocks() const {
    if (W < geo_.radius) return geo_.blocks;  // scalar types, or horizons wider than a pack: one tile
    if (tile_blocks_override_ > 0) return std::min(tile_blocks_override_, geo_.blocks);
    // At most 512 double columns (proportionally more for narrower scalars): 404-wide rows ran
    // as fast per bond as 203-wide ones, 803-wide ones did not (bench/notes.md, "Wide grids"),
    // and the paper's 404-wide grid stays one tile.
    const int max_columns = int(512 * sizeof(double) / sizeof(S));
    const int tiles = (geo_.nx + max_columns - 1) / max_columns;
    return (geo_.blocks + tiles - 1) / tiles;
  }
  // Which edge of its tile pack `block` is at: -1 none, 0 first, 1 last, 2 both (tile_edge_kind).
  int tile_edge(int block, int tile_blocks) const {
    const bool first = block > 0 && block % tile_blocks == 0;
    const bool last = block + 1 < geo_.blocks && (block + 1) % tile_blocks == 0;
    return first && last ? 2 : first ? 0 : last ? 1 : -1;
  }
  // Whether a pack at tile edge `edge` evaluates a partner term itself: its owner (column +
  // `column`) lies to the left for column < 0, to the right for column > 0.
  static bool evaluated_at_tile_edge(int edge, int column) {
    const bool left_is_foreign = edge == 0 || edge == 2, right_is_foreign = edge == 1 || edge == 2;
    return (left_is_foreign && column < 0) || (right_is_foreign && column > 0);
  }
  static Kind tile_edge_kind(const RowTerm& t, int edge) {
    return t.kind == Kind::PartnerLoad && evaluated_at_tile_edge(edge, t.column) ? Kind::CrossCompute : t.kind;
  }

  BRITTLE_ALWAYS_INLINE NodePack load_nodes(int j, int block, const S* ux, const S* uy, bool need_critical) const {
    NodePack np;
    const int nx = geo_.nx;
    np.i0 = block * W;
    np.count = std::min(W, nx - np.i0);
    const std::int64_t n0 = std::int64_t(j) * nx + np.i0;
    np.ux = P::load_lanes(ux + n0, 0, np.count);
    np.uy = P::load_lanes(uy + n0, 0, np.count);
    np.x = P::load(geo_.x() + np.i0);
    np.critical = need_critical ? P::load_lanes(node_critical_.data() + n0, 0, np.count) : P::zero();
    for (int w = 0; w < words_; ++w) {
      np.forward[w] = P::load_words(forward_bits_.data() + std::size_t(w) * nodes_ + n0, np.count);
      np.backward[w] = P::load_words(backward_bits_.data() + std::size_t(w) * nodes_ + n0, np.count);
    }
    return np;
  }

  // The reference's stretch of an entry, for the pack's nodes and their partners at t.column:
  // eta first, then xi + eta (BENCHMARK.md), |xi| from the table.
  struct Stretch {
    V rx, ry, length, xi_length, s;
  };
  // A partner quantity for the pack's lanes: element [i] of `at` belongs to column i's partner.
  // Interior packs (every partner column of every lane on the grid) load without lane masks.
  template <bool Interior> BRITTLE_ALWAYS_INLINE V partner_lanes(const S* at, int i0, int column) const {
    if constexpr (Interior) return P::load(at + i0);
    else return P::load_lanes(at + i0, -(i0 + column), geo_.nx - (i0 + column));  // partners on the grid
  }
  // The stretch's first half, up to the square root: r = xi + eta and |r|.
  struct Reach {
    V rx, ry, length;
  };
  template <bool Interior> BRITTLE_ALWAYS_INLINE Reach reach(const NodePack& np, const RowTerm& t) const {
    Reach r;
    const V ex = partner_lanes<Interior>(t.ux, np.i0, t.column) - np.ux;
    const V ey = partner_lanes<Interior>(t.uy, np.i0, t.column) - np.uy;
    const V xi_x = P::load(t.x + np.i0) - np.x;
    r.rx = xi_x + ex;
    r.ry = P::broadcast(t.xi_y) + ey;
    r.length = P::square_root(r.rx * r.rx + r.ry * r.ry);
    return r;
  }
  BRITTLE_ALWAYS_INLINE Stretch stretch_from(const Reach& r, const RowTerm& t, int i0) const {
    Stretch b;
    b.rx = r.rx, b.ry = r.ry, b.length = r.length;
    if constexpr (P::has_length_steps)  // a quarter or half of the bytes (stencil_geometry.hpp)
      b.xi_length = geo_.steps_exact ? P::from_steps(t.length_steps + i0, t.length_base) : P::load(t.length + i0);
    else
      b.xi_length = P::load(t.length + i0);
    b.s = (b.length - b.xi_length) / b.xi_length;
    return b;
  }
  template <bool Interior = false> BRITTLE_ALWAYS_INLINE Stretch stretch(const NodePack& np, const RowTerm& t) const {
    return stretch_from(reach<Interior>(np, t), t, np.i0);
  }

  // The law's constants as packs, held in registers through a row (loaded once: a store of the
  // terms could alias law_ for all the compiler knows, so it would reload them per bond).
  struct PackConstants {
    V c_volume, s0, density;
  };
  PackConstants pack_constants() const {
    return {P::broadcast(law_.c_volume), P::broadcast(law_.s0), P::broadcast(law_.density)};
  }

  // The reference's entry: force term, and whether the bond breaks in this evaluation.
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE Bond evaluate(const NodePack& np, const RowTerm& t, const Words& bits, const PackConstants& k) const {
    return evaluate_from<Effect, BreakFirst, Interior>(np, t, reach<Interior>(np, t), bits, k);
  }
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE Bond evaluate_from(const NodePack& np, const RowTerm& t, const Reach& r, const Words& bits,
                                           const PackConstants& k) const {
    constexpr bool fracture = !std::is_same_v<Effect, NoFracture>;
    const Stretch st = stretch_from(r, t, np.i0);
    const V s = st.s, rx = st.rx, ry = st.ry, length = st.length, xi_length = st.xi_length;
    const M exists = P::test_mask(bits, t.bit);
    M keep = exists, broke = P::none();
    if constexpr (fracture) {
      V critical = k.s0;
      if constexpr (std::is_same_v<Effect, DamageDependentCritical>)
        critical = P::minimum(np.critical, partner_lanes<Interior>(t.critical, np.i0, t.column));
      const M over = P::greater(s, critical);
      broke = P::both(exists, over);
      if constexpr (BreakFirst) keep = P::but_not(exists, over);
    }
    const V coefficient = (k.c_volume * s) / length;
    return {P::select(keep, coefficient * rx, P::zero()), P::select(keep, coefficient * ry, P::zero()), s, xi_length,
            broke};
  }

  // Rare: bonds of this pack broke. Clear the bits this thread owns and record the energies.
  // (Arguments by value: a reference to the Bond would make the compiler keep every bond's
  // values in memory, which costs 80-bit stores in every long double bond.)
  __attribute__((noinline)) void record_breaks(Scratch& sc, int j, int j1, int i0, const RowTerm& t, bool cross, M broke,
                                               V s_lanes, V length_lanes) {
    const int nx = geo_.nx, F = geo_.half;
    S s[W], length[W];
    P::store(s, s_lanes);
    P::store(length, length_lanes);
    const unsigned lanes = P::lane_bits(broke);
    const std::size_t word = std::size_t(t.word) * nodes_;
    const std::uint32_t bit = t.bit;
    for (int l = 0; l < W; ++l) {
      if (!((lanes >> l) & 1u)) continue;
      // This end's half of the bond energy c s^2 |xi| / 2 V_i V_j, as the reference computes it.
      const S energy = law_.c_volume * law_.volume * s[l] * s[l] * length[l] / S(4);
      const std::int64_t n = std::int64_t(j) * nx + i0 + l;
      if (cross) {  // evaluated at this (upper) end: the owner records its own end
        backward_bits_[word + n] &= ~bit;
        sc.events.push_back({n, std::int32_t(position_[order_of_row(j)][F - 1 - t.f]), energy});
        continue;
      }
      forward_bits_[word + n] &= ~bit;
      sc.events.push_back({n, std::int32_t(position_[order_of_row(j)][F + t.f]), energy});
      // Unless the partner evaluates this bond itself: in another thread's band, or at the edge
      // of a column tile where it does not load the owners' terms.
      const int partner_edge = tile_edge((i0 + l + t.column) / W, tile_blocks());
      if (t.partner_row < j1 && !evaluated_at_tile_edge(partner_edge, -t.column)) {
        const std::int64_t m = std::int64_t(t.partner_row) * nx + i0 + l + t.column;
        backward_bits_[word + m] &= ~bit;
        sc.events.push_back({m, std::int32_t(position_[order_of_row(t.partner_row)][F - 1 - t.f]), energy});
      }
    }
  }

  // Rare: a bond of the run [t, end) broke. The loops only collect the break lanes of a run (one
  // mask OR per bond; a test and a branch per bond cost 1-4 % of the fracture loop, bench/notes.md);
  // this evaluates the run again (the same bits) and records its breaks bond by bond, in the
  // order the per-bond tests did. Nothing between reads the bits it clears: the pack's bits are
  // in registers, and the partners' packs come later in the pass.
  // (The pack by value, as in record_breaks: a reference would keep it in memory in the loops.)
  template <class Effect, bool BreakFirst, bool Interior>
  __attribute__((noinline)) void record_run_breaks(Scratch& sc, int j, int j1, NodePack np, const RowTerm* t,
                                                   const RowTerm* end, Words bits, bool cross, PackConstants k) {
    for (; t != end; ++t) {
      const Bond b = evaluate<Effect, BreakFirst, Interior>(np, *t, bits, k);
      if (P::any(b.broke)) record_breaks(sc, j, j1, np.i0, *t, cross, b.broke, b.s, b.length);
    }
  }

  // A bond this pack owns: its term, also left in the ring for the partner row, and its break
  // lanes noted in `broke` (see record_if_broke).
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE Bond evaluate_owned(const NodePack& np, const RowTerm& t, const Words& bits, const PackConstants& k,
                                            std::ptrdiff_t y_offset, M& broke) const {
    return evaluate_owned_from<Effect, BreakFirst, Interior>(np, t, reach<Interior>(np, t), bits, k, y_offset, broke);
  }
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE Bond evaluate_owned_from(const NodePack& np, const RowTerm& t, const Reach& r, const Words& bits,
                                                 const PackConstants& k, std::ptrdiff_t y_offset, M& broke) const {
    const Bond b = evaluate_from<Effect, BreakFirst, Interior>(np, t, r, bits, k);
    S* const wait = t.wx + np.i0;  // read once: for all GCC knows, the first store could change t.wx
    P::store(wait, b.fx);
    P::store(wait + y_offset, b.fy);
    if constexpr (!std::is_same_v<Effect, NoFracture>) broke = P::either(broke, b.broke);
    return b;
  }
  // After a run of evaluations [begin, end): its breaks, if a bond of it broke.
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE void record_if_broke(M& broke, Scratch& sc, int j, int j1, const NodePack& np, const RowTerm* begin,
                                             const RowTerm* end, const Words& bits, bool cross, const PackConstants& k) {
    if constexpr (!std::is_same_v<Effect, NoFracture>)
      if (P::any(broke)) {
        record_run_breaks<Effect, BreakFirst, Interior>(sc, j, j1, np, begin, end, bits, cross, k);
        broke = P::none();
      }
  }

  // Same-row bonds (dj = 0) of pack `block` are evaluated one pack ahead of the sums: the pack
  // before needs the terms of the bonds its nodes' left neighbours own, which lie in this pack.
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE void same_row_ahead(Scratch& sc, const RowPlan& plan, int j, int j1, int block, const S* ux,
                                            const S* uy, const PackConstants& k) {
    const NodePack np = load_nodes(j, block, ux, uy, std::is_same_v<Effect, DamageDependentCritical>);
    const std::ptrdiff_t y_offset = geo_.pitch;  // a local: geo_.pitch would be reloaded after each store
    // The same-row slots are the first forward slots (the search order's dj = 0 row, di > 0; at
    // most 9 of them), so their bits are all in word 0, which stays in a register.
    M broke = P::none();
    for (const RowTerm& t : plan.same_row) evaluate_owned<Effect, BreakFirst, Interior>(np, t, np.forward[0], k, y_offset, broke);
    record_if_broke<Effect, BreakFirst, Interior>(broke, sc, j, j1, np, plan.same_row.data(),
                                                  plan.same_row.data() + plan.same_row.size(), np.forward[0], false, k);
  }

  // One pack of row j: every node's force sum in its family order, then a = F / rho.
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE void sum_pack(Scratch& sc, const RowPlan& plan, const std::vector<Run>& runs, int j, int j1,
                                      int block, const S* ux, const S* uy, const S* by, S* ax, S* ay,
                                      const PackConstants& k) {
    constexpr bool fracture = !std::is_same_v<Effect, NoFracture>;
    const NodePack np = load_nodes(j, block, ux, uy, std::is_same_v<Effect, DamageDependentCritical>);
    const std::ptrdiff_t y_offset = geo_.pitch;  // a ring row holds the x terms, then the y terms
    Sum sx, sy;
    M broke = P::none();  // lanes of the current run whose bonds broke (record_run_breaks)
    for (const Run& run : runs) {
      const RowTerm* t = plan.terms.data() + run.begin;
      const RowTerm* const end = plan.terms.data() + run.end;
      switch (run.kind) {
        case Kind::Skip: break;
        case Kind::OwnLoad:
          for (; t != end; ++t) {
            sx.add(P::load(t->tx + np.i0));
            sy.add(P::load(t->tx + y_offset + np.i0));
          }
          break;
        case Kind::PartnerLoad:
          // Unrolled: a partner term is a load and an add on the sum's chain, so the loop's own
          // pointer step and branch were a third of its instructions (Kahan 1-5 % faster, plain
          // 1-2 %, bench/notes.md). Unrolling the evaluations or the own loads did not help.
#pragma GCC unroll 4
          for (; t != end; ++t) {
            sx.add_negated(P::load(t->tx + np.i0));
            sy.add_negated(P::load(t->tx + y_offset + np.i0));
          }
          break;
        case Kind::OwnCompute:
        {
          const Words bits = np.forward[run.word];
          // Eight square roots first, then their bonds' divisions and terms in order (the same
          // order of additions): the divider gets independent work while each bond's chain of
          // square root, division and division runs out. Double plain 3-4 % faster on AVX2, and
          // as fast for Kahan as adding its terms two bonds behind, which it replaces
          // (bench/notes.md). Scalar types one bond at a time: a long double Reach kept in memory
          // would cost x87 stores and loads.
          constexpr int kChunk = W == 1 ? 1 : 8;
          Reach r[kChunk];
          while (t != end) {
            const int n = int(std::min<std::ptrdiff_t>(kChunk, end - t));
            for (int q = 0; q < n; ++q) r[q] = reach<Interior>(np, t[q]);
            for (int q = 0; q < n; ++q) {
              const Bond b = evaluate_owned_from<Effect, BreakFirst, Interior>(np, t[q], r[q], bits, k, y_offset, broke);
              sx.add(b.fx);
              sy.add(b.fy);
            }
            t += n;
          }
        }
          record_if_broke<Effect, BreakFirst, Interior>(broke, sc, j, j1, np, plan.terms.data() + run.begin, end,
                                                        np.forward[run.word], false, k);
          break;
        case Kind::CrossCompute:
          for (const Words bits = np.backward[run.word]; t != end; ++t) {
            const Bond b = evaluate<Effect, BreakFirst, Interior>(np, *t, bits, k);
            sx.add(b.fx);
            sy.add(b.fy);
            if constexpr (fracture) broke = P::either(broke, b.broke);
          }
          record_if_broke<Effect, BreakFirst, Interior>(broke, sc, j, j1, np, plan.terms.data() + run.begin, end,
                                                        np.backward[run.word], true, k);
          break;
      }
    }
    const std::int64_t n0 = std::int64_t(j) * geo_.nx + np.i0;
    P::store_lanes(ax + n0, sx.value() / k.density, np.count);
    P::store_lanes(ay + n0, (sy.value() + P::load_lanes(by + n0, 0, np.count)) / k.density, np.count);
  }

  // First row of thread t's band of nt. Every band but the lowest also evaluates the bonds that
  // cross its lower edge (a bond of forward slot f crosses in dj_f rows), about
  // sum_f dj_f / F rows' worth of bonds (1.67 at m = 4.01), so the lowest band gets that much
  // more rows and all bands cost the same. The split never changes the bits (see the top).
  int band_start(int t, int nt) const {
    if (t <= 0) return 0;
    if (t >= nt) return geo_.ny;
    double crossing = 0;
    for (const Offset& o : geo_.forward) crossing += o.dj;
    crossing /= geo_.half;
    const double cost = (geo_.ny + crossing * (nt - 1)) / nt;
    const int start = int(std::lround(t * cost - (t - 1) * crossing));
    return std::clamp(start, band_start(t - 1, nt), geo_.ny);
  }

  bool interior_pack(int block) const {
    const int i0 = block * W;
    return i0 >= geo_.radius && i0 + W + geo_.radius <= geo_.nx;
  }

  template <class Effect, bool BreakFirst>
  void run_band(Scratch& sc, int j0, int j1, const S* ux, const S* uy, const S* by, S* ax, S* ay) {
    const PackConstants k = pack_constants();
    if (sc.plans_j0 != j0 || sc.plans_j1 != j1 || sc.plans_ux != ux || sc.plans_uy != uy || sc.plans_ring != sc.ring.data()) {
      sc.plans.resize(j1 - j0);
      for (int j = j0; j < j1; ++j) plan_row(sc.plans[j - j0], sc, j, j0, ux, uy);
      sc.plans_j0 = j0, sc.plans_j1 = j1, sc.plans_ux = ux, sc.plans_uy = uy, sc.plans_ring = sc.ring.data();
    }
    const int tile = tile_blocks();
    for (int b0 = 0; b0 < geo_.blocks; b0 += tile) {
      const int b1 = std::min(b0 + tile, geo_.blocks);
      for (int j = j0; j < j1; ++j) {
        const RowPlan& plan = sc.plans[j - j0];
        if (interior_pack(b0)) same_row_ahead<Effect, BreakFirst, true>(sc, plan, j, j1, b0, ux, uy, k);
        else same_row_ahead<Effect, BreakFirst, false>(sc, plan, j, j1, b0, ux, uy, k);
        for (int block = b0; block < b1; ++block) {
          if (block + 1 < b1) {
            if (interior_pack(block + 1)) same_row_ahead<Effect, BreakFirst, true>(sc, plan, j, j1, block + 1, ux, uy, k);
            else same_row_ahead<Effect, BreakFirst, false>(sc, plan, j, j1, block + 1, ux, uy, k);
          }
          const int edge = tile_edge(block, tile);
          const std::vector<Run>& runs = edge < 0 ? plan.runs : plan.edge_runs[edge];
          if (interior_pack(block)) sum_pack<Effect, BreakFirst, true>(sc, plan, runs, j, j1, block, ux, uy, by, ax, ay, k);
          else sum_pack<Effect, BreakFirst, false>(sc, plan, runs, j, j1, block, ux, uy, by, ax, ay, k);
        }
      }
    }
  }

  template <class Effect, bool BreakFirst> void run(const S* ux, const S* uy, const S* by, S* ax, S* ay) {
    const int threads = std::max(1, std::min(omp_get_max_threads(), geo_.ny));
    if (int(scratch_.size()) < threads) scratch_.resize(threads);
    if (int(band_starts_.size()) != threads + 1) {  // first evaluation, or another thread count
      band_starts_.resize(threads + 1);
      for (int b = 0; b <= threads; ++b) band_starts_[b] = band_start(b, threads);
      band_seconds_.assign(threads, 0.0);
      steps_since_move_ = 0;
    }
    int team = threads;
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      if (t == 0) team = nt;  // fewer than asked inside another parallel region: the static split
      const int j0 = nt == threads ? band_starts_[t] : band_start(t, nt);
      const int j1 = nt == threads ? band_starts_[t + 1] : band_start(t + 1, nt);
      Scratch& sc = scratch_[t];
      if (sc.ring.size() != ring_size()) sc.ring.assign(ring_size(), S(0));  // padding stays zero
      sc.events.clear();
      const double start = omp_get_wtime();
      run_band<Effect, BreakFirst>(sc, j0, j1, ux, uy, by, ax, ay);
      sc.seconds = omp_get_wtime() - start;
    }
    if constexpr (!std::is_same_v<Effect, NoFracture>) apply_breaks();
    rebalance(team);
  }

  // Moves band edges toward the faster thread. On this shared machine one core is often slower
  // than the other for seconds at a time (another guest on it), and with fixed bands the whole
  // step waits for the slower one. Which rows a thread evaluates never changes the bits (see the
  // top), so the bands may follow the threads' speeds. Smoothed times, one row per move, only
  // for a difference of more than 2.5 rows' time (a step's time varies by a few % from step to
  // step) and a pause after each move (it costs the two bands their cached row plans).
  void rebalance(int team) {
    if (team < 2 || int(band_seconds_.size()) != team) return;
    for (int t = 0; t < team; ++t) band_seconds_[t] = 0.75 * band_seconds_[t] + 0.25 * scratch_[t].seconds;
    constexpr int kPauseSteps = 16;
    if (++steps_since_move_ < kPauseSteps) return;
    for (int b = 1; b < team; ++b) {
      const int below = band_starts_[b] - band_starts_[b - 1], above = band_starts_[b + 1] - band_starts_[b];
      const double slow_below = band_seconds_[b - 1] - band_seconds_[b];
      if (below > 1 && slow_below > 2.5 * band_seconds_[b - 1] / below) --band_starts_[b];
      else if (above > 1 && -slow_below > 2.5 * band_seconds_[b] / above) ++band_starts_[b];
      else continue;
      steps_since_move_ = 0;
    }
  }

  // The broken-bond energies of this evaluation, added per node in its family order.
  void apply_breaks() {
    std::size_t total = 0;
    for (const Scratch& sc : scratch_) total += sc.events.size();
    if (total == 0) return;
    events_.clear();
    for (const Scratch& sc : scratch_) events_.insert(events_.end(), sc.events.begin(), sc.events.end());
    std::sort(events_.begin(), events_.end());
    for (const BreakEvent& e : events_) broken_energy_[e.node] += e.energy;
    if (law_.model == FractureModel::DamageDependent)
      for (const BreakEvent& e : events_) node_critical_[e.node] = law_.damage_dependent(node_damage(e.node));
  }

  StencilGeometry<S> geo_;
  LawConstants<S> law_;
  std::int64_t nodes_ = 0, entries_ = 0;
  int words_ = 1;
  bool mirrored_ = false;
  std::vector<int> order_[2], position_[2];
  std::vector<std::int64_t> ring_row_;
  std::int64_t ring_rows_ = 0;
  std::vector<std::uint32_t> forward_bits_, backward_bits_;  // [word][node]: intact, at each end
  std::vector<std::uint32_t> initial_forward_bits_, initial_backward_bits_;  // the bonds the grid has
  std::vector<std::int32_t> initial_bonds_, precrack_bonds_;
  std::vector<S> broken_energy_;  // per node, this end's shares, in the order they broke
  std::vector<S> node_critical_;  // per node, damage-dependent model only
  std::vector<Scratch> scratch_;  // per thread
  std::vector<int> band_starts_;      // first row of each thread's band, then ny (rebalance)
  std::vector<double> band_seconds_;  // smoothed time of each band's evaluation
  int steps_since_move_ = 0;
  int tile_blocks_override_ = 0;  // set_tile_blocks
  std::vector<BreakEvent> events_;
  struct EnergyScratch {
    Scratch sc;
    RowPlan plan;
    AlignedVector<S> cross;  // per position, terms of crossing bonds
    std::vector<const S*> source;
  };
  mutable std::vector<EnergyScratch> energy_scratch_;  // per thread, for energy_density (const)
};

// W_i = 1/2 sum_j Wide(c s^2 |xi| / 2 V) over the intact entries in i's family order, as the
// reference sums it. Each bond's term is computed once (s is the same bits from both ends) and
// added at both ends; the Wide sums run eight nodes at a time so that the (x87) additions of
// different nodes overlap: eight fill the x87 stack without spills, and took 14 % less time
// than four in the diagnostics benchmark (bench/notes.md).
template <class S, class Acc>
void FastKernel<S, Acc>::energy_density(const S* ux, const S* uy, std::vector<Wide<S>>& out) const {
  using Wd = Wide<S>;
  const int K = geo_.slots, nx = geo_.nx, ny = geo_.ny, pitch = geo_.pitch;
  out.resize(nodes_);  // every element is written below
  const int threads = std::max(1, std::min(omp_get_max_threads(), ny));
  if (int(energy_scratch_.size()) < threads) energy_scratch_.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int j0 = band_start(t, nt), j1 = band_start(t + 1, nt);
    // Buffers kept from call to call (every row region is rewritten before it is read; the
    // padding stays zero), so that an energy sample does not pay for fresh pages.
    EnergyScratch& es = energy_scratch_[t];
    Scratch& sc = es.sc;
    RowPlan& plan = es.plan;
    if (sc.ring.size() != ring_size()) sc.ring.assign(ring_size(), S(0));
    AlignedVector<S>& cross = es.cross;
    if (cross.size() != std::size_t(K) * pitch) cross.assign(std::size_t(K) * pitch, S(0));
    std::vector<const S*>& source = es.source;
    const V c_volume = P::broadcast(law_.c_volume), half = P::broadcast(S(0.5));
    auto term = [&](const NodePack& np, const RowTerm& rt, const Words& bits) {
      const Stretch st = stretch(np, rt);
      // The reference's c s s |xi| / 2: x / 2 and x * 0.5 are the same real number, so their
      // correctly rounded results are the same bits (subnormals included); one division less.
      const V e = c_volume * st.s * st.s * st.xi_length * half;
      return P::select(P::test_mask(bits, rt.bit), e, P::zero());
    };
    for (int j = j0; j < j1; ++j) {
      plan_row(plan, sc, j, j0, ux, uy);
      for (int block = 0; block < geo_.blocks; ++block) {
        const NodePack np = load_nodes(j, block, ux, uy, false);
        for (int p = 0; p < K; ++p) {
          const RowTerm& rt = plan.terms[p];
          if (rt.kind == Kind::OwnCompute || rt.kind == Kind::OwnLoad)
            P::store(rt.wx + np.i0, term(np, rt, np.forward[rt.word]));
          else if (rt.kind == Kind::CrossCompute)
            P::store(cross.data() + std::size_t(p) * pitch + geo_.lead + np.i0, term(np, rt, np.backward[rt.word]));
        }
      }
      source.clear();
      for (int p = 0; p < K; ++p) {
        const RowTerm& rt = plan.terms[p];
        switch (rt.kind) {
          case Kind::Skip: break;
          case Kind::OwnCompute:
          case Kind::OwnLoad: source.push_back(rt.wx); break;
          case Kind::PartnerLoad: source.push_back(rt.tx); break;
          case Kind::CrossCompute: source.push_back(cross.data() + std::size_t(p) * pitch + geo_.lead); break;
        }
      }
      Wd* row_out = out.data() + std::int64_t(j) * nx;
      int i = 0;
      constexpr int kChains = 8;  // nodes summed together (see above)
      for (; i + kChains <= nx; i += kChains) {
        Wd w[kChains];
        for (int c = 0; c < kChains; ++c) w[c] = Wd(0);
        for (const S* q : source)
          for (int c = 0; c < kChains; ++c) w[c] += Wd(q[i + c]);
        for (int c = 0; c < kChains; ++c) row_out[i + c] = w[c] * Wd(0.5);  // = w / 2 bit for bit, as above
      }
      for (; i < nx; ++i) {
        Wd w(0);
        for (const S* q : source) w += Wd(q[i]);
        row_out[i] = w * Wd(0.5);
      }
    }
  }
}

}  // namespace brittle
