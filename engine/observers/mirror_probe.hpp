#pragma once
// The mirror-pair probe of Table 1 and the whole-field mirror measure. Both are computed in
// the run's scalar type or wider (Wide<S>), never after rounding to a narrower type, and only
// then converted to double for writing.
#include "core/scalar.hpp"
#include "discretization/grid.hpp"
#include "integrator/velocity_verlet.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace brittle {

struct MirrorSample {
  double time = 0;
  double uy_a = 0, uy_b = 0;  // for plotting; the measures below come from the full values
  double divergence = 0;      // |d_y(a) + d_y(b)| / |d_y(a)|; NaN while d_y(a) = 0
  double whole_field = 0;     // max over pairs of |u_y(a)+u_y(b)|, |u_x(a)-u_x(b)|, over max |u|
  bool damage_mirrored = true;  // D(i, j) == D(i, ny-1-j) exactly for every node
};

// Whether the damage field is mirror-symmetric about the crack line, bit for bit. Damage is a
// ratio of bond counts, so mirror nodes with the same intact bonds have the same bits: any
// difference means a bond broke on one side and not on the other.
template <class S> bool damage_is_mirrored(const GridShape& g, const std::vector<S>& damage) {
  for (int n = 0; n < g.nodes(); ++n)
    if (g.below_crack_line(n) && !(damage[n] == damage[g.mirror(n)])) return false;
  return true;
}

template <class S> double mirror_pair_divergence(const S& uy_a, const S& uy_b) {
  using W = Wide<S>;
  const W a(uy_a), b(uy_b);
  if (a == W(0)) return std::numeric_limits<double>::quiet_NaN();
  return to_double(W(abs(a + b) / abs(a)));
}

template <class S> double whole_field_divergence(const GridShape& g, const State<S>& st) {
  using W = Wide<S>;
  W worst(0), largest(0);
  for (int n = 0; n < g.nodes(); ++n) {
    const W ux(st.ux[n]), uy(st.uy[n]);
    const W size = sqrt(ux * ux + uy * uy);
    if (size > largest) largest = size;
    if (!g.below_crack_line(n)) continue;
    const int m = g.mirror(n);
    const W dy = abs(uy + W(st.uy[m])), dx = abs(ux - W(st.ux[m]));
    if (dy > worst) worst = dy;
    if (dx > worst) worst = dx;
  }
  return largest == W(0) ? 0.0 : to_double(W(worst / largest));
}

template <class S>
MirrorSample sample_mirror(double time, int a, int b, const GridShape& g, const State<S>& st, const std::vector<S>& damage) {
  MirrorSample out;
  out.damage_mirrored = damage_is_mirrored(g, damage);
  out.time = time;
  out.uy_a = to_double(st.uy[a]);
  out.uy_b = to_double(st.uy[b]);
  out.divergence = mirror_pair_divergence(st.uy[a], st.uy[b]);
  out.whole_field = whole_field_divergence(g, st);
  return out;
}

}  // namespace brittle
