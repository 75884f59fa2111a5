#pragma once
// The fast kernel's strain energy density, W_i = 1/2 sum_j Wide(c s^2 |xi| / 2 V) over the
// intact entries in i's family order, as the reference sums it. Each bond's term is computed
// once (s is the same bits from both ends, pack_loop.hpp) and added at both ends, on the same
// row plans and ring buffers as the forces (row_plan.hpp). The Wide sums run eight nodes at a
// time so that the (x87) additions of different nodes overlap: eight fill the x87 stack
// without spills (bench/notes.md).
#include "kernel/bond_state.hpp"
#include "kernel/cache_aligned.hpp"
#include "kernel/pack_loop.hpp"
#include "kernel/row_plan.hpp"
#include "kernel/schedule.hpp"
#include "kernel/stencil_geometry.hpp"

#include <omp.h>

#include <vector>

namespace brittle {

template <class S> class EnergyDensity {
  using P = simd::Pack<S>;
  using V = typename P::V;
  using Words = typename P::Words;

 public:
  void operator()(const StencilGeometry<S>& geo, const BondState<S>& bonds, const RowPlanner<S>& planner,
                  const Schedule& schedule, const S& c_volume, StretchForm form, int threads, const S* ux, const S* uy,
                  std::int64_t u_first, std::vector<Wide<S>>& out) {
    using Wd = Wide<S>;
    const int K = geo.slots, nx = geo.nx, pitch = geo.pitch;
    out.resize(bonds.nodes());  // every element is written below
    const int team = schedule.threads_for(threads);
    if (int(scratch_.size()) < team) scratch_.resize(team);
#pragma omp parallel num_threads(team)
    {
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      // The schedule's rows: all of them, or a process's share of a split run (the other rows of
      // `out` are left as they were).
      const int first = schedule.rows_first(), end = schedule.rows_end();
      const int j0 = schedule.band_start_in(t, nt, first, end), j1 = schedule.band_start_in(t + 1, nt, first, end);
      // Buffers kept from call to call (every row region is rewritten before it is read; the
      // padding stays zero), so that an energy sample does not pay for fresh pages.
      Scratch& es = scratch_[t];
      ThreadScratch<S>& sc = es.sc;
      RowPlan<S>& plan = es.plan;
      if (sc.ring.size() != planner.ring_size()) sc.ring.assign(planner.ring_size(), S(0));
      AlignedVector<S>& cross = es.cross;
      if (cross.size() != std::size_t(K) * pitch) cross.assign(std::size_t(K) * pitch, S(0));
      std::vector<const S*>& source = es.source;
      const V c_vol = P::broadcast(c_volume), half = P::broadcast(S(0.5));
      auto term = [&](const NodePack<S>& np, const RowTerm<S>& rt, const Words& bits) {
        V s, xi_length;
        if (form == StretchForm::Stable) {
          const Stretch<S, StretchForm::Stable> st =
              stretch<StretchForm::Stable>(geo, reach<false, StretchForm::Stable>(geo, np, rt), rt, np.i0);
          s = st.bond.value(), xi_length = st.xi_length;
        } else {
          const Stretch<S> st = stretch(geo, reach<false>(geo, np, rt), rt, np.i0);
          s = st.bond.value(), xi_length = st.xi_length;
        }
        // The reference's c s s |xi| / 2: x / 2 and x * 0.5 are the same real number, so their
        // correctly rounded results are the same bits (subnormals included); one division less.
        const V e = doubled_bond_energy(c_vol, s, xi_length) * half;
        return P::select(P::test_mask(bits, rt.bit), e, P::zero());
      };
      for (int j = j0; j < j1; ++j) {
        planner.plan_row(plan, sc, j, j0, ux, uy, u_first, bonds.critical());
        for (int block = 0; block < geo.blocks; ++block) {
          const NodePack<S> np = load_nodes(geo, bonds, j, block, ux, uy, u_first, false);
          for (int p = 0; p < K; ++p) {
            const RowTerm<S>& rt = plan.terms[p];
            if (rt.kind == TermKind::OwnCompute || rt.kind == TermKind::OwnLoad)
              P::store(rt.wx + np.i0, term(np, rt, np.forward[rt.word]));
            else if (rt.kind == TermKind::CrossCompute)
              P::store(cross.data() + std::size_t(p) * pitch + geo.lead + np.i0, term(np, rt, np.backward[rt.word]));
          }
        }
        source.clear();
        for (int p = 0; p < K; ++p) {
          const RowTerm<S>& rt = plan.terms[p];
          switch (rt.kind) {
            case TermKind::Skip: break;
            case TermKind::OwnCompute:
            case TermKind::OwnLoad: source.push_back(rt.wx); break;
            case TermKind::PartnerLoad: source.push_back(rt.tx); break;
            case TermKind::CrossCompute: source.push_back(cross.data() + std::size_t(p) * pitch + geo.lead); break;
          }
        }
        Wd* row_out = out.data() + std::int64_t(j) * nx;
        int i = 0;
        constexpr int kChains = 8;  // nodes summed together (see the top)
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

 private:
  struct Scratch {
    ThreadScratch<S> sc;
    RowPlan<S> plan;
    AlignedVector<S> cross;  // per position, terms of crossing bonds
    std::vector<const S*> source;
  };
  std::vector<Scratch> scratch_;  // per thread
};

}  // namespace brittle
