#pragma once
// The pre-crack: the segment y = 0 from the left edge to the plate centre. A bond is never
// created if its segment crosses y = 0 at x <= 0 (tip inclusive, as in the authors' code and
// the LAMMPS deck). Decided in exact integer arithmetic on the symmetric lattice, so the
// result is the same in every frame and every scalar type.
#include "core/name_table.hpp"
#include <cstdint>

namespace brittle {

// How a bond is found to cross the pre-crack: this lattice test (every frame, every scalar, the
// same bonds), or the authors' segment test on the run's coordinates (precrack_segment.hpp).
enum class PrecrackTest { Lattice, Segment };
inline const NameTable<PrecrackTest>& precrack_test_names() {
  static const NameTable<PrecrackTest> table = {{PrecrackTest::Lattice, "lattice"}, {PrecrackTest::Segment, "segment"}};
  return table;
}

// Nodes (i, j) and (i2, j2) of an nx-by-ny grid (ny even: no node on y = 0).
inline bool bond_crosses_precrack(int nx, int ny, int i, int j, int i2, int j2) {
  // Twice the symmetric-frame coordinates in units of dx: odd integers for y (ny even).
  const std::int64_t xp = 2 * std::int64_t(i) - (nx - 1), yp = 2 * std::int64_t(j) - (ny - 1);
  const std::int64_t xq = 2 * std::int64_t(i2) - (nx - 1), yq = 2 * std::int64_t(j2) - (ny - 1);
  if ((yp > 0) == (yq > 0)) return false;  // both on one side of the crack line
  // Crossing abscissa x* = xp + (xq - xp) yp / (yp - yq). Multiplying x* <= 0 by (yp - yq)
  // (positive when P is the upper node) gives xq yp - xp yq <= 0, exact in integers.
  const std::int64_t cross = xq * yp - xp * yq;
  return yp > 0 ? cross <= 0 : cross >= 0;
}

}  // namespace brittle
