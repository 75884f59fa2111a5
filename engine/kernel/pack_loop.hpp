#pragma once
// One pack of nodes of one row, from geometry to force: the reference kernel's entry
// (reference_kernel.hpp), stretch, fracture test and force term, for W neighbouring nodes at
// once (simd.hpp; each lane is the scalar arithmetic), and each node's sum in its family order.
// Why the bits are the reference's:
//
// * One evaluation per bond. A bond is evaluated by its lower end (its forward slot) and its
//   force term is used with a minus sign at the other end. The reference's per-entry values
//   are exactly antisymmetric: eta = u_m - u_n and xi = x_m - x_n negate exactly, so does
//   r = xi + eta (round-to-nearest is symmetric), |r| = sqrt(rx rx + ry ry), |xi|, s and
//   c V s / |r| are the same bits from both ends, so the other end's term coef * (-r) is
//   exactly -(coef * r). The fracture test s > s_crit is the same from both ends
//   (min(s_crit(D_i), s_crit(D_j)) picks the same positive value in either order). A bond
//   whose other end is in another band or tile is evaluated at both ends (schedule.hpp).
// * Every node sums its own terms in its own family order with its own accumulator
//   (row_plan.hpp says where each term comes from).
// * Missing bonds (edges, pre-crack) and broken ones contribute a +-0 term instead of being
//   skipped, so whole packs of nodes run the same instructions. That is the same sum: one that
//   starts at +0 is never -0 (x + y is -0 only when both are -0), so sum + (+-0) == sum; in
//   KahanSum t == sum, and comp += (sum - t) + (+-0) adds +0, leaving comp unchanged. (Only a
//   non-finite sum would differ, through inf - inf in the compensation; such a run is stopped
//   as non-finite either way.)
// * Breaks are rare: the loops only collect a run's break lanes, and the run is evaluated
//   again (the same bits) to record them as events (bond_state.hpp).
#include "kernel/bond_state.hpp"
#include "kernel/row_plan.hpp"
#include "kernel/schedule.hpp"
#include "kernel/simd.hpp"
#include "kernel/stencil_geometry.hpp"
#include "model/bond_law.hpp"
#include "model/fracture_effects.hpp"
#include "model/stretch_form.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>

