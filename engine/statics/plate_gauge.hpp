#pragma once
// Which unknowns the static solve keeps: the free plate under a balanced load (top row up,
// bottom row down) is in equilibrium up to its three rigid-body modes (x and y translation,
// rotation), so the stiffness matrix is singular. Three constraints remove them, chosen so
// that the constraint set is its own mirror image about the crack line:
//   - u_x = 0 at the two right-hand corners (nx-1, 0) and (nx-1, ny-1), a mirror pair: this
//     fixes the x translation and the rotation (a rotation theta moves the two by -theta y
//     and +theta y, opposite);
//   - u_y(top right) = -u_y(bottom right): one unknown serves both (the bottom one with a
//     minus sign), which fixes the y translation and is what mirror symmetry asks anyway.
// The load is self-equilibrated (zero net force and moment), so the reactions of these
// constraints are zero and the field is the free plate's, up to a rigid translation in x.
// Unknown 2n is u_x of node n, 2n + 1 its u_y.
#include "discretization/grid.hpp"

#include <cstdint>
#include <vector>

namespace brittle {

struct PlateGauge {
  std::vector<std::int32_t> column;  // reduced unknown of each of the 2N displacements, -1 if held at 0
  std::vector<std::int8_t> sign;     // u = sign * q[column]
  std::int32_t unknowns = 0;
};

inline PlateGauge plate_gauge(const GridShape& g) {
  PlateGauge p;
  const std::int64_t dofs = 2 * g.nodes();
  p.column.assign(dofs, 0);
  p.sign.assign(dofs, 1);
  const int top_right = g.index(g.nx - 1, g.ny - 1), bottom_right = g.index(g.nx - 1, 0);
  p.column[2 * top_right] = -1;
  p.column[2 * bottom_right] = -1;
  p.column[2 * bottom_right + 1] = -2;  // filled in below: the top corner's u_y, negated
  for (std::int64_t d = 0; d < dofs; ++d)
    if (p.column[d] == 0) p.column[d] = p.unknowns++;
  p.column[2 * bottom_right + 1] = p.column[2 * top_right + 1];
  p.sign[2 * bottom_right + 1] = -1;
  return p;
}

}  // namespace brittle
