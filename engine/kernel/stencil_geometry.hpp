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
//
// For float and double the same rows are also kept as 16-bit steps: each |xi|'s bit pattern minus
// a base pattern per row. Within a row |xi| differs only by the rounding of x[i+di] - x[i], at most
// 626 ulps (double) and 1024 ulps (float) on the paper's grids. An integer addition rebuilds every
// bit, and a pack of |xi| then reads a quarter (double) or a half (float) of the bytes, which
// pays where the loop waits on its row streams (bench/notes.md). If a step does not fit in 16
// bits, which needs a far wider grid, `steps_exact` is false and the kernel reads `lengths`.
#include "discretization/grid.hpp"
#include "discretization/stencil.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace brittle {

template <class S> struct StencilGeometry {
  int nx = 0, ny = 0;
  int radius = 0;
  int slots = 0;                 // K: stencil size
  int half = 0;                  // F = K / 2: forward slots
  std::vector<Offset> stencil;   // search order
  std::vector<Offset> forward;   // forward[f] = stencil[half + f]
  int blocks = 0;                // packs per row: ceil(nx / W), W lanes per pack
  int lead = 0;                  // padding columns before column 0: >= radius, a multiple of W
  int pitch = 0;                 // padded row length: lead + blocks * W + lead
  std::vector<S> column_x;       // column_x[lead + i]: x of column i (padding: nearest column's x)
  std::vector<S> row_y;          // y of row j
  std::vector<S> lengths;        // rows of `pitch` values of |xi|
  std::vector<std::int32_t> length_row;  // [f * ny + j]: row of `lengths` for slot f from row j
  std::vector<std::int16_t> length_steps;  // `lengths` as steps (see the top): the same layout
  std::vector<std::int64_t> length_base;   // per row of `lengths`: the bit pattern its steps add to
  bool steps_exact = false;                // float or double, and every step fits in 16 bits

  // xi_y of the bond from row j to row j + dj (both rows on the grid).
  S xi_y(int j, int dj) const { return row_y[j + dj] - row_y[j]; }
  // |xi| of forward slot f from the lower end in row j: element [i] is column i.
  const S* length(int f, int j) const { return lengths.data() + std::int64_t(length_row[f * ny + j]) * pitch + lead; }
  const S* x() const { return column_x.data() + lead; }  // element [i] is column i (padding: -lead..)
  // length(f, j) as steps and their base (only if steps_exact).
  const std::int16_t* length_step(int f, int j) const {
    return length_steps.data() + std::int64_t(length_row[f * ny + j]) * pitch + lead;
  }
  std::int64_t length_step_base(int f, int j) const { return length_base[length_row[f * ny + j]]; }
};

namespace stencil_geometry_parts {

// The stencil, its two halves and the padded row layout of the packs.
template <class S> void lay_out(StencilGeometry<S>& g, double horizon_factor, int lane_width) {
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
  g.blocks = (g.nx + lane_width - 1) / lane_width;
  g.lead = (g.radius + lane_width - 1) / lane_width * lane_width;
  g.pitch = g.lead + g.blocks * lane_width + g.lead;
}

// x per padded column (the padding repeats the edge columns) and y per row.
template <class S> void place_columns_and_rows(StencilGeometry<S>& g, const Grid<S>& grid) {
  g.column_x.resize(g.pitch);
  for (int c = 0; c < g.pitch; ++c) {
    const int i = c - g.lead;
    const int nearest = i < 0 ? 0 : i >= g.nx ? g.nx - 1 : i;
    g.column_x[c] = grid.x[grid.shape.index(nearest, 0)];
  }
  g.row_y.resize(g.ny);
  for (int j = 0; j < g.ny; ++j) g.row_y[j] = grid.y[grid.shape.index(0, j)];
}

// Distinct xi_y values per dj (exact comparison), then one row of |xi| per (slot, value).
// Returns the forward slot of each row of `lengths`.
template <class S> std::vector<int> tabulate_lengths(StencilGeometry<S>& g) {
  g.length_row.assign(std::size_t(g.half) * g.ny, 0);
  std::vector<int> row_slot;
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
        row_slot.push_back(f);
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
  return row_slot;
}

// float and double: each |xi| row as 16-bit steps of its bit pattern from a base, if they fit.
template <class S> void tabulate_length_steps(StencilGeometry<S>& g, const std::vector<int>& row_slot) {
  using Bits = std::conditional_t<std::is_same_v<S, float>, std::int32_t, std::int64_t>;
  auto bits = [](S x) {
    Bits b;
    std::memcpy(&b, &x, sizeof b);
    return std::int64_t(b);
  };
  const std::size_t rows = row_slot.size();
  g.length_steps.assign(g.lengths.size(), 0);  // padding and columns without a partner: the base
  g.length_base.assign(rows, 0);
  g.steps_exact = true;
  for (std::size_t r = 0; r < rows; ++r) {
    const int di = g.forward[row_slot[r]].di;
    const int begin = std::max(0, -di), end = std::min(g.nx, g.nx - di);  // columns whose partner is on the grid
    const S* row = g.lengths.data() + r * g.pitch + g.lead;
    std::int16_t* steps = g.length_steps.data() + r * g.pitch + g.lead;
    if (begin >= end) continue;
    const std::int64_t base = bits(row[(begin + end) / 2]);
    g.length_base[r] = base;
    for (int i = begin; i < end; ++i) {
      const std::int64_t step = bits(row[i]) - base;  // |xi| > 0: the patterns order as the values
      if (step < std::numeric_limits<std::int16_t>::min() || step > std::numeric_limits<std::int16_t>::max())
        g.steps_exact = false;
      else
        steps[i] = std::int16_t(step);
    }
  }
}

}  // namespace stencil_geometry_parts

template <class S> StencilGeometry<S> make_stencil_geometry(const Grid<S>& grid, double horizon_factor, int lane_width) {
  namespace parts = stencil_geometry_parts;
  StencilGeometry<S> g;
  g.nx = grid.shape.nx;
  g.ny = grid.shape.ny;
  parts::lay_out(g, horizon_factor, lane_width);
  parts::place_columns_and_rows(g, grid);
  const std::vector<int> row_slot = parts::tabulate_lengths(g);
  if constexpr (std::is_same_v<S, float> || std::is_same_v<S, double>) parts::tabulate_length_steps(g, row_slot);
  return g;
}

}  // namespace brittle
