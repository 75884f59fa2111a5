#include "observers/crack_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace brittle {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

// Distances between nodes in metres, on square cells or on a vertex grid's dx x dy cells. On
// square cells every expression is the one the tracker always used (the same bits).
struct Spacing {
  explicit Spacing(const GridShape& g) : dx(g.dx), dy(g.row_spacing()), square(dy == dx) {}
  double dx, dy;
  bool square;
  double squared(int di, int dj) const { return square ? (di * di + dj * dj) * dx * dx : di * di * dx * dx + dj * dj * dy * dy; }
  double step(int di, int dj) const {
    if (di && dj) return square ? std::sqrt(2.0) * dx : std::hypot(dx, dy);
    return di ? dx : dy;
  }
  // Offsets within `radius` along x and y.
  int reach_x(double radius) const { return int(std::ceil(radius / dx)); }
  int reach_y(double radius) const { return int(std::ceil(radius / dy)); }
};

struct Geodesic {
  std::vector<double> distance;  // along 8-connected damaged nodes, m; kUnreached elsewhere
  std::vector<int> parent;       // -1 at a seed
};

// Dijkstra from the damaged nodes next to the pre-crack tip (0, 0) through the damaged band
// (`cracked` per node, `band` the same nodes as a list).
Geodesic band_distances(const GridShape& g, const std::vector<char>& cracked, const std::vector<int>& band,
                        double seed_radius) {
  Geodesic out{std::vector<double>(g.nodes(), kUnreached), std::vector<int>(g.nodes(), -1)};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const int n : band) {
    const double x = g.sym_x(g.column(n)), y = g.sym_y(g.row(n));
    if (std::abs(x) <= seed_radius && std::abs(y) <= seed_radius) {
      out.distance[n] = std::hypot(x, y);
      queue.push({out.distance[n], n});
    }
  }
  const Spacing spacing(g);
  while (!queue.empty()) {
    const auto [d, n] = queue.top();
    queue.pop();
    if (d > out.distance[n]) continue;
    const int i = g.column(n), j = g.row(n);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (!di && !dj) continue;
        const int i2 = i + di, j2 = j + dj;
        if (i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
        const int m = g.index(i2, j2);
        if (!cracked[m]) continue;
        const double nd = d + spacing.step(di, dj);
        if (nd < out.distance[m]) {
          out.distance[m] = nd;
          out.parent[m] = n;
          queue.push({nd, m});
        }
      }
  }
  return out;
}

// Euclidean length of the chain from `from` back to `to` (exclusive), sampled every few nodes
// so the 8-neighbour staircase does not inflate slanted branches.
double chain_length(const GridShape& g, const Geodesic& geo, int from, int to) {
  constexpr int kStride = 3;
  double length = 0;
  int anchor = from, count = 0;
  for (int n = from; n != -1; n = geo.parent[n]) {
    const bool last = n == to || geo.parent[n] == -1;
    if (++count % kStride == 0 || last) {
      length += std::hypot(g.sym_x(g.column(n)) - g.sym_x(g.column(anchor)), g.sym_y(g.row(n)) - g.sym_y(g.row(anchor)));
      anchor = n;
    }
    if (n == to) break;
  }
  return length;
}

// The damaged band the tracker reads: nodes with D >= threshold, outside the loaded-edge bands.
// The loaded edge rows (the body force acts on the outermost row) tear off under high loads;
// that damage is no crack, and once a crack meets it the band would route the crack's path
// along the edge. So nodes within one horizon of the top and bottom edges are left out.
struct Band {
  std::vector<char> cracked;  // per node
  // The same nodes as a list in index order: the scans visit only them (the tracker runs on
  // the main thread while the other threads wait, every 0.5 us of a run).
  std::vector<int> nodes;
};

Band select_band(const GridShape& g, const std::vector<double>& damage, double threshold, double radius) {
  Band band{std::vector<char>(g.nodes(), 0), {}};
  const double edge = g.half_width() - radius;
  for (int j = 0; j < g.ny; ++j) {
    if (!(std::abs(g.sym_y(j)) < edge)) continue;
    for (int n = g.index(0, j), end = n + g.nx; n < end; ++n)
      if (damage[n] >= threshold) {
        band.cracked[n] = 1;
        band.nodes.push_back(n);
      }
  }
  return band;
}

// Fraction of the band's nodes whose mirror node about y = 0 is in the band too (1 if empty).
double mirror_symmetry(const GridShape& g, const Band& band) {
  int mirrored = 0;
  for (const int n : band.nodes) mirrored += band.cracked[g.mirror(n)];
  const int count = int(band.nodes.size());
  return count ? double(mirrored) / count : 1.0;
}

