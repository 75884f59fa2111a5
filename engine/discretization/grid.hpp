#pragma once
// The uniform grid and its coordinate frame. Node n = j * nx + i (rows along x).
#include "core/name_table.hpp"
#include "core/scalar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace brittle {

// The frame of the reference coordinates: symmetric about the plate centre (mirror rows have
// exactly opposite y) or biased, with the origin at a corner.
enum class Frame { Symmetric, Biased };
inline const NameTable<Frame>& frame_names() {
  static const NameTable<Frame> table = {{Frame::Symmetric, "symmetric"}, {Frame::Biased, "biased"}};
  return table;
}

// A point in metres, in the symmetric frame.
struct Point {
  double x = 0;
  double y = 0;
};

struct GridShape {
  int nx = 0;
  int ny = 0;
  double dx = 0;  // double-precision spacing, for measures and pictures (not for the state)
  double dy = 0;  // the same along y on a vertex grid (GridSpec::vertex); 0: square cells, dy = dx
  double row_spacing() const { return dy > 0 ? dy : dx; }

  std::int64_t nodes() const { return std::int64_t(nx) * ny; }
  int index(int i, int j) const { return j * nx + i; }
  int column(int n) const { return n % nx; }
  int row(int n) const { return n / nx; }
  // Mirror image about the crack line: (i, j) -> (i, ny - 1 - j).
  int mirror_row(int j) const { return ny - 1 - j; }
  int mirror(int n) const { return index(column(n), mirror_row(row(n))); }
  int rows_below_crack_line() const { return ny / 2; }  // rows 0 .. ny / 2 - 1; an odd ny's middle row is its own image
  bool row_below_crack_line(int j) const { return j < rows_below_crack_line(); }
  bool below_crack_line(int n) const { return row_below_crack_line(row(n)); }
  // visit(n, i, j) for the nodes [begin, end) in index order, row by row: one division per row
  // instead of two per node (row(n) and column(n) in a loop over nodes cost more than the rest).
  template <class Visit> void for_each_node(std::int64_t begin, std::int64_t end, Visit visit) const {
    for (std::int64_t n = begin; n < end;) {
      const int j = int(n / nx);
      const std::int64_t row_end = std::min<std::int64_t>(end, std::int64_t(j + 1) * nx);
      for (int i = int(n - std::int64_t(j) * nx); n < row_end; ++n, ++i) visit(int(n), i, j);
    }
  }
  // Symmetric-frame coordinates in metres (origin at the plate centre), for every measure.
  double sym_x(int i) const { return (i - 0.5 * (nx - 1)) * dx; }
  double sym_y(int j) const { return (j - 0.5 * (ny - 1)) * row_spacing(); }
  // Half the plate's extent: cell-centred nodes sit half a cell inside its edges, vertex nodes
  // (dy > 0) on them.
  double half_length() const { return dy > 0 ? 0.5 * (nx - 1) * dx : 0.5 * nx * dx; }
  double half_width() const { return dy > 0 ? 0.5 * (ny - 1) * dy : 0.5 * ny * dx; }
  // Node nearest to a symmetric-frame point (the scene guarantees it is on the plate).
  int nearest(const Point& p) const;
};

// What fixes a grid: nodes along x and y, the plate length along x (dx = length / nx), the frame.
struct GridSpec {
  int nx = 0;
  int ny = 0;
  double length = 0;  // m
  Frame frame = Frame::Symmetric;
  // Vertex placement (the authors' code's convention 1, conventions.node_placement): nodes edge to edge on an L x W
  // plate, dx = L / (nx - 1), dy = width / (ny - 1). Otherwise dy = dx = L / nx.
  bool vertex = false;
  double width = 0;  // m, vertex placement only
};

GridShape grid_shape(const GridSpec& spec);

// Reference coordinates in the run's frame and scalar type. In the symmetric frame
// x_i = (i - (nx-1)/2) dx, so mirror rows have exactly opposite y; in the biased frame
// x_i = (i + 1/2) dx. Only the product with dx rounds: (i - (nx-1)/2) is exact in every type.
template <class S> struct Grid {
  GridShape shape;
  Frame frame = Frame::Symmetric;
  S dx{0};
  S dy{0};              // dx, except on a vertex grid
  bool vertex = false;  // nodes on the plate's vertices (GridSpec::vertex)
  std::vector<S> x, y;  // per node
};

template <class S> Grid<S> make_grid(const GridSpec& spec) {
  Grid<S> g;
  g.shape = grid_shape(spec);
  g.frame = spec.frame;
  const int nx = g.shape.nx, ny = g.shape.ny;
  g.vertex = spec.vertex;
  g.dx = spec.vertex ? S(spec.length) / S(nx - 1) : S(spec.length) / S(nx);
  g.dy = spec.vertex ? S(spec.width) / S(ny - 1) : g.dx;
  // The biased frame puts the origin at the lower-left corner: half a cell off the first node,
  // or on it for a vertex grid.
  const S corner = spec.vertex ? S(0) : S(-1) / S(2);
  const S x0 = g.frame == Frame::Symmetric ? S(nx - 1) / S(2) : corner;
  const S y0 = g.frame == Frame::Symmetric ? S(ny - 1) / S(2) : corner;
  g.x.resize(g.shape.nodes());
  g.y.resize(g.shape.nodes());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n = g.shape.index(i, j);
      g.x[n] = (S(i) - x0) * g.dx;
      g.y[n] = (S(j) - y0) * g.dy;
    }
  return g;
}

}  // namespace brittle
