#pragma once
// A row's family order resolved into pointers, and the ring buffers that carry bond terms
// from the row that evaluates a bond to the row of its other end.
//
// Position p of a node's family order visits search slot order[p] (the mirrored order swaps
// the sign of dj below the crack line). Rows are processed bottom to top; the terms of the
// bonds a row owns (its forward slots) wait in small ring buffers, one per forward slot,
// dj + 1 rows deep, until the partner row, at most `radius` rows up, adds them negated. A
// row's plan says for each position what the pack loop does (TermKind) and where it reads.
#include "kernel/bond_state.hpp"
#include "kernel/cache_aligned.hpp"
#include "kernel/force_kernel.hpp"
#include "kernel/schedule.hpp"
#include "kernel/stencil_geometry.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace brittle {

// What one position of a row's family order does for a pack of nodes.
enum class TermKind : std::uint8_t {
  Skip,          // the partner row is off the grid: no entry
  OwnCompute,    // forward slot, partner in a row above: evaluate, keep the term for the partner
  OwnLoad,       // forward slot in the same row: evaluated just ahead (same_row_ahead), reload it
  PartnerLoad,   // backward slot: the partner evaluated it; add its term negated
  CrossCompute,  // backward slot whose partner row belongs to another thread: evaluate here
};

template <class S> struct RowTerm {
  TermKind kind = TermKind::Skip;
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

// Consecutive positions of one kind and one bond-bit word: the pack loop switches once per run,
// not per position, so that its branches are loop branches the predictor learns and a run's
// bond bits stay in a register (bench/notes.md).
struct TermRun {
  TermKind kind;
  unsigned word;   // the positions' word of bond bits (RowTerm::word)
  int begin, end;  // positions [begin, end) of RowPlan::terms
};

template <class S> struct RowPlan {
  std::vector<RowTerm<S>> terms, same_row;
  std::vector<TermRun> runs;     // the row's positions in order, Skip positions left out
  // The same for a pack at a column tile's edge (Schedule): partner terms whose owners may lie
  // in another tile are evaluated here. [0] the tile's first pack (owners to the left),
  // [1] its last pack (owners to the right), [2] a one-pack tile (both).
  std::vector<TermRun> edge_runs[3];
};

// One thread's working memory, kept from evaluation to evaluation.
template <class S> struct ThreadScratch {
  AlignedVector<S> ring;     // per forward slot, dj + 1 rows of (x terms, y terms), each `pitch` long
  std::vector<BreakEvent<S>> events;
  // The band's row plans, reused from step to step while the band and the arrays stay the same.
  std::vector<RowPlan<S>> plans;
  int plans_j0 = -1, plans_j1 = -1;
  const S* plans_ux = nullptr;
  const S* plans_uy = nullptr;
  std::int64_t plans_u_first = -1;
  const S* plans_ring = nullptr;
};

template <class S> class RowPlanner {
 public:
  RowPlanner(const StencilGeometry<S>& geo, FamilyOrder order) : geo_(geo), mirrored_(order == FamilyOrder::Mirrored) {
    for (int o = 0; o < 2; ++o) {  // o = 0 search, 1 mirrored
      order_[o].resize(geo.slots);
      position_[o].resize(geo.slots);
      for (int p = 0; p < geo.slots; ++p) {
        const Offset s = geo.stencil[p];
        order_[o][p] = o == 0 ? p : stencil_index(geo.stencil, s.di, -s.dj);
      }
      for (int p = 0; p < geo.slots; ++p) position_[o][order_[o][p]] = p;
    }
    ring_row_.resize(geo.half);
    for (int f = 0; f < geo.half; ++f) {
      ring_row_[f] = ring_rows_;
      ring_rows_ += geo.forward[f].dj + 1;
    }
  }

  // Where search slot `slot` comes in the family order of row j's nodes.
  int position(int j, int slot) const { return position_[order_of_row(j)][slot]; }
  std::size_t ring_size() const { return std::size_t(ring_rows_) * 2 * geo_.pitch; }

  // Row j's plan: band [j0, j1) is this thread's; ux and uy hold the nodes from `u_first` on
  // (ForceKernel::set_state_first_node); `critical` the nodes' s_crit (the plate's) or nullptr.
  void plan_row(RowPlan<S>& plan, ThreadScratch<S>& sc, int j, int j0, const S* ux, const S* uy, std::int64_t u_first,
                const S* critical) const {
    const int K = geo_.slots, F = geo_.half, nx = geo_.nx, ny = geo_.ny;
    const auto& order = order_[order_of_row(j)];
    plan.terms.resize(K);
    plan.same_row.clear();
    for (int p = 0; p < K; ++p) {
      const int s = order[p];
      RowTerm<S>& t = plan.terms[p];
      const bool own = s >= F;
      t.f = own ? s - F : F - 1 - s;
      const Offset o = geo_.forward[t.f];
      t.column = own ? o.di : -o.di;
      t.partner_row = own ? j + o.dj : j - o.dj;
      if (t.partner_row < 0 || t.partner_row >= ny) {
        t.kind = TermKind::Skip;
        continue;
      }
      t.word = unsigned(t.f) / 32;
      t.bit = 1u << (unsigned(t.f) % 32);
      const std::int64_t partner0 = std::int64_t(t.partner_row) * nx + t.column;  // partner of column 0
      t.ux = ux + (partner0 - u_first);
      t.uy = uy + (partner0 - u_first);
      t.x = geo_.x() + t.column;
      t.critical = critical ? critical + partner0 : nullptr;
      t.xi_y = geo_.xi_y(j, t.partner_row - j);
      if (own) {
        t.kind = o.dj == 0 ? TermKind::OwnLoad : TermKind::OwnCompute;
        set_length(t, j, 0);
        t.wx = ring_x(sc, t.f, j);
        t.tx = t.wx;
        if (o.dj == 0) {
          // The search order's dj = 0 slots come first (di > 0, at most 9): same_row_ahead keeps
          // their bits, word 0, in a register.
          if (t.word != 0) throw std::logic_error("fast kernel: a same-row slot outside bond word 0");
          plan.same_row.push_back(t);
        }
      } else if (t.partner_row < j0) {
        t.kind = TermKind::CrossCompute;
        set_length(t, t.partner_row, -o.di);
      } else {
        t.kind = TermKind::PartnerLoad;
        t.tx = ring_x(sc, t.f, t.partner_row) - o.di;
        set_length(t, t.partner_row, -o.di);  // for tile edges, where it is evaluated here
      }
    }
    auto runs_of = [&](std::vector<TermRun>& runs, int edge) {
      runs.clear();
      for (int p = 0; p < K; ++p) {
        const TermKind kind = edge < 0 ? plan.terms[p].kind : tile_edge_kind(plan.terms[p], edge);
        if (kind == TermKind::Skip) continue;
        const unsigned word = plan.terms[p].word;
        if (!runs.empty() && runs.back().kind == kind && runs.back().word == word && runs.back().end == p) ++runs.back().end;
        else runs.push_back({kind, word, p, p + 1});
      }
    };
    runs_of(plan.runs, -1);
    for (int edge = 0; edge < 3; ++edge) runs_of(plan.edge_runs[edge], edge);
  }

 private:
  int order_of_row(int j) const { return mirrored_ && j < geo_.ny / 2 ? 1 : 0; }
  S* ring_x(ThreadScratch<S>& sc, int f, int row) const {
    const int depth = geo_.forward[f].dj + 1;
    return sc.ring.data() + std::size_t(ring_row_[f] + row % depth) * 2 * geo_.pitch + geo_.lead;
  }
  // The |xi| of t's bond for column i at [i] of t.length (and of t.length_steps): slot t.f from
  // its lower end in row `row`, whose column is `shift` columns from this end's.
  void set_length(RowTerm<S>& t, int row, int shift) const {
    t.length = geo_.length(t.f, row) + shift;
    if (geo_.steps_exact) {
      t.length_steps = geo_.length_step(t.f, row) + shift;
      t.length_base = geo_.length_step_base(t.f, row);
    }
  }
  static TermKind tile_edge_kind(const RowTerm<S>& t, int edge) {
    return t.kind == TermKind::PartnerLoad && evaluated_at_tile_edge(edge, t.column) ? TermKind::CrossCompute : t.kind;
  }

  const StencilGeometry<S>& geo_;
  bool mirrored_;
  std::vector<int> order_[2], position_[2];
  std::vector<std::int64_t> ring_row_;  // per forward slot, its first row in the ring
  std::int64_t ring_rows_ = 0;
};

}  // namespace brittle
