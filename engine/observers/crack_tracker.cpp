#include "observers/crack_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace brittle {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

struct Geodesic {
  std::vector<double> distance;  // along 8-connected damaged nodes, m; kUnreached elsewhere
  std::vector<int> parent;       // -1 at a seed
};

// Dijkstra from the damaged nodes next to the pre-crack tip (0, 0) through the damaged band.
Geodesic band_distances(const GridShape& g, const std::vector<char>& cracked, double seed_radius) {
  Geodesic out{std::vector<double>(g.nodes(), kUnreached), std::vector<int>(g.nodes(), -1)};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int n = 0; n < g.nodes(); ++n) {
    if (!cracked[n]) continue;
    const double x = g.sym_x(g.column(n)), y = g.sym_y(g.row(n));
    if (std::abs(x) <= seed_radius && std::abs(y) <= seed_radius) {
      out.distance[n] = std::hypot(x, y);
      queue.push({out.distance[n], n});
    }
  }
  const double diagonal = std::sqrt(2.0) * g.dx;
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
        const double nd = d + (di && dj ? diagonal : g.dx);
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
  for (int n = 0; n < n_nodes; ++n) cracked[n] = damage[n] >= options.threshold;
  for (int n = 0; n < n_nodes; ++n)
    if (cracked[n]) {
      ++state.damaged_nodes;
      mirrored += cracked[g.mirror(n)];
    }
  state.mirror_symmetry = state.damaged_nodes ? double(mirrored) / state.damaged_nodes : 1.0;
  if (!state.damaged_nodes) return state;

  const double radius = std::max(options.neighbourhood, 2 * g.dx);
  const Geodesic geo = band_distances(g, cracked, radius + g.dx);
  const int reach = int(std::ceil(radius / g.dx));

  // Tip candidates: reached nodes farther along than every reached node within `radius`
  // (ties broken by index, so each tip region yields one node).
  std::vector<int> candidates;
  for (int n = 0; n < n_nodes; ++n) {
    if (geo.distance[n] == kUnreached) continue;
    const int i = g.column(n), j = g.row(n);
    bool is_max = true;
    for (int dj = -reach; dj <= reach && is_max; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        const int i2 = i + di, j2 = j + dj;
        if ((!di && !dj) || i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
        if ((di * di + dj * dj) * g.dx * g.dx > radius * radius) continue;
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
  // (a candidate there is a bump on its flank) and marks the nodes within two spacings of it
  // (a later path that reaches them has joined it: that node is the branching point).
  std::vector<char> claimed(n_nodes, 0), joined(n_nodes, 0);
  const double touch = 2.01 * g.dx;
  auto mark_path = [&](int from, int to) {
    for (int n = from; n != -1; n = geo.parent[n]) {
      const int i = g.column(n), j = g.row(n);
      for (int dj = -reach; dj <= reach; ++dj)
        for (int di = -reach; di <= reach; ++di) {
          const int i2 = i + di, j2 = j + dj;
          if (i2 < 0 || i2 >= g.nx || j2 < 0 || j2 >= g.ny) continue;
          const double r2 = (di * di + dj * dj) * g.dx * g.dx;
          if (r2 <= radius * radius) claimed[g.index(i2, j2)] = 1;
          if (r2 <= touch * touch) joined[g.index(i2, j2)] = 1;
        }
      if (n == to) break;
    }
  };
  auto tip_of = [&](int n) {
    return CrackTip{g.sym_x(g.column(n)), g.sym_y(g.row(n)), chain_length(g, geo, n, -1)};
  };
  for (size_t k = 0; k < candidates.size(); ++k) {
    const int tip = candidates[k];
    if (k == 0) {
      state.tips.push_back(tip_of(tip));
      mark_path(tip, -1);
      continue;
    }
    if (claimed[tip]) continue;
    int junction = tip;
    while (geo.parent[junction] != -1 && !joined[junction]) junction = geo.parent[junction];
    const CrackBranchPoint point{g.sym_x(g.column(junction)), g.sym_y(g.row(junction))};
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

}  // namespace brittle
