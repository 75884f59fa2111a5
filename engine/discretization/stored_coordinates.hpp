#pragma once
// The reference coordinates as a node file stores them (grid.coordinate_decimals): the authors'
// deck prints every coordinate with 8 decimals (metres, in the run's frame) and the code reads
// them back, so each node sits up to 5e-9 m (2e-5 dx on the 404 x 162 grid) off its lattice
// position. In the symmetric frame the printed values of mirror nodes are exact negatives (the
// decimal rounding of -y is minus that of y); in the biased frame, y and W - y round
// independently, which moves mirror nodes differently.
#include "core/single_precision.hpp"
#include "discretization/grid.hpp"

#include <cstdio>
#include <cstdlib>

namespace brittle {

// printf("%.Nf") then strtod: the decimal nearest to x with N decimals, read back to the nearest
// double. Both steps are correctly rounded in glibc, so the result depends on x and N only.
inline double printed_and_read_back(double x, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return std::strtod(text, nullptr);
}

// decimals > 0: every coordinate printed and read back; then, with `single`, rounded to float
// (numerics.single_precision_part = coordinates). Neither: the grid is left as it is.
template <class S> void store_coordinates(Grid<S>& grid, int decimals, bool single) {
  if (decimals <= 0 && !single) return;
  for (auto* axis : {&grid.x, &grid.y})
    for (S& v : *axis) {
      if (decimals > 0) v = S(printed_and_read_back(to_double(v), decimals));
      if (single) v = stored_as_float(v);
    }
}

}  // namespace brittle
