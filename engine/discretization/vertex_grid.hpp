#pragma once
// The authors' code's discretisation (docs/authors-code-conventions.md, conventions 1 and 2): nodes on the vertices of
// the plate, edge to edge, with tributary volumes, and the linear partial-volume factor for
// partners near the horizon's rim. Brittle's default grid is cell-centred (grid.hpp).
#include "discretization/stencil.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace brittle {

// The family of a vertex grid: offsets with (di dx)^2 + (dj dy)^2 < delta^2 (strict, as the
// authors' code tests it), delta = m max(dx, dy), in the search order (dj outer, di inner).
inline std::vector<Offset> vertex_stencil(double horizon_factor, double dx, double dy) {
  const double delta = horizon_factor * std::max(dx, dy);
  const int rx = int(std::floor(delta / dx)), ry = int(std::floor(delta / dy));
  std::vector<Offset> out;
  for (int dj = -ry; dj <= ry; ++dj)
    for (int di = -rx; di <= rx; ++di) {
      const double x = di * dx, y = dj * dy;
      if ((di != 0 || dj != 0) && x * x + y * y < delta * delta) out.push_back({di, dj});
    }
  return out;
}

// Tributary area of a vertex node over dx dy: 1 inside, 1/2 on an edge, 1/4 at a corner
// (each element gives a quarter of its area to each of its four nodes).
inline double vertex_volume_fraction(int nx, int ny, int i, int j) {
  const double fx = (i == 0 || i == nx - 1) ? 0.5 : 1.0;
  const double fy = (j == 0 || j == ny - 1) ? 0.5 : 1.0;
  return fx * fy;
}

// The authors' partial-volume factor: 1 up to delta - r, then linear down to 0 at delta + r,
// r = max(dx, dy) / 2. Inside a strict family (|xi| < delta) it lies in (1/2, 1].
inline double partial_volume_factor(double xi_length, double delta, double r) {
  if (xi_length <= delta - r) return 1.0;
  if (xi_length <= delta + r) return (delta + r - xi_length) / (2 * r);
  return 0.0;
}

}  // namespace brittle
