#pragma once
// Full (two-sided) bond lists: every node lists each of its partners, in its family order.
// Each bond is stored at both ends, so each node gathers only its own force (no scatter, no
// races, a fixed order: LAMMPS PERI's "I-J appears twice").
#include "discretization/grid.hpp"
#include "discretization/precrack.hpp"
#include "discretization/precrack_segment.hpp"
#include "discretization/stencil.hpp"
#include "discretization/vertex_grid.hpp"

#include <cstdint>
#include <vector>

namespace brittle {

template <class S> struct Family {
  std::vector<Offset> stencil;              // search order; slot k of the canonical bond state
  std::vector<std::int64_t> first;          // entries of node n: [first[n], first[n + 1])
  std::vector<std::int32_t> partner;        // node index of the other end
  std::vector<std::uint8_t> slot;           // stencil index (search order) of the entry's offset
  std::vector<S> xi_x, xi_y, xi_length;     // reference bond xi = x_partner - x_node, and |xi|
  std::vector<std::int32_t> initial_bonds;  // bonds of each node at t = 0
  std::vector<std::int32_t> precrack_bonds; // bonds of each node the pre-crack never created

  std::int64_t entries() const { return std::int64_t(partner.size()); }
};

// The offsets node n visits, in order: the search order, or (mirrored order, below the crack
// line) the search order with dj negated.
inline const std::vector<Offset>& node_order(const GridShape& shape, FamilyOrder order, int n,
                                             const std::vector<Offset>& search,
                                             const std::vector<Offset>& mirrored) {
  return order == FamilyOrder::Mirrored && shape.below_crack_line(n) ? mirrored : search;
}

// The pre-crack segment in the grid's frame: from the left edge to the centre along the crack line.
template <class S> Segment precrack_segment(const Grid<S>& grid) {
  const GridShape& g = grid.shape;
  if (grid.frame == Frame::Symmetric) return {-g.half_length(), 0.0, 0.0, 0.0};
  return {0.0, g.half_width(), g.half_length(), g.half_width()};
}

// `precrack`: leave out the bonds that cross the pre-crack (precrack.hpp), found by `test`.
template <class S>
Family<S> make_family(const Grid<S>& grid, double horizon_factor, FamilyOrder order, bool precrack,
                      PrecrackTest test = PrecrackTest::Lattice) {
  Family<S> f;
  const GridShape& g = grid.shape;
  const Segment crack = precrack_segment(grid);
  auto crosses = [&](int n, int m, int i, int j, int i2, int j2) {
    if (test == PrecrackTest::Lattice) return bond_crosses_precrack(g.nx, g.ny, i, j, i2, j2);
    return segments_meet(to_double(grid.x[n]), to_double(grid.y[n]), to_double(grid.x[m]), to_double(grid.y[m]), crack);
  };
  f.stencil = grid.vertex ? vertex_stencil(horizon_factor, g.dx, g.dy) : search_order_stencil(horizon_factor);
  const auto mirrored = mirrored_stencil(f.stencil);
  std::vector<std::uint8_t> search_slot(f.stencil.size()), mirrored_slot(f.stencil.size());
  for (size_t k = 0; k < f.stencil.size(); ++k) {
    search_slot[k] = std::uint8_t(k);
    mirrored_slot[k] = std::uint8_t(stencil_index(f.stencil, mirrored[k].di, mirrored[k].dj));
  }
  const std::int64_t n_nodes = g.nodes();
  f.first.assign(n_nodes + 1, 0);
  f.initial_bonds.assign(n_nodes, 0);
  f.precrack_bonds.assign(n_nodes, 0);
  f.partner.reserve(n_nodes * f.stencil.size());
  for (int n = 0; n < n_nodes; ++n) {
    const int i = g.column(n), j = g.row(n);
    const auto& offsets = node_order(g, order, n, f.stencil, mirrored);
    const auto& slots = &offsets == &mirrored ? mirrored_slot : search_slot;
    for (size_t k = 0; k < offsets.size(); ++k) {
      const Offset o = offsets[k];
      const int i2 = i + o.di, j2 = j + o.dj;
      if (i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
      const int m = g.index(i2, j2);
      if (precrack && crosses(n, m, i, j, i2, j2)) {
        ++f.precrack_bonds[n];
        continue;
      }
      f.partner.push_back(m);
      f.slot.push_back(slots[k]);
      const S xx = grid.x[m] - grid.x[n];
      const S xy = grid.y[m] - grid.y[n];
      f.xi_x.push_back(xx);
      f.xi_y.push_back(xy);
      f.xi_length.push_back(sqrt(xx * xx + xy * xy));
      ++f.initial_bonds[n];
    }
    f.first[n + 1] = std::int64_t(f.partner.size());
  }
  return f;
}

// conventions.horizon = per_node: node n keeps only the partners strictly inside its own horizon
// delta[n] (the authors' |xi| < delta_i, tested at each end, so a bond can be in one family only).
// The stencil was built for the largest delta, so this only removes entries; on the paper's grids
// it removes none (their per-node deltas all lie between the 48th and the 49th stencil distance).
template <class S> void restrict_to_node_horizons(Family<S>& f, const std::vector<double>& delta) {
  Family<S> out = f;
  out.partner.clear(), out.slot.clear(), out.xi_x.clear(), out.xi_y.clear(), out.xi_length.clear();
  const std::int64_t n_nodes = std::int64_t(f.initial_bonds.size());
  for (std::int64_t n = 0; n < n_nodes; ++n) {
    out.initial_bonds[n] = 0;
    for (std::int64_t e = f.first[n]; e < f.first[n + 1]; ++e) {
      const double x = to_double(f.xi_x[e]), y = to_double(f.xi_y[e]);
      if (!(x * x + y * y < delta[n] * delta[n])) continue;
      out.partner.push_back(f.partner[e]);
      out.slot.push_back(f.slot[e]);
      out.xi_x.push_back(f.xi_x[e]);
      out.xi_y.push_back(f.xi_y[e]);
      out.xi_length.push_back(f.xi_length[e]);
      ++out.initial_bonds[n];
    }
    out.first[n + 1] = std::int64_t(out.partner.size());
  }
  f = std::move(out);
}

}  // namespace brittle