// The neighbourhood of `radius` about a node: the offsets within it along x and y, and the test
// of an offset's squared length.
struct Neighbourhood {
  Neighbourhood(const GridShape& g, double radius)
      : spacing(g), radius(radius), reach(spacing.reach_x(radius)), reach_y(spacing.reach_y(radius)) {}
  Spacing spacing;
  double radius;
  int reach, reach_y;
};

// Whether no reached node within `radius` of n is farther along (ties broken by index, so each
// tip region yields one node).
bool farthest_nearby(const GridShape& g, const Geodesic& geo, const Neighbourhood& near, int n) {
  const int i = g.column(n), j = g.row(n);
  for (int dj = -near.reach_y; dj <= near.reach_y; ++dj)
    for (int di = -near.reach; di <= near.reach; ++di) {
      const int i2 = i + di, j2 = j + dj;
      if ((!di && !dj) || i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
      if (near.spacing.squared(di, dj) > near.radius * near.radius) continue;
      const int m = g.index(i2, j2);
      if (geo.distance[m] == kUnreached) continue;
      if (geo.distance[m] > geo.distance[n] || (geo.distance[m] == geo.distance[n] && m < n)) return false;
    }
  return true;
}

// Tip candidates: reached nodes farther along than every reached node near them, farthest first.
std::vector<int> tip_candidates(const GridShape& g, const Band& band, const Geodesic& geo, const Neighbourhood& near) {
  std::vector<int> candidates;
  for (const int n : band.nodes)
    if (geo.distance[n] != kUnreached && farthest_nearby(g, geo, near, n)) candidates.push_back(n);
  std::sort(candidates.begin(), candidates.end(),
            [&](int a, int b) { return geo.distance[a] != geo.distance[b] ? geo.distance[a] > geo.distance[b] : a < b; });
  return candidates;
}

// The accepted paths' claim on the grid. Each accepted path claims the nodes within `radius` of
// it (a candidate there is a bump on its flank), and each claimed node remembers its nearest
// accepted path node (`owner`) and the squared distance to it.
struct Claims {
  explicit Claims(int nodes) : claimed(nodes, 0), owner(nodes, -1), owner_distance(nodes, kUnreached) {}
  std::vector<char> claimed;
  std::vector<int> owner;
  std::vector<double> owner_distance;

  // Claims the neighbourhood of the chain from `from` back to `to` (-1: to the seed).
  void mark_path(const GridShape& g, const Geodesic& geo, const Neighbourhood& near, int from, int to) {
    for (int n = from; n != -1; n = geo.parent[n]) {
      const int i = g.column(n), j = g.row(n);
      for (int dj = -near.reach_y; dj <= near.reach_y; ++dj)
        for (int di = -near.reach; di <= near.reach; ++di) {
          const int i2 = i + di, j2 = j + dj;
          if (i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
          const double r2 = near.spacing.squared(di, dj);
          if (r2 > near.radius * near.radius) continue;
          const int m = g.index(i2, j2);
          claimed[m] = 1;
          if (r2 < owner_distance[m]) {
            owner_distance[m] = r2;
            owner[m] = n;
          }
        }
      if (n == to) break;
    }
  }
};

std::pair<double, double> position(const GridShape& g, int n) { return {g.sym_x(g.column(n)), g.sym_y(g.row(n))}; }

// A tip's path length: along its chain to the seed, plus the seed's distance from the
// pre-crack tip (0, 0) (the seeds are the damaged nodes within about a horizon of it).
CrackTip tip_of(const GridShape& g, const Geodesic& geo, int n) {
  int root = n;
  while (geo.parent[root] != -1) root = geo.parent[root];
  return CrackTip{g.sym_x(g.column(n)), g.sym_y(g.row(n)), chain_length(g, geo, n, -1) + geo.distance[root]};
}

// The node `count` steps from `n` towards the pre-crack tip (or the seed, if nearer).
int upstream(const Geodesic& geo, int n, int count) {
  for (int k = 0; k < count && geo.parent[n] != -1; ++k) n = geo.parent[n];
  return n;
}

// Angle between two directions, in degrees from 0 to 90 (0 if either is zero).
double angle_between(std::pair<double, double> a, std::pair<double, double> b) {
  const double na = std::hypot(a.first, a.second), nb = std::hypot(b.first, b.second);
  if (na == 0 || nb == 0) return 0.0;
  const double c = std::min(1.0, std::abs(a.first * b.first + a.second * b.second) / (na * nb));
  return std::acos(c) * 180.0 / std::acos(-1.0);
}

// The side branch from `tip` to its branching point (tip ... junction): walking from the tip
// towards the pre-crack, the side branch first comes within `radius` of the accepted paths,
// then keeps closing on them until it has merged. Its last step closer is the junction.
// (Stopping at the first contact would put the point up to a couple of horizons past the fork;
// stopping only at a few spacings would follow a wide band's far flank all the way back along
// the stem.)
std::vector<int> side_chain(const Geodesic& geo, const Claims& claims, int tip) {
  std::vector<int> chain{tip};
  while (geo.parent[chain.back()] != -1 && !claims.claimed[chain.back()]) chain.push_back(geo.parent[chain.back()]);
  while (geo.parent[chain.back()] != -1 && claims.owner_distance[geo.parent[chain.back()]] < claims.owner_distance[chain.back()])
    chain.push_back(geo.parent[chain.back()]);
  return chain;
}

// The branching point at the end of `chain`, with the angle between the side branch and the
// path it leaves. Directions are taken over about two horizons (at least two spacings): long
// enough to average out the 8-neighbour staircase, short enough to stay local.
CrackBranchPoint branch_point(const GridShape& g, const Geodesic& geo, const Claims& claims, const std::vector<int>& chain,
                              int reach) {
  const int junction = chain.back();
  CrackBranchPoint point{g.sym_x(g.column(junction)), g.sym_y(g.row(junction)), 0.0};
  if (claims.owner[junction] < 0) return point;
  // Side direction: the chord of the side branch from one to three horizons out of the
  // junction (or what there is of it). The first horizon is skipped: there the side branch's
  // path still runs in the merged damage of the junction, often along the parent for a node or
  // two. Parent direction: along the parent path over two horizons up to its node nearest the
  // junction.
  const int direction_nodes = std::max(2, 2 * reach);
  auto along = [&](size_t steps) { return chain[chain.size() - 1 - std::min(chain.size() - 1, steps)]; };
  const size_t near_steps = chain.size() > size_t(direction_nodes) ? size_t(reach) : 0;
  const int from = along(near_steps), to = along(size_t(3 * reach));
  const int p = claims.owner[junction], up = upstream(geo, p, direction_nodes);
  const auto [fx, fy] = position(g, from);
  const auto [tx, ty] = position(g, to);
  const auto [px, py] = position(g, p);
  const auto [ux, uy] = position(g, up);
  point.angle = angle_between({tx - fx, ty - fy}, {px - ux, py - uy});
  return point;
}

}  // namespace

CrackState find_crack(const GridShape& g, const std::vector<double>& damage, const CrackOptions& options) {
  CrackState state;
  const Neighbourhood near(g, std::max(options.neighbourhood, 2 * std::max(g.dx, g.row_spacing())));
  const Band band = select_band(g, damage, options.threshold, near.radius);
  state.damaged_nodes = int(band.nodes.size());
  state.mirror_symmetry = mirror_symmetry(g, band);
  if (!state.damaged_nodes) return state;

  const Geodesic geo = band_distances(g, band.cracked, band.nodes, near.radius + g.dx);
  const std::vector<int> candidates = tip_candidates(g, band, geo, near);
  // Accept branches longest first: the longest is the main crack, a later candidate a side
  // branch unless it is a bump on the flank of an accepted path.
  Claims claims(int(g.nodes()));
  for (size_t k = 0; k < candidates.size(); ++k) {
    const int tip = candidates[k];
    if (k == 0) {
      state.tips.push_back(tip_of(g, geo, tip));
      claims.mark_path(g, geo, near, tip, -1);
      continue;
    }
    if (claims.claimed[tip]) continue;
    const std::vector<int> chain = side_chain(geo, claims, tip);
    const CrackBranchPoint point = branch_point(g, geo, claims, chain, near.reach);
    if (chain_length(g, geo, tip, chain.back()) >= options.min_branch_length) {
      state.tips.push_back(tip_of(g, geo, tip));
      state.branch_points.push_back(point);
      claims.mark_path(g, geo, near, tip, chain.back());
    } else {
      state.attempts.push_back(tip_of(g, geo, tip));
      state.attempt_points.push_back(point);
    }
  }
  return state;
}

int secondary_crack_count(const CrackState& state, double min_angle) {
  return int(std::count_if(state.branch_points.begin(), state.branch_points.end(),
                           [&](const CrackBranchPoint& p) { return p.angle >= min_angle; }));
}

std::vector<double> damage_field_of(const GridShape& g, const std::vector<int>& damaged_nodes) {
  std::vector<double> damage(std::size_t(g.nodes()), 0.0);
  for (const int n : damaged_nodes) damage[std::size_t(n)] = 1.0;
  return damage;
}

}  // namespace brittle
