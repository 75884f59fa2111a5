#pragma once
// What the reference kernel needs to run the authors' code's conventions (issue 19,
// model/conventions.hpp): per-entry partner volumes, per-node break flags and the two damage
// rules. Empty vectors and the default rules are brittle's paper reading, bit for bit.
#include "discretization/family.hpp"
#include "core/single_precision.hpp"
#include "discretization/vertex_grid.hpp"
#include "model/conventions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace brittle {

template <class S> struct BondConventions {
  std::vector<S> partner_weight;          // per entry: c_i V_j beta_j / (c dx dy); empty: 1 for every entry
  std::vector<S> s0_scale;                // per node: s0_i / s0 (per-node horizons); empty: 1 for every node
  std::vector<std::uint8_t> unbreakable;  // per node: 1 on the loaded rows; empty: none
  DamagePair pair = DamagePair::MinCritical;
  DamageUpdate update = DamageUpdate::Lagged;
  // numerics.single_precision_part: force_sums and stretch act in the bond loop (core/single_precision.hpp).
  SinglePrecisionPart single_part = SinglePrecisionPart::None;
};

// `horizon_factor`: m, delta = m max(dx, dy). `spacing`: per-node h_i (conventions.horizon =
// per_node, discretization/element_spacing.hpp), or empty. With it node i has delta_i = m h_i,
// its own c_i = c (delta / delta_i)^3 and s0_i = s0 (delta / delta_i)^(1/2) (c ~ delta^-3 and
// s0 ~ delta^-1/2 in both micromodulus forms), and partner j's partial volume is taken with
// delta_i and r_j = h_j / 2, as in the authors' force loop.
template <class S>
BondConventions<S> make_bond_conventions(const Conventions& c, const Grid<S>& grid, const Family<S>& family,
                                         double horizon_factor, const std::vector<double>& spacing = {}) {
  BondConventions<S> out;
  out.pair = c.damage_pair;
  out.update = c.damage_update;
  const GridShape& g = grid.shape;
  const bool vertex = c.node_placement == NodePlacement::Vertex;
  const bool partial = c.partial_volume == PartialVolume::Linear;
  const bool per_node = !spacing.empty();
  const double h = std::max(g.dx, g.row_spacing());
  if (vertex || partial || per_node) {
    const double delta = horizon_factor * h, r = h / 2;
    out.partner_weight.resize(family.entries());
    const std::int64_t n_nodes = std::int64_t(family.initial_bonds.size());
    for (std::int64_t n = 0; n < n_nodes; ++n) {
      const double delta_n = per_node ? horizon_factor * spacing[n] : delta;
      const double stiffer = per_node ? std::pow(delta / delta_n, 3) : 1.0;
      for (std::int64_t e = family.first[n]; e < family.first[n + 1]; ++e) {
        const int m = family.partner[e];
        const double volume = vertex ? vertex_volume_fraction(g.nx, g.ny, g.column(m), g.row(m)) : 1.0;
        const double r_m = per_node ? spacing[m] / 2 : r;
        const double beta = partial ? partial_volume_factor(to_double(family.xi_length[e]), delta_n, r_m) : 1.0;
        // products of 1/2, 1/4 and beta: beta's rounding only (and the per-node ratio's)
        out.partner_weight[e] = S(per_node ? volume * beta * stiffer : volume * beta);
      }
    }
  }
  if (per_node) {
    out.s0_scale.resize(spacing.size());
    for (size_t n = 0; n < spacing.size(); ++n) out.s0_scale[n] = S(std::sqrt(h / spacing[n]));
  }
  if (c.edge_rows == EdgeRows::Unbreakable) {
    out.unbreakable.assign(g.nodes(), 0);
    for (int i = 0; i < g.nx; ++i) out.unbreakable[g.index(i, 0)] = out.unbreakable[g.index(i, g.ny - 1)] = 1;
  }
  return out;
}

}  // namespace brittle
