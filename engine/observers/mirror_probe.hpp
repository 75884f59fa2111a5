#pragma once
// The mirror-pair probe of Table 1 and the whole-field mirror measure. Both are computed in
// the run's scalar type or wider (Wide<S>), never after rounding to a narrower type, and only
// then converted to double for writing.
#include "core/parallel.hpp"
#include "core/scalar.hpp"
#include "core/state.hpp"
#include "discretization/grid.hpp"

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
// difference means a bond broke on one side and not on the other. (Chunks in parallel: an
// "and" does not depend on the order.)
template <class S> bool damage_is_mirrored(const GridShape& g, const std::vector<S>& damage, int threads = 0) {
  const auto chunks = chunk_partials<char>(g.nodes(), [&](std::int64_t begin, std::int64_t end) {
    char mirrored = 1;
    g.for_each_node(begin, end, [&](int n, int i, int j) {
      if (g.row_below_crack_line(j) && !(damage[n] == damage[g.index(i, g.mirror_row(j))])) mirrored = 0;
    });
    return mirrored;
  }, threads);
  for (char mirrored : chunks)
    if (!mirrored) return false;
  return true;
}

template <class S> double mirror_pair_divergence(const S& uy_a, const S& uy_b) {
  using W = Wide<S>;
  const W a(uy_a), b(uy_b);
  if (a == W(0)) return std::numeric_limits<double>::quiet_NaN();
  return to_double(W(abs(a + b) / abs(a)));
}

// Maxima over chunks of nodes, in parallel, then over the chunks: a maximum is exact whatever
// the order, so the bits do not depend on the chunks or the threads. The largest |u| is the
// square root of the largest |u|^2: a correctly rounded square root is monotonic, so
// max sqrt(q_n) and sqrt(max q_n) are the same bits, and one square root replaces one per node.
template <class S> double whole_field_divergence(const GridShape& g, const State<S>& st, int threads = 0) {
  using W = Wide<S>;
  struct Maxima {
    W worst{0}, largest_squared{0};
  };
  const auto chunks = chunk_partials<Maxima>(g.nodes(), [&](std::int64_t begin, std::int64_t end) {
    // Four running maxima, by column modulo 4: one would make every node wait for the
    // previous node's compare-and-move (x87 for double runs). Maxima are exact, so splitting
    // them changes no bits.
    Maxima lanes[4];
    g.for_each_node(begin, end, [&](int n, int i, int j) {
      Maxima& m = lanes[i & 3];
      const W ux(st.ux[n]), uy(st.uy[n]);
      const W squared = ux * ux + uy * uy;
      if (squared > m.largest_squared) m.largest_squared = squared;
      if (!g.row_below_crack_line(j)) return;  // pairs are counted once, from below the crack line
      const int mirror = g.index(i, g.mirror_row(j));
      const W dy = abs(uy + W(st.uy[mirror])), dx = abs(ux - W(st.ux[mirror]));
      if (dy > m.worst) m.worst = dy;
      if (dx > m.worst) m.worst = dx;
    });
    Maxima m = lanes[0];
    for (const Maxima& lane : lanes) {
      if (lane.largest_squared > m.largest_squared) m.largest_squared = lane.largest_squared;
      if (lane.worst > m.worst) m.worst = lane.worst;
    }
    return m;
  }, threads);
  W worst(0), largest_squared(0);
  for (const Maxima& m : chunks) {
    if (m.largest_squared > largest_squared) largest_squared = m.largest_squared;
    if (m.worst > worst) worst = m.worst;
  }
  const W largest = sqrt(largest_squared);
  return largest == W(0) ? 0.0 : to_double(W(worst / largest));
}

template <class S>
MirrorSample sample_mirror(double time, int a, int b, const GridShape& g, const State<S>& st, const std::vector<S>& damage,
                           int threads = 0) {
  MirrorSample out;
  out.damage_mirrored = damage_is_mirrored(g, damage, threads);
  out.time = time;
  out.uy_a = to_double(st.uy[a]);
  out.uy_b = to_double(st.uy[b]);
  out.divergence = mirror_pair_divergence(st.uy[a], st.uy[b]);
  out.whole_field = whole_field_divergence(g, st, threads);
  return out;
}

}  // namespace brittle
