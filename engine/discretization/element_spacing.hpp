#pragma once
// The per-node spacing h_i of the authors' code (conventions.horizon = per_node; EMUNE's
// Horizon.f90, cal_interval): the plate is covered by quadrilateral elements, one per grid cell,
// whose vertices are listed counter-clockwise from the lower left (lower left, lower right, upper
// right, upper left, as in the deck's element file). For each element and each vertex k, the
// vertex measures only the edge from itself to vertex k + 1 (cyclically): its |dx| and |dy| raise
// that node's largest x and y intervals, both started at 1e-6 m. Then h_i = max(largest x
// interval, largest y interval), delta_i = m h_i and the partner radius r_i = h_i / 2.
//
// So an interior node measures its four edges (right, up, left, down), a bottom-edge node its
// right and upward edges, a top-edge node its downward and left ones, a left-edge node right and
// down, a right-edge node up and left, and each corner one edge: the lower-left corner its lower
// edge (h = dx), the lower-right its right edge (dy), the upper-right its upper edge (dx), the
// upper-left its left edge (dy). With dx != dy (a vertex grid: 404 x 162 has dy/dx = 1.00124) the
// two corners on one side of the plate differ from their mirror images, and with rounded
// coordinates (grid.coordinate_decimals) so do the left- and right-edge nodes, which measure the
// edge below themselves where their mirror images measure the edge above.
#include "discretization/grid.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace brittle {

template <class S> std::vector<double> element_spacing(const Grid<S>& grid) {
  const GridShape& g = grid.shape;
  constexpr double kStart = 1e-6;  // m, the code's starting value of both intervals
  std::vector<double> largest_x(size_t(g.nodes()), kStart), largest_y(size_t(g.nodes()), kStart);
  for (int j = 0; j + 1 < g.ny; ++j)
    for (int i = 0; i + 1 < g.nx; ++i) {
      const int corner[4] = {g.index(i, j), g.index(i + 1, j), g.index(i + 1, j + 1), g.index(i, j + 1)};
      for (int k = 0; k < 4; ++k) {
        const int a = corner[k], b = corner[(k + 1) % 4];
        const double ex = std::abs(to_double(grid.x[b]) - to_double(grid.x[a]));
        const double ey = std::abs(to_double(grid.y[b]) - to_double(grid.y[a]));
        largest_x[a] = std::max(largest_x[a], ex);
        largest_y[a] = std::max(largest_y[a], ey);
      }
    }
  std::vector<double> h(size_t(g.nodes()));
  for (size_t n = 0; n < h.size(); ++n) h[n] = std::max(largest_x[n], largest_y[n]);
  return h;
}

}  // namespace brittle
