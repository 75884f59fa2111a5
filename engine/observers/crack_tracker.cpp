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

}  // namespace

CrackState find_crack(const GridShape& g, const std::vector<double>& damage, const CrackOptions& options) {
  CrackState state;
  const int n_nodes = int(g.nodes());
  std::vector<char> cracked(n_nodes, 0);
  int mirrored = 0;
  // The loaded edge rows (the body force acts on the outermost row) tear off under high loads;
  // that damage is no crack, and once a crack meets it the band would route the crack's path
  // along the edge. So nodes within one horizon of the top and bottom edges are left out.
  const Spacing spacing(g);
  const double radius = std::max(options.neighbourhood, 2 * std::max(g.dx, spacing.dy));
  const double edge = g.half_width() - radius;
  // The band's nodes also as a list in index order: the scans below visit only them (the
  // tracker runs on the main thread while the other threads wait, every 0.5 us of a run).
  std::vector<int> band;
  for (int j = 0; j < g.ny; ++j) {
    if (!(std::abs(g.sym_y(j)) < edge)) continue;
    for (int n = g.index(0, j), end = n + g.nx; n < end; ++n)
      if (damage[n] >= options.threshold) {
        cracked[n] = 1;
        band.push_back(n);
      }
  }
  for (const int n : band) mirrored += cracked[g.mirror(n)];
  state.damaged_nodes = int(band.size());
  state.mirror_symmetry = state.damaged_nodes ? double(mirrored) / state.damaged_nodes : 1.0;
  if (!state.damaged_nodes) return state;

  const Geodesic geo = band_distances(g, cracked, band, radius + g.dx);
  const int reach = spacing.reach_x(radius), reach_y = spacing.reach_y(radius);

  // Tip candidates: reached nodes farther along than every reached node within `radius`
  // (ties broken by index, so each tip region yields one node).
  std::vector<int> candidates;
  for (const int n : band) {
    if (geo.distance[n] == kUnreached) continue;
    const int i = g.column(n), j = g.row(n);
    bool is_max = true;
    for (int dj = -reach_y; dj <= reach_y && is_max; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        const int i2 = i + di, j2 = j + dj;
        if ((!di && !dj) || i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
        if (spacing.squared(di, dj) > radius * radius) continue;
        const int m = g.index(i2, j2);
        if (geo.distance[m] == kUnreached) continue;
        if (geo.distance[m] > geo.distance[n] || (geo.distance[m] == geo.distance[n] && m < n)) {
          is_max = false;
          break;
        }
      }
    if (is_max) candidates.push_back(n);
  }
  std::sort(candidates.begin(), candidates.end(),
            [&](int a, int b) { return geo.distance[a] != geo.distance[b] ? geo.distance[a] > geo.distance[b] : a < b; });

  // Accept branches longest first. Each accepted path claims the nodes within `radius` of it
  // (a candidate there is a bump on its flank), and each claimed node remembers its nearest
  // accepted path node (`owner`) and the squared distance to it.
  std::vector<char> claimed(n_nodes, 0);
  std::vector<int> owner(n_nodes, -1);
  std::vector<double> owner_distance(n_nodes, kUnreached);
  auto position = [&](int n) { return std::pair<double, double>{g.sym_x(g.column(n)), g.sym_y(g.row(n))}; };
  auto mark_path = [&](int from, int to) {
    for (int n = from; n != -1; n = geo.parent[n]) {
      const int i = g.column(n), j = g.row(n);
      for (int dj = -reach_y; dj <= reach_y; ++dj)
        for (int di = -reach; di <= reach; ++di) {
          const int i2 = i + di, j2 = j + dj;
          if (i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
          const double r2 = spacing.squared(di, dj);
          if (r2 > radius * radius) continue;
          const int m = g.index(i2, j2);
          claimed[m] = 1;
          if (r2 < owner_distance[m]) {
            owner_distance[m] = r2;
            owner[m] = n;
          }
        }
      if (n == to) break;
    }
  };
  // A tip's path length: along its chain to the seed, plus the seed's distance from the
  // pre-crack tip (0, 0) (the seeds are the damaged nodes within about a horizon of it).
  auto tip_of = [&](int n) {
    int root = n;
    while (geo.parent[root] != -1) root = geo.parent[root];
    return CrackTip{g.sym_x(g.column(n)), g.sym_y(g.row(n)), chain_length(g, geo, n, -1) + geo.distance[root]};
  };
  // Directions are taken over about two horizons (at least two spacings): long enough to
  // average out the 8-neighbour staircase, short enough to stay local.
  const int direction_nodes = std::max(2, 2 * reach);
  // The node `count` steps from `n` towards the pre-crack tip (or the seed, if nearer).
  auto upstream = [&](int n, int count) {
    for (int k = 0; k < count && geo.parent[n] != -1; ++k) n = geo.parent[n];
    return n;
  };
  auto angle_between = [](std::pair<double, double> a, std::pair<double, double> b) {
    const double na = std::hypot(a.first, a.second), nb = std::hypot(b.first, b.second);
    if (na == 0 || nb == 0) return 0.0;
    const double c = std::min(1.0, std::abs(a.first * b.first + a.second * b.second) / (na * nb));
    return std::acos(c) * 180.0 / std::acos(-1.0);
  };
  for (size_t k = 0; k < candidates.size(); ++k) {
    const int tip = candidates[k];
    if (k == 0) {
      state.tips.push_back(tip_of(tip));
      mark_path(tip, -1);
      continue;
    }
    if (claimed[tip]) continue;
    // The branching point: walking from the tip towards the pre-crack, the side branch first
    // comes within `radius` of the accepted paths, then keeps closing on them until it has
    // merged. Its last step closer is the junction. (Stopping at the first contact would put
    // the point up to a couple of horizons past the fork; stopping only at a few spacings would
    // follow a wide band's far flank all the way back along the stem.)
    std::vector<int> chain{tip};  // tip ... junction, along the side branch
    while (geo.parent[chain.back()] != -1 && !claimed[chain.back()]) chain.push_back(geo.parent[chain.back()]);
    while (geo.parent[chain.back()] != -1 && owner_distance[geo.parent[chain.back()]] < owner_distance[chain.back()])
      chain.push_back(geo.parent[chain.back()]);
    const int junction = chain.back();
    CrackBranchPoint point{g.sym_x(g.column(junction)), g.sym_y(g.row(junction)), 0.0};
    if (owner[junction] >= 0) {
      // Side direction: the chord of the side branch from one to three horizons out of the
      // junction (or what there is of it). The first horizon is skipped: there the side
      // branch's path still runs in the merged damage of the junction, often along the parent
      // for a node or two. Parent direction: along the parent path over two horizons up to its
      // node nearest the junction.
      auto along = [&](size_t steps) { return chain[chain.size() - 1 - std::min(chain.size() - 1, steps)]; };
      const size_t near_steps = chain.size() > size_t(direction_nodes) ? size_t(reach) : 0;
      const int from = along(near_steps), to = along(size_t(3 * reach));
      const int p = owner[junction], up = upstream(p, direction_nodes);
      const auto [fx, fy] = position(from);
      const auto [tx, ty] = position(to);
      const auto [px, py] = position(p);
      const auto [ux, uy] = position(up);
      point.angle = angle_between({tx - fx, ty - fy}, {px - ux, py - uy});
    }
    if (chain_length(g, geo, tip, junction) >= options.min_branch_length) {
      state.tips.push_back(tip_of(tip));
      state.branch_points.push_back(point);
      mark_path(tip, junction);
    } else {
      state.attempts.push_back(tip_of(tip));
      state.attempt_points.push_back(point);
    }
  }
  return state;
}

int secondary_crack_count(const CrackState& state, double min_angle) {
  return int(std::count_if(state.branch_points.begin(), state.branch_points.end(),
                           [&](const CrackBranchPoint& p) { return p.angle >= min_angle; }));
}

}  // namespace brittle
