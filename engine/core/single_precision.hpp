#pragma once
// Single precision in one part of a double run (numerics.single_precision_part) and constants
// written as single-precision literals (numerics.single_precision_constants): controlled tests of
// whether a part of the arithmetic held in float gives the paper's Table 1 magnitudes. The model
// is a Fortran variable declared `real` in double code: every value stored in it is rounded to
// binary32, the arithmetic around it stays double.
#include "core/name_table.hpp"
#include "core/state.hpp"
#include "core/scalar.hpp"

#include <cstdint>

namespace brittle {

enum class SinglePrecisionPart {
  None,           // everything double
  Coordinates,    // the reference coordinates x, y (the bond vectors xi are then differences of floats)
  Displacements,  // u after every drift
  ForceSums,      // each node's running force sum, after every term
  Stretch,        // each bond's stretch s before the break test and the force
};
inline const NameTable<SinglePrecisionPart>& single_precision_part_names() {
  static const NameTable<SinglePrecisionPart> table = {{SinglePrecisionPart::None, "none"},
                                                       {SinglePrecisionPart::Coordinates, "coordinates"},
                                                       {SinglePrecisionPart::Displacements, "displacements"},
                                                       {SinglePrecisionPart::ForceSums, "force_sums"},
                                                       {SinglePrecisionPart::Stretch, "stretch"}};
  return table;
}

// Which constants are rounded to float once, where they are made, then used in double.
struct SingleConstants {
  bool delta = false;             // the horizon delta (so c and s0 are computed from the rounded delta)
  bool micromodulus = false;      // c
  bool critical_stretch = false;  // s0
  bool time_step = false;         // dt
  bool traction = false;          // sigma (the body force is then rounded sigma / dx)
  bool any() const { return delta || micromodulus || critical_stretch || time_step || traction; }
};

// x rounded to the nearest binary32 and widened back (exact for every S: a float fits in each).
template <class S> S stored_as_float(const S& x) { return S(static_cast<float>(to_double(x))); }

// Nodes [first, end) (end < 0: all that s holds): u stored as float, as a `real` displacement array would hold it.
template <class S> void store_displacements_as_float(State<S>& s, std::int64_t first = 0, std::int64_t end = -1) {
  const std::int64_t n_nodes = end < 0 ? s.end_node() : end;
  for (std::int64_t n = first; n < n_nodes; ++n) {
    s.ux[n] = stored_as_float(s.ux[n]);
    s.uy[n] = stored_as_float(s.uy[n]);
  }
}

}  // namespace brittle
