#pragma once
// What runs where in the fast kernel: thread bands of rows, column tiles of packs, and the
// rebalancing that moves band edges toward the faster thread. None of it changes a bit: a
// bond whose other end lies in another band or tile is evaluated at both ends, with the same
// arithmetic (fast_kernel.hpp), so any split gives the reference's sums.
//
// Bands: each thread owns the rows [band_start(t), band_start(t + 1)) and processes them
// bottom to top. Tiles: a band's rows are swept once per tile of tile_blocks() packs, so that
// the rows one pass touches stay in the core's L2 cache on wide grids; only the first and last
// pack of a tile (tile_edge) have partners whose owners lie in another tile, when a pack is at
// least `radius` wide.
#include "core/parallel.hpp"
#include "kernel/stencil_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace brittle {

// Whether a pack at tile edge `edge` (Schedule::tile_edge) evaluates a partner term itself:
// its owner (column + `column`) lies to the left for column < 0, to the right for column > 0.
inline bool evaluated_at_tile_edge(int edge, int column) {
  const bool left_is_foreign = edge == 0 || edge == 2, right_is_foreign = edge == 1 || edge == 2;
  return (left_is_foreign && column < 0) || (right_is_foreign && column > 0);
}

// Moves the edges between contiguous ranges of rows (a thread's band, a rank's rows; range r is
// [starts[r], starts[r + 1])) toward the faster range, given each range's smoothed time: an edge
// moves only if the two times differ by more than 2.5 rows' time (a step's time varies by a few %
// from step to step), by half the rows that would make them equal, at least 1 and at most
// `max_rows`, and every range keeps a row. The first and last start stay. True if an edge moved.
inline bool move_edges_toward_faster(std::vector<int>& starts, const std::vector<double>& seconds, int max_rows) {
  bool moved = false;
  for (std::size_t b = 1; b + 1 < starts.size(); ++b) {
    const int below = starts[b] - starts[b - 1], above = starts[b + 1] - starts[b];
    const double slow_below = seconds[b - 1] - seconds[b];
    // How many rows to move: half the way to equal times, in [1, max_rows] and leaving a row.
    auto rows = [&](int room) {
      if (max_rows <= 1 || below < 1 || above < 1) return 1;
      const double half_way = 0.5 * std::abs(slow_below) / (seconds[b - 1] / below + seconds[b] / above);
      return std::clamp(int(std::min(half_way, double(max_rows))), 1, room);
    };
    if (below > 1 && slow_below > 2.5 * seconds[b - 1] / below) starts[b] -= rows(below - 1);
    else if (above > 1 && -slow_below > 2.5 * seconds[b] / above) starts[b] += rows(above - 1);
    else continue;
    moved = true;
  }
  return moved;
}

class Schedule {
 public:
  // `width`: lanes per pack.
  template <class S>
  Schedule(const StencilGeometry<S>& geo, int width)
      : nx_(geo.nx), ny_(geo.ny), blocks_(geo.blocks), width_(width), radius_(geo.radius),
        max_tile_columns_(int(512 * sizeof(double) / sizeof(S))), crossing_(rows_crossing_an_edge(geo.stencil)) {}

  // First row of thread t's band of nt. Every band but the lowest also evaluates the bonds that
  // cross its lower edge (a bond of forward slot f crosses in dj_f rows), about
  // sum_f dj_f / F rows' worth of bonds (1.67 at m = 4.01), so the lowest band gets that much
  // more rows and all bands cost the same.
  int band_start(int t, int nt) const { return band_start_in(t, nt, 0, ny_); }
  // The same split of rows [first, end) (a process's rows, set_rows).
  int band_start_in(int t, int nt, int first, int end) const {
    if (t <= 0) return first;
    if (t >= nt) return end;
    const double cost = (end - first + crossing_ * (nt - 1)) / nt;
    const int start = first + int(std::lround(t * cost - (t - 1) * crossing_));
    return std::clamp(start, band_start_in(t - 1, nt, first, end), end);
  }

  // The rows the evaluations cover: all of them, or a process's share of a split run.
  void set_rows(int first, int end) {
    if (first < 0 || end > ny_ || first >= end) throw std::invalid_argument("rows must be a non-empty range of the grid");
    rows_first_ = first, rows_end_ = end;
    band_starts_.clear();
  }
  int rows_first() const { return rows_first_; }
  int rows_end() const { return rows_end_; }

  // The threads asked for an evaluation (0: OpenMP's default), at most one per row.
  int threads_for(int threads) const { return std::max(1, std::min(team_size(threads), rows_end_ - rows_first_)); }