namespace brittle {

// A pack of nodes of one row: their lanes of u, x, s_crit and bond bits.
template <class S> struct NodePack {
  using P = simd::Pack<S>;
  int i0 = 0, count = 0;
  typename P::V ux, uy, x, critical;
  typename P::Words forward[kMaxBondWords], backward[kMaxBondWords];
};

template <class S>
BRITTLE_ALWAYS_INLINE NodePack<S> load_nodes(const StencilGeometry<S>& geo, const BondState<S>& bonds, int j, int block,
                                             const S* ux, const S* uy, std::int64_t u_first, bool need_critical) {
  using P = simd::Pack<S>;
  NodePack<S> np;
  const int nx = geo.nx;
  np.i0 = block * P::width;
  np.count = std::min(P::width, nx - np.i0);
  const std::int64_t n0 = std::int64_t(j) * nx + np.i0;
  np.ux = P::load_lanes(ux + (n0 - u_first), 0, np.count);
  np.uy = P::load_lanes(uy + (n0 - u_first), 0, np.count);
  np.x = P::load(geo.x() + np.i0);
  np.critical = need_critical ? P::load_lanes(bonds.critical() + n0, 0, np.count) : P::zero();
  for (int w = 0; w < bonds.words(); ++w) {
    np.forward[w] = P::load_words(bonds.forward_words(w) + n0, np.count);
    np.backward[w] = P::load_words(bonds.backward_words(w) + n0, np.count);
  }
  return np;
}

// A partner quantity for the pack's lanes: element [i] of `at` belongs to column i's partner.
// Interior packs (every partner column of every lane on the grid) load without lane masks.
template <bool Interior, class S>
BRITTLE_ALWAYS_INLINE typename simd::Pack<S>::V partner_lanes(const StencilGeometry<S>& geo, const S* at, int i0, int column) {
  using P = simd::Pack<S>;
  if constexpr (Interior) return P::load(at + i0);
  else return P::load_lanes(at + i0, -(i0 + column), geo.nx - (i0 + column));  // partners on the grid
}

// The reference's stretch of an entry, for the pack's nodes and their partners at t.column:
// eta first, then xi + eta (docs/problem.md, "Model"), |xi| from the table. In two halves, so that a loop
// can start several square roots before their divisions (PackLoop::sum_pack). The stable form
// (numerics.stretch) also carries its numerator and denominator (model/bond_law.hpp).
template <class S, StretchForm F = StretchForm::Difference> struct Reach {  // up to the square root: r = xi + eta and |r|
  typename simd::Pack<S>::V rx, ry, length;
};
template <class S> struct Reach<S, StretchForm::Stable> {
  typename simd::Pack<S>::V rx, ry, length, num;
};
template <class S, StretchForm F = StretchForm::Difference> struct Stretch {
  typename simd::Pack<S>::V rx, ry, length, xi_length;
  BondStretch<simd::Pack<S>, F> bond;  // s itself only where energies need it (stable form)
};
template <bool Interior, StretchForm F = StretchForm::Difference, class S>
BRITTLE_ALWAYS_INLINE Reach<S, F> reach(const StencilGeometry<S>& geo, const NodePack<S>& np, const RowTerm<S>& t) {
  using P = simd::Pack<S>;
  Reach<S, F> r;
  const auto ex = partner_lanes<Interior>(geo, t.ux, np.i0, t.column) - np.ux;
  const auto ey = partner_lanes<Interior>(geo, t.uy, np.i0, t.column) - np.uy;
  const auto xi_x = [&] {  // geometry: rounded to nearest, as the reference's stored xi (stochastic rounding)
    const RoundToNearest<S> nearest;
    return P::load(t.x + np.i0) - np.x;
  }();
  r.rx = xi_x + ex;
  r.ry = P::broadcast(t.xi_y) + ey;
  r.length = P::square_root(r.rx * r.rx + r.ry * r.ry);
  if constexpr (F == StretchForm::Stable) r.num = stable_numerator(xi_x, P::broadcast(t.xi_y), ex, ey);
  return r;
}
template <StretchForm F = StretchForm::Difference, class S>
BRITTLE_ALWAYS_INLINE Stretch<S, F> stretch(const StencilGeometry<S>& geo, const Reach<S, F>& r, const RowTerm<S>& t, int i0) {
  using P = simd::Pack<S>;
  Stretch<S, F> b;
  b.rx = r.rx, b.ry = r.ry, b.length = r.length;
  if constexpr (P::has_length_steps)  // a quarter or half of the bytes (stencil_geometry.hpp)
    b.xi_length = geo.steps_exact ? P::from_steps(t.length_steps + i0, t.length_base) : P::load(t.length + i0);
  else
    b.xi_length = P::load(t.length + i0);
  if constexpr (F == StretchForm::Stable) b.bond = {r.num, stable_denominator(b.xi_length, b.length)};
  else b.bond = {difference_stretch(b.length, b.xi_length)};
  return b;
}

// The law's constants as packs, held in registers through a row (passed by value to the loops:
// a store of the terms could alias the law for all the compiler knows, so it would reload them
// per bond).
template <class S> struct PackConstants {
  typename simd::Pack<S>::V c_volume, s0, density;
  std::int64_t u_first = 0;  // the first node of the arrays of u, b and a
};

template <class S, class Acc, StretchForm Form = StretchForm::Difference> class PackLoop {
  using P = simd::Pack<S>;
  using V = typename P::V;
  using M = typename P::M;
  using Words = typename P::Words;
  static constexpr int W = P::width;

  // With one lane the scalar accumulator itself; with packs its lane-wise twin.
  struct ScalarSum {
    Acc acc;
    void add(const S& x) { acc.add(x); }
    void add_negated(const S& x) { acc.add(-x); }
    S value() const { return acc.value(); }
  };
  using Sum = std::conditional_t<W == 1, ScalarSum, simd::LaneSum<P, Acc::kind>>;
  using Term = RowTerm<S>;

 public:
  struct Bond {
    V fx, fy, s, length;
    M broke;
  };
  using Constants = PackConstants<S>;

  PackLoop(const StencilGeometry<S>& geo, BondState<S>& bonds, const RowPlanner<S>& planner, const Schedule& schedule,
           const LawConstants<S>& law, const RoundingClock& clock = {})
      : geo_(geo), bonds_(bonds), planner_(planner), schedule_(schedule), law_(law),
        bond_kind_(clock, RoundingSiteKind::Bond), node_kind_(clock, RoundingSiteKind::NodeSum) {}

  // `u_first`: the first node the arrays of u, b and a hold (ForceKernel::set_state_first_node).
  Constants constants(std::int64_t u_first) const {
    return {P::broadcast(law_.c_volume), P::broadcast(law_.s0), P::broadcast(law_.density), u_first};
  }

  // The reference's entry: force term, and whether the bond breaks in this evaluation.
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE Bond evaluate(const NodePack<S>& np, const Term& t, const Reach<S, Form>& r, const Words& bits,
                                      const Constants& k) const {
    const Stretch<S, Form> st = stretch<Form>(geo_, r, t, np.i0);
    const M exists = P::test_mask(bits, t.bit);
    M keep = exists, broke = P::none();
    if constexpr (Effect::breaks) {
      const V critical = Effect::template critical<P>(k.s0, [&] {
        return std::pair{np.critical, partner_lanes<Interior>(geo_, t.critical, np.i0, t.column)};
      });
      const M over = exceeds(st.bond, critical);
      broke = P::both(exists, over);
      if constexpr (BreakFirst) keep = P::but_not(exists, over);
    }
    const V coefficient = force_coefficient(st.bond, k.c_volume, st.length);
    return {P::select(keep, coefficient * st.rx, P::zero()), P::select(keep, coefficient * st.ry, P::zero()),
            st.bond.value(), st.xi_length, broke};
  }

  // A bond this pack owns: its term, also left in the ring for the partner row, and its break
  // lanes noted in `broke` (see record_if_broke).
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE Bond evaluate_owned(const NodePack<S>& np, const Term& t, const Reach<S, Form>& r, const Words& bits,
                                            const Constants& k, std::ptrdiff_t y_offset, M& broke) const {
    const Bond b = evaluate<Effect, BreakFirst, Interior>(np, t, r, bits, k);
    S* const wait = t.wx + np.i0;  // read once: for all GCC knows, the first store could change t.wx
    P::store(wait, b.fx);
    P::store(wait + y_offset, b.fy);
    if constexpr (Effect::breaks) broke = P::either(broke, b.broke);
    return b;
  }

  // Same-row bonds (dj = 0) of pack `block` are evaluated one pack ahead of the sums: the pack
  // before needs the terms of the bonds its nodes' left neighbours own, which lie in this pack.
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE void same_row_ahead(ThreadScratch<S>& sc, const RowPlan<S>& plan, int j, int j1, int block,
                                            const S* ux, const S* uy, const Constants& k) {
    const NodePack<S> np = load_nodes(geo_, bonds_, j, block, ux, uy, k.u_first, Effect::reads_node_critical);
    const std::ptrdiff_t y_offset = geo_.pitch;  // a local: geo_.pitch would be reloaded after each store
    // The same-row slots are all in bond word 0 (RowPlanner::plan_row), which stays in a register.
    M broke = P::none();
    for (const Term& t : plan.same_row)
      in_bond_site(np, j, t, [&] {
        return evaluate_owned<Effect, BreakFirst, Interior>(np, t, reach<Interior, Form>(geo_, np, t), np.forward[0], k,
                                                            y_offset, broke);
      });
    record_if_broke<Effect, BreakFirst, Interior>(broke, sc, j, j1, np, plan.same_row.data(),
                                                  plan.same_row.data() + plan.same_row.size(), np.forward[0], false, k);
  }

  // One pack of row j: every node's force sum in its family order, then a = F / rho.
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE void sum_pack(ThreadScratch<S>& sc, const RowPlan<S>& plan, const std::vector<TermRun>& runs, int j,
                                      int j1, int block, const S* ux, const S* uy, const S* by, S* ax, S* ay,
                                      const Constants& k) {
    const NodePack<S> np = load_nodes(geo_, bonds_, j, block, ux, uy, k.u_first, Effect::reads_node_critical);
    const std::ptrdiff_t y_offset = geo_.pitch;  // a ring row holds the x terms, then the y terms
    // Stochastic rounding (core/stochastic_rounding.hpp): each lane's node's sums are a site,
    // the reference kernel's; nothing for other scalars.
    [[maybe_unused]] const RoundingSite<S, W> node_site = node_rounding_site<S, W>(node_kind_, std::int64_t(j) * geo_.nx + np.i0);
    Sum sx, sy;
    M broke = P::none();  // lanes of the current run whose bonds broke (record_run_breaks)
    for (const TermRun& run : runs) {
      const Term* t = plan.terms.data() + run.begin;
      const Term* const end = plan.terms.data() + run.end;
      switch (run.kind) {
        case TermKind::Skip: break;  // not in runs; listed for the switch's completeness
        case TermKind::OwnLoad:
          for (; t != end; ++t) {
            sx.add(P::load(t->tx + np.i0));
            sy.add(P::load(t->tx + y_offset + np.i0));
          }
          break;
        case TermKind::PartnerLoad:
          // Unrolled: a partner term is a load and an add on the sum's chain, so the loop's own
          // pointer step and branch were a third of its instructions (bench/notes.md).
#pragma GCC unroll 4
          for (; t != end; ++t) {
            sx.add_negated(P::load(t->tx + np.i0));
            sy.add_negated(P::load(t->tx + y_offset + np.i0));
          }
          break;
        case TermKind::OwnCompute:
        {
          const Words bits = np.forward[run.word];
          // Eight square roots first, then their bonds' divisions and terms in order (the same
          // order of additions): the divider gets independent work while each bond's chain of
          // square root, division and division runs out (bench/notes.md). Scalar types one bond
          // at a time: a long double Reach kept in memory would cost x87 stores and loads. (A
          // stochastic draw depends on its site and operands, not on what ran before, so the
          // bond's two halves may each open its site.)
          constexpr int kChunk = W == 1 ? 1 : 8;
          Reach<S, Form> r[kChunk];
          while (t != end) {
            const int n = int(std::min<std::ptrdiff_t>(kChunk, end - t));
            for (int q = 0; q < n; ++q) r[q] = in_bond_site(np, j, t[q], [&] { return reach<Interior, Form>(geo_, np, t[q]); });
            for (int q = 0; q < n; ++q) {
              const Bond b = in_bond_site(np, j, t[q], [&] {
                return evaluate_owned<Effect, BreakFirst, Interior>(np, t[q], r[q], bits, k, y_offset, broke);
              });
              sx.add(b.fx);
              sy.add(b.fy);
            }
            t += n;
          }
        }
          record_if_broke<Effect, BreakFirst, Interior>(broke, sc, j, j1, np, plan.terms.data() + run.begin, end,
                                                        np.forward[run.word], false, k);
          break;
        case TermKind::CrossCompute:
          for (const Words bits = np.backward[run.word]; t != end; ++t) {
            const Bond b = in_bond_site(np, j, *t, [&] {
              return evaluate<Effect, BreakFirst, Interior>(np, *t, reach<Interior, Form>(geo_, np, *t), bits, k);
            });
            sx.add(b.fx);
            sy.add(b.fy);
            if constexpr (Effect::breaks) broke = P::either(broke, b.broke);
          }
          record_if_broke<Effect, BreakFirst, Interior>(broke, sc, j, j1, np, plan.terms.data() + run.begin, end,
                                                        np.backward[run.word], true, k);
          break;
      }
    }
    const std::int64_t n0 = std::int64_t(j) * geo_.nx + np.i0 - k.u_first;  // in the window of u, b and a
    P::store_lanes(ax + n0, sx.value() / k.density, np.count);
    P::store_lanes(ay + n0, (sy.value() + P::load_lanes(by + n0, 0, np.count)) / k.density, np.count);
  }

 private:
  // After a run of evaluations [begin, end): its breaks, if a bond of it broke. The loops only
  // collect the break lanes of a run (one mask OR per bond, no branch per bond: bench/notes.md).
  template <class Effect, bool BreakFirst, bool Interior>
  BRITTLE_ALWAYS_INLINE void record_if_broke(M& broke, ThreadScratch<S>& sc, int j, int j1, const NodePack<S>& np,
                                             const Term* begin, const Term* end, const Words& bits, bool cross,
                                             const Constants& k) {
    if constexpr (Effect::breaks)
      if (P::any(broke)) {
        record_run_breaks<Effect, BreakFirst, Interior>(sc, j, j1, np, begin, end, bits, cross, k);
        broke = P::none();
      }
  }

  // Rare: a bond of the run [t, end) broke. Evaluates the run again (the same bits) and records
  // its breaks bond by bond, in the order the per-bond tests did. Nothing between reads the bits
  // it clears: the pack's bits are in registers, and the partners' packs come later in the pass.
  // (The pack by value, as in record_breaks: a reference would keep it in memory in the loops.)
  template <class Effect, bool BreakFirst, bool Interior>
  __attribute__((noinline)) void record_run_breaks(ThreadScratch<S>& sc, int j, int j1, NodePack<S> np, const Term* t,
                                                   const Term* end, Words bits, bool cross, Constants k) {
    for (; t != end; ++t) {
      const Bond b = in_bond_site(np, j, *t, [&] {
        return evaluate<Effect, BreakFirst, Interior>(np, *t, reach<Interior, Form>(geo_, np, *t), bits, k);
      });
      if (P::any(b.broke)) record_breaks(sc, j, j1, np.i0, *t, cross, b.broke, b.s, b.length);
    }
  }

  // Bonds of this pack broke: clear the bits this thread owns and record the energies.
  // (Arguments by value: a reference to the Bond would make the compiler keep every bond's
  // values in memory, which costs 80-bit stores in every long double bond.)
  __attribute__((noinline)) void record_breaks(ThreadScratch<S>& sc, int j, int j1, int i0, const Term& t, bool cross,
                                               M broke, V s_lanes, V length_lanes) {
    const RoundToNearest<S> nearest;  // the broken energies are diagnostics (stochastic rounding)
    const int nx = geo_.nx, F = geo_.half;
    S s[W], length[W];
    P::store(s, s_lanes);
    P::store(length, length_lanes);
    const unsigned lanes = P::lane_bits(broke);
    for (int l = 0; l < W; ++l) {
      if (!((lanes >> l) & 1u)) continue;
      const S energy = broken_end_energy(law_.c_volume, law_.volume, s[l], length[l]);
      const std::int64_t n = std::int64_t(j) * nx + i0 + l;
      if (cross) {  // evaluated at this (upper) end: the owner records its own end
        bonds_.clear_backward(t.word, n, t.bit);
        sc.events.push_back({n, std::int32_t(planner_.position(j, F - 1 - t.f)), energy});
        continue;
      }
      bonds_.clear_forward(t.word, n, t.bit);
      sc.events.push_back({n, std::int32_t(planner_.position(j, F + t.f)), energy});
      if (!schedule_.partner_evaluates(t.partner_row, j1, i0 + l + t.column, -t.column)) {
        const std::int64_t m = std::int64_t(t.partner_row) * nx + i0 + l + t.column;
        bonds_.clear_backward(t.word, m, t.bit);
        sc.events.push_back({m, std::int32_t(planner_.position(t.partner_row, F - 1 - t.f)), energy});
      }
    }
  }

  // f() inside the sites of t's bonds of the pack's nodes (stochastic rounding); just f() for
  // other scalars.
  template <class F> BRITTLE_ALWAYS_INLINE auto in_bond_site(const NodePack<S>& np, int j, const Term& t, F&& f) const {
    if constexpr (is_stochastic<S>) {
      const std::int64_t n = std::int64_t(j) * geo_.nx + np.i0, m = std::int64_t(t.partner_row) * geo_.nx + np.i0 + t.column;
      [[maybe_unused]] const RoundingSite<S, W> site = bond_rounding_site<S, W>(bond_kind_, n, m);
      return f();
    } else {
      return f();
    }
  }

  const StencilGeometry<S>& geo_;
  BondState<S>& bonds_;
  const RowPlanner<S>& planner_;
  const Schedule& schedule_;
  const LawConstants<S>& law_;
  RoundingKind bond_kind_, node_kind_;  // stochastic rounding's keys of this evaluation
};

}  // namespace brittle
