#pragma once
// The pre-crack as the authors' code decides it (precrack.test = segment; EMUNE's damage.f90,
// initial_broken_bond, LineIntersection and CrossProduct): a bond A-B is cut if its segment meets
// the pre-crack segment C-D, tested with four cross products on the coordinates of the run's frame,
// (AC x AB)(AD x AB) <= 0 and (CA x CD)(CB x CD) <= 0, touching included. CrossProduct is a
// default-kind (single-precision) function of double arguments, so each cross product is computed
// in double and returned rounded to float; the products and comparisons are double.
//
// Rounding to float keeps the sign of every cross product (a nonzero double above 1.4e-45 in
// magnitude stays nonzero with its sign), so the float function changes no decision. What can
// change one is the double arithmetic on rounded coordinates: a bond through the crack tip has
// AD x AB = 0 in exact arithmetic (touching: cut), and in the symmetric frame the two products
// round alike and give exactly 0, as brittle's lattice test (precrack.hpp) decides. In the biased
// frame they need not, so such a bond can be kept, and its mirror image cut.
namespace brittle {

struct Segment {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
};

inline double single_precision_cross(double x1, double y1, double x2, double y2) {
  return double(static_cast<float>(x1 * y2 - x2 * y1));
}

inline bool segments_meet(double ax, double ay, double bx, double by, const Segment& crack) {
  const double cx = crack.x1, cy = crack.y1, dx = crack.x2, dy = crack.y2;
  const double ab_x = bx - ax, ab_y = by - ay;
  const double v1 = single_precision_cross(cx - ax, cy - ay, ab_x, ab_y);
  const double v2 = single_precision_cross(dx - ax, dy - ay, ab_x, ab_y);
  const double v3 = single_precision_cross(ax - cx, ay - cy, dx - cx, dy - cy);
  const double v4 = single_precision_cross(bx - cx, by - cy, dx - cx, dy - cy);
  return v1 * v2 <= 0 && v3 * v4 <= 0;
}

}  // namespace brittle
