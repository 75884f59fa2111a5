#pragma once
// The uniform grid as the fast kernel sees it. Every bond is owned by one end: its "forward"
// slot, the second half of the search-order stencil (dj > 0, or dj == 0 and di > 0); the first
// half are the same bonds seen from the other end (search slot s and K-1-s are opposite
// offsets, because the search order is lexicographic in (dj, di)).
//
// The reference geometry is not stored per bond: xi_x = x[i+di] - x[i] depends only on the
// column and xi_y = y[j+dj] - y[j] only on the row, both computed exactly as make_family does.
// Only |xi| = sqrt(xi_x^2 + xi_y^2) is tabulated, because a square root costs as much as the
// rest of a bond: for each forward slot and each distinct xi_y of its dj (about ten values,
// rounding makes y[j+dj] - y[j] differ between rows) one padded row of |xi| over the columns.
#include "discretization/grid.hpp"
#include "discretization/stencil.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace brittle {

template <class S> struct StencilGeometry {
  int nx = 0, ny = 0;
  int radius = 0;
  int slots = 0;                 // K: stencil size
  int half = 0;                  // F = K / 2: forward slots
  std::vector<Offset> stencil;   // search order
  std::vector<Offset> forward;   // forward[f] = stencil[half + f]
  int lane_width = 1;
  int blocks = 0;                // packs per row: ceil(nx / lane_width)
  int lead = 0;                  // padding columns before column 0: >= radius, a multiple of lane_width
  int pitch = 0;                 // padded row length: lead + blocks * lane_width + lead
  std::vector<S> column_x;       // column_x[lead + i]: x of column i (padding: nearest column's x)
  std::vector<S> row_y;          // y of row j
  std::vector<S> lengths;        // rows of `pitch` values of |xi|
  std::vector<std::int32_t> length_row;  // [f * ny + j]: row of `lengths` for slot f from row j

  // xi_y of the bond from row j to row j + dj (both rows on the grid).
  S xi_y(int j, int dj) const { return row_y[j + dj] - row_y[j]; }
  // |xi| of forward slot f from the lower end in row j: element [i] is column i.
  const S* length(int f, int j) const { return lengths.data() + std::int64_t(length_row[f * ny + j]) * pitch + lead; }
  const S* x() const { return column_x.data() + lead; }  // element [i] is column i (padding: -lead..)
};

template <class S> StencilGeometry<S> make_stencil_geometry(const Grid<S>& grid, double horizon_factor, int lane_width) {
  StencilGeometry<S> g;
  g.nx = grid.shape.nx;
  g.ny = grid.shape.ny;
  g.radius = stencil_radius(horizon_factor);
  g.stencil = search_order_stencil(horizon_factor);
  g.slots = int(g.stencil.size());
  g.half = g.slots / 2;
  for (int s = 0; s < g.slots; ++s) {
    const Offset o = g.stencil[s], mirror = g.stencil[g.slots - 1 - s];
    if (o.di != -mirror.di || o.dj != -mirror.dj)
      throw std::logic_error("search-order stencil is not antisymmetric");
  }
  g.forward.assign(g.stencil.begin() + g.half, g.stencil.end());
  g.lane_width = lane_width;
  g.blocks = (g.nx + lane_width - 1) / lane_width;
  g.lead = (g.radius + lane_width - 1) / lane_width * lane_width;
  g.pitch = g.lead + g.blocks * lane_width + g.lead;

  g.column_x.resize(g.pitch);
  for (int c = 0; c < g.pitch; ++c) {
    const int i = c - g.lead;
    const int nearest = i < 0 ? 0 : i >= g.nx ? g.nx - 1 : i;
    g.column_x[c] = grid.x[grid.shape.index(nearest, 0)];
  }
  g.row_y.resize(g.ny);
  for (int j = 0; j < g.ny; ++j) g.row_y[j] = grid.y[grid.shape.index(0, j)];

  // Distinct xi_y values per dj (exact comparison), then one row of |xi| per (slot, value).
  g.length_row.assign(std::size_t(g.half) * g.ny, 0);
  for (int f = 0; f < g.half; ++f) {
    const Offset o = g.forward[f];
    std::vector<S> seen;
    std::vector<std::int32_t> first_row;
    for (int j = 0; j + o.dj < g.ny; ++j) {
      const S yy = g.xi_y(j, o.dj);
      std::size_t k = 0;
      while (k < seen.size() && !(seen[k] == yy)) ++k;
      if (k == seen.size()) {
        seen.push_back(yy);
        first_row.push_back(std::int32_t(g.lengths.size() / g.pitch));
        g.lengths.resize(g.lengths.size() + g.pitch, S(1));  // padding: any finite value, never used
        S* row = g.lengths.data() + g.lengths.size() - g.pitch + g.lead;
        for (int i = 0; i < g.nx; ++i) {
          if (i + o.di < 0 || i + o.di >= g.nx) continue;
          const S xx = g.column_x[g.lead + i + o.di] - g.column_x[g.lead + i];
          row[i] = sqrt(xx * xx + yy * yy);  // as make_family computes |xi|
        }
      }
      g.length_row[f * g.ny + j] = first_row[k];
    }
  }
  return g;
}

}  // namespace brittle
