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

// One row's share of the mirror measures: the largest |u|^2 of its nodes, and for a row below
// the crack line (pairs are counted once, from below) the largest |u_y(a) + u_y(b)|, |u_x(a) -
// u_x(b)| of its nodes' pairs and whether their damage has the same bits. Maxima and "and" are
// exact in any order, so combining the rows' shares (by rank or by thread) changes no bit.
template <class S> struct MirrorShare {
  Wide<S> worst{0}, largest_squared{0};
  char damage_mirrored = 1;
};

// Where the u of a row's mirror images is read: the state's own arrays on one process; on a
// split run's rank, the images of its rows below the crack line (Engine::exchange_mirror_rows).
template <class S> struct MirrorImages {
  const NodeField<S>& ux;
  const NodeField<S>& uy;
};

// Row j's share; `damage` may be empty (no damage comparison). A split run's rank reads its own
// rows and their mirror images (Communicator::exchange_mirror_rows).
template <class S>
MirrorShare<S> mirror_share_of_row(const GridShape& g, int j, const State<S>& st, const std::vector<S>& damage,
                                   const MirrorImages<S>& images) {
  using W = Wide<S>;
  // Four running maxima, by column modulo 4: one would make every node wait for the previous
  // node's compare-and-move (x87 for double runs). Maxima are exact, so splitting them changes
  // no bits.
  W worst[4] = {W(0), W(0), W(0), W(0)}, largest_squared[4] = {W(0), W(0), W(0), W(0)};
  const bool below = g.row_below_crack_line(j);
  const int row = g.index(0, j), image = g.index(0, g.mirror_row(j));
  MirrorShare<S> share;
  for (int i = 0; i < g.nx; ++i) {
    const int n = row + i;
    const W ux(st.ux[n]), uy(st.uy[n]);
    const W squared = ux * ux + uy * uy;
    if (squared > largest_squared[i & 3]) largest_squared[i & 3] = squared;
    if (!below) continue;
    const int mirror = image + i;
    const W dy = abs(uy + W(images.uy[mirror])), dx = abs(ux - W(images.ux[mirror]));
    if (dy > worst[i & 3]) worst[i & 3] = dy;
    if (dx > worst[i & 3]) worst[i & 3] = dx;
    if (!damage.empty() && !(damage[n] == damage[mirror])) share.damage_mirrored = 0;
  }
  for (int lane = 0; lane < 4; ++lane) {
    if (largest_squared[lane] > share.largest_squared) share.largest_squared = largest_squared[lane];
    if (worst[lane] > share.worst) share.worst = worst[lane];
  }
  return share;
}

template <class S>
std::vector<MirrorShare<S>> mirror_shares(const GridShape& g, int first, int end, const State<S>& st,
                                          const std::vector<S>& damage, const MirrorImages<S>& images, int threads = 0) {
  return row_shares<MirrorShare<S>>(
      g.ny, first, end, g.nx, [&](int j) { return mirror_share_of_row(g, j, st, damage, images); }, threads);
}
template <class S>
std::vector<MirrorShare<S>> mirror_shares(const GridShape& g, int first, int end, const State<S>& st,
                                          const std::vector<S>& damage, int threads = 0) {
  return mirror_shares(g, first, end, st, damage, MirrorImages<S>{st.ux, st.uy}, threads);
}

template <class S> MirrorShare<S> combined(const std::vector<MirrorShare<S>>& rows) {
  MirrorShare<S> all;
  for (const MirrorShare<S>& s : rows) {
    if (s.largest_squared > all.largest_squared) all.largest_squared = s.largest_squared;
    if (s.worst > all.worst) all.worst = s.worst;
    all.damage_mirrored &= s.damage_mirrored;
  }
  return all;
}

// The whole-field measure: the worst pair over the largest |u|. The largest |u| is the square
// root of the largest |u|^2: a correctly rounded square root is monotonic, so max sqrt(q_n) and
// sqrt(max q_n) are the same bits, and one square root replaces one per node.
template <class S> double whole_field_divergence(const MirrorShare<S>& all) {
  using W = Wide<S>;
  const W largest = sqrt(all.largest_squared);
  return largest == W(0) ? 0.0 : to_double(W(all.worst / largest));
}

// Whether the damage field is mirror-symmetric about the crack line, bit for bit. Damage is a
// ratio of bond counts, so mirror nodes with the same intact bonds have the same bits: any
// difference means a bond broke on one side and not on the other.
template <class S> bool damage_is_mirrored(const GridShape& g, const std::vector<S>& damage, int threads = 0) {
  State<S> at_rest;
  at_rest.resize(g.nodes());
  return combined(mirror_shares(g, 0, g.ny, at_rest, damage, threads)).damage_mirrored != 0;
}
template <class S> double whole_field_divergence(const GridShape& g, const State<S>& st, int threads = 0) {
  return whole_field_divergence(combined(mirror_shares(g, 0, g.ny, st, std::vector<S>(), threads)));
}

template <class S> double mirror_pair_divergence(const S& uy_a, const S& uy_b) {
  using W = Wide<S>;
  const W a(uy_a), b(uy_b);
  if (a == W(0)) return std::numeric_limits<double>::quiet_NaN();
  return to_double(W(abs(a + b) / abs(a)));
}

// The sample from every row's shares and the probe's two values.
template <class S> MirrorSample mirror_sample_of(double time, const S& uy_a, const S& uy_b, const std::vector<MirrorShare<S>>& rows) {
  const MirrorShare<S> all = combined(rows);
  MirrorSample out;
  out.damage_mirrored = all.damage_mirrored != 0;
  out.time = time;
  out.uy_a = to_double(uy_a);
  out.uy_b = to_double(uy_b);
  out.divergence = mirror_pair_divergence(uy_a, uy_b);
  out.whole_field = whole_field_divergence(all);
  return out;
}

// One process's sample of the whole plate.
template <class S>
MirrorSample sample_mirror(double time, int a, int b, const GridShape& g, const State<S>& st, const std::vector<S>& damage,
                           int threads = 0) {
  return mirror_sample_of(time, st.uy[a], st.uy[b], mirror_shares(g, 0, g.ny, st, damage, threads));
}

}  // namespace brittle
