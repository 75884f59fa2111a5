#pragma once
// What the reference kernel needs to run the authors' code's conventions (docs/authors-code-conventions.md,
// model/conventions.hpp): per-entry partner volumes, per-node break flags and the two damage
// rules. Empty vectors and the default rules are brittle's paper reading, bit for bit.
#include "discretization/family.hpp"
#include "discretization/vertex_grid.hpp"
#include "model/conventions.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace brittle {

template <class S> struct BondConventions {
  std::vector<S> partner_weight;          // per entry: V_j beta_j / (dx dy); empty: 1 for every entry
  std::vector<std::uint8_t> unbreakable;  // per node: 1 on the loaded rows; empty: none
  DamagePair pair = DamagePair::MinCritical;
  DamageUpdate update = DamageUpdate::Lagged;
};

// `horizon_factor`: m, delta = m max(dx, dy).
template <class S>
BondConventions<S> make_bond_conventions(const Conventions& c, const Grid<S>& grid, const Family<S>& family,
                                         double horizon_factor) {
  BondConventions<S> out;
  out.pair = c.damage_pair;
  out.update = c.damage_update;
  const GridShape& g = grid.shape;
  const bool vertex = c.node_placement == NodePlacement::Vertex;
  const bool partial = c.partial_volume == PartialVolume::Linear;
  if (vertex || partial) {
    const double h = std::max(g.dx, g.row_spacing());
    const double delta = horizon_factor * h, r = h / 2;
    out.partner_weight.resize(family.entries());
    for (std::int64_t e = 0; e < family.entries(); ++e) {
      const int m = family.partner[e];
      const double volume = vertex ? vertex_volume_fraction(g.nx, g.ny, g.column(m), g.row(m)) : 1.0;
      const double beta = partial ? partial_volume_factor(to_double(family.xi_length[e]), delta, r) : 1.0;
      out.partner_weight[e] = S(volume * beta);  // products of 1/2, 1/4 and beta: beta's rounding only
    }
  }
  if (c.edge_rows == EdgeRows::Unbreakable) {
    out.unbreakable.assign(g.nodes(), 0);
    for (int i = 0; i < g.nx; ++i) out.unbreakable[g.index(i, 0)] = out.unbreakable[g.index(i, g.ny - 1)] = 1;
  }
  return out;
}

}  // namespace brittle