  // The bands of the next evaluation for a team of `threads`: kept (and rebalanced) from the
  // last one, or fresh if the team size changed.
  void fit(int threads) {
    if (int(band_starts_.size()) == threads + 1) return;
    band_starts_.resize(threads + 1);
    for (int b = 0; b <= threads; ++b) band_starts_[b] = band_start_in(b, threads, rows_first_, rows_end_);
    band_seconds_.assign(threads, 0.0);
    seconds_.assign(threads, 0.0);
    steps_since_move_ = 0;
  }
  // Thread t's band [first, last) in a team of nt (the fitted bands, or the static split if
  // the team turned out to have another size, inside another parallel region).
  int band_first(int t, int nt) const {
    return nt + 1 == int(band_starts_.size()) ? band_starts_[t] : band_start_in(t, nt, rows_first_, rows_end_);
  }
  int band_end(int t, int nt) const {
    return nt + 1 == int(band_starts_.size()) ? band_starts_[t + 1] : band_start_in(t + 1, nt, rows_first_, rows_end_);
  }
  // Thread t's time for its band in this evaluation (rebalance).
  double& seconds(int t) { return seconds_[t]; }

  // Moves band edges toward the faster thread. A core can be slower than the other for seconds
  // at a time (other work on it), and with fixed bands every step waits for the slower one;
  // since the split never changes the bits, the bands may follow the threads' speeds. Smoothed
  // times, one row per move (move_edges_toward_faster) and a pause after each move (it costs
  // the two bands their cached row plans). Measurements: bench/notes.md.
  void rebalance(int team) {
    if (team < 2 || int(band_seconds_.size()) != team) return;
    for (int t = 0; t < team; ++t) band_seconds_[t] = 0.75 * band_seconds_[t] + 0.25 * seconds_[t];
    constexpr int kPauseSteps = 16;
    if (++steps_since_move_ < kPauseSteps) return;
    if (move_edges_toward_faster(band_starts_, band_seconds_, 1)) steps_since_move_ = 0;
  }

  // For tests: the bands of the next evaluation (the first row of each, then ny), so that a
  // test can move them at every step; rebalancing goes on from there. Ignored if the thread
  // team turns out to have another size.
  void set_band_starts(std::vector<int> starts) {
    if (starts.size() < 2 || starts.front() != rows_first_ || starts.back() != rows_end_ ||
        !std::is_sorted(starts.begin(), starts.end()))
      throw std::invalid_argument("band starts must rise from the first row to the end of the rows (0 to ny)");
    band_starts_ = std::move(starts);
    band_seconds_.assign(band_starts_.size() - 1, 0.0);
    seconds_.assign(band_starts_.size() - 1, 0.0);
    steps_since_move_ = 0;
  }
  const std::vector<int>& band_starts() const { return band_starts_; }

  // Packs per column tile. Scalar types, or horizons wider than a pack: one tile. Otherwise at
  // most 512 double columns (proportionally more for narrower scalars), so that the paper's
  // 404-wide grid stays one tile (bench/notes.md, "Wide grids").
  int tile_blocks() const {
    if (width_ < radius_) return blocks_;
    if (tile_blocks_override_ > 0) return std::min(tile_blocks_override_, blocks_);
    const int tiles = (nx_ + max_tile_columns_ - 1) / max_tile_columns_;
    return (blocks_ + tiles - 1) / tiles;
  }
  // For tests: tiles of `blocks` packs (0: the automatic width).
  void set_tile_blocks(int blocks) { tile_blocks_override_ = std::max(0, blocks); }
  int tile_count() const { return (blocks_ + tile_blocks() - 1) / tile_blocks(); }
  // Which edge of its tile pack `block` is at: -1 none, 0 first, 1 last, 2 both (a one-pack tile).
  int tile_edge(int block, int tile_blocks) const {
    const bool first = block > 0 && block % tile_blocks == 0;
    const bool last = block + 1 < blocks_ && (block + 1) % tile_blocks == 0;
    return first && last ? 2 : first ? 0 : last ? 1 : -1;
  }
  // Whether the other end of a bond that band [.., band_end) evaluates at its lower end
  // evaluates it too: that end's row lies in a band above, or its pack (at `partner_column`) is
  // at a tile edge facing the owner (`owner_offset`: owner column - partner column).
  bool partner_evaluates(int partner_row, int band_end, int partner_column, int owner_offset) const {
    const int partner_edge = tile_edge(partner_column / width_, tile_blocks());
    return partner_row >= band_end || evaluated_at_tile_edge(partner_edge, owner_offset);
  }
  // Whether every partner column of every lane of pack `block` is on the grid (no lane masks).
  bool interior_pack(int block) const {
    const int i0 = block * width_;
    return i0 >= radius_ && i0 + width_ + radius_ <= nx_;
  }

 private:
  int nx_, ny_, blocks_, width_, radius_, max_tile_columns_;
  int rows_first_ = 0, rows_end_ = ny_;  // set_rows
  double crossing_;                   // rows' worth of bonds crossing a band's lower edge
  std::vector<int> band_starts_;      // first row of each thread's band, then ny (rebalance)
  std::vector<double> band_seconds_;  // smoothed time of each band's evaluation
  std::vector<double> seconds_;       // each band's time in the last evaluation
  int steps_since_move_ = 0;
  int tile_blocks_override_ = 0;      // set_tile_blocks
};

}  // namespace brittle
