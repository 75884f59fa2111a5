#pragma once
// Engine<S, Acc> split over processes: each rank owns a contiguous range of rows. A rank is one
// more kind of band (kernel/schedule.hpp): it evaluates and integrates only its own rows, and a
// bond with an end in another rank's rows is evaluated on both sides, each end summing its own
// terms in its family order, so no bit depends on the number of ranks and nothing is reduced
// across them. What an evaluation reads of the partners is u and (damage-dependent model)
// s_crit; both are copied from their owners into the halo rows, `radius` rows either side,
// before every evaluation. The engine's per-node arrays (u, v, a, the body force and C) hold
// only a rank's rows and its halo rows on every rank but rank 0, which holds the plate for the
// files it writes; the kernels' bond state and the recorder's fields are still plate-sized on
// every rank (README, "Running under MPI", says what it costs). The checks and samples are computed by rows,
// each rank its own, and combined on rank 0 in row order (row_shares_to_root); synchronize()
// fills in the other ranks' rows on rank 0 only for what needs the plate: snapshots,
// checkpoints and the outputs at the end.
// Included only by run/engine_impl.hpp.
#include "core/errors.hpp"
#include "discretization/stencil.hpp"
#include "run/engine.hpp"

#include "kernel/schedule.hpp"

#include <chrono>
#include <cstdlib>

namespace brittle {

template <class S, class Acc> void Engine<S, Acc>::distribute(Communicator& comm) {
  if (comm.size() == 1) return;
  const GridShape& g = grid_.shape;
  if (comm.size() > g.ny)
    throw InputError("mpirun -np", "at most one rank per row: " + std::to_string(g.ny) + " for this grid; got " +
                                       std::to_string(comm.size()));
  rows_ = balanced_row_starts(g.ny, comm.size(), rows_crossing_an_edge(search_order_stencil(scene_.grid.horizon_factor)));
  if (!kernel_->set_rows(0, g.ny))  // the rows are the kernel's at the end of the constructor (split_kernel)
    throw InputError("conventions.damage_update",
                     "in_loop refreshes each node's s_crit as the node loop passes it, a chain through every node in "
                     "index order that cannot be split into ranks: lagged, or mpirun -np 1 for this scene");
  comm_ = &comm;
  shuffle_rank_rows_ = std::getenv("BRITTLE_TEST_SHUFFLE_RANK_ROWS") != nullptr;
}

template <class S, class Acc> void Engine<S, Acc>::split_kernel() {
  const RowRange own = own_rows();
  hold_rows(own.first, own.end);
  kernel_->set_rows(own.first, own.end);
}

template <class S, class Acc> typename Engine<S, Acc>::NodeRange Engine<S, Acc>::held_nodes(RowRange rows) const {
  const GridShape& g = grid_.shape;
  const int radius = stencil_radius(scene_.grid.horizon_factor);
  if (comm_->rank() == 0) return {0, g.nodes()};  // it writes the files, from the plate a gather gives it
  return {std::int64_t(std::max(0, rows.first - radius)) * g.nx, std::int64_t(std::min(g.ny, rows.end + radius)) * g.nx};
}

template <class S, class Acc> void Engine<S, Acc>::hold_rows(int first, int end) {
  const auto [from, to] = held_nodes({first, end});
  state_.rewindow(from, to);
  body_force_y_.rewindow(from, to);
  if (!complementary_work_per_node_.empty()) complementary_work_per_node_.rewindow(from, to);
  kernel_->set_state_first_node(from);
  communication_.largest_state_nodes = std::max(communication_.largest_state_nodes, state_.nodes());
}

// The halo: what the partners' evaluations read (u, and s_crit for the damage-dependent model).
// The samples: all but the accelerations. Everything: all a rank's rows hold.
template <class S, class Acc> std::vector<NodeArray> Engine<S, Acc>::node_arrays(Arrays which) {
  const bool halo = which == Arrays::Halo;
  std::vector<NodeArray> out;
  const int nx = grid_.shape.nx;
  auto held = [nx](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    return NodeArray{field.data(), sizeof(T), int(field.first_node() / nx)};
  };
  for (auto* f : {&state_.ux, &state_.uy, &state_.vx, &state_.vy, &state_.ax, &state_.ay}) {
    const bool read_by_partners = f == &state_.ux || f == &state_.uy, acceleration = f == &state_.ax || f == &state_.ay;
    if (halo ? read_by_partners : which == Arrays::Everything || !acceleration) out.push_back(held(*f));
  }
  for (const auto& a : kernel_->bond_arrays(halo)) out.push_back({a.data, a.bytes});  // the plate's
  if (!halo && !complementary_work_per_node_.empty()) out.push_back(held(complementary_work_per_node_));
  return out;
}

namespace detail {
// Adds the wall time of `work` to `seconds`.
template <class F> inline void timed(double& seconds, F&& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace detail
using detail::timed;

template <class S, class Acc> void Engine<S, Acc>::synchronize(Gather what) {
  if (!comm_) return;
  const Arrays which = what == Gather::Everything ? Arrays::Everything : Arrays::Samples;
  timed(communication_.gather_seconds, [&] { comm_->gather_rows(node_arrays(which), grid_.shape.nx, rows_); });
  ++communication_.plate_gathers;
}

template <class S, class Acc> void Engine<S, Acc>::energy_density(std::vector<Wide<S>>& out, bool on_root) const {
  kernel_->energy_density(state_.ux.data(), state_.uy.data(), out);  // a split run: this rank's rows
  if (!comm_ || !on_root) return;
  timed(communication_.gather_seconds,
        [&] { comm_->gather_rows({{out.data(), sizeof(Wide<S>)}}, grid_.shape.nx, rows_); });
}

template <class S, class Acc> typename Engine<S, Acc>::RowRange Engine<S, Acc>::own_rows() const {
  if (!comm_) return {0, grid_.shape.ny};
  return {rows_[comm_->rank()], rows_[comm_->rank() + 1]};
}

template <class S, class Acc> MirrorImages<S> Engine<S, Acc>::exchange_mirror_rows(std::vector<S>& field) {
  if (!comm_) return {state_.ux, state_.uy};
  const GridShape& g = grid_.shape;
  field.resize(std::size_t(g.nodes()));
  // The images of own rows [first, min(end, below)): rows [ny - min(end, below), ny - first).
  const RowRange own = own_rows();
  const int below = g.rows_below_crack_line(), last = std::min(own.end, below);
  const int image_first = own.first < last ? g.ny - last : 0, image_end = own.first < last ? g.ny - own.first : 0;
  mirror_ux_.rewindow(std::int64_t(image_first) * g.nx, std::int64_t(image_end) * g.nx);
  mirror_uy_.rewindow(std::int64_t(image_first) * g.nx, std::int64_t(image_end) * g.nx);
  // The images this rank owns itself (the rows at the crack line when its rows straddle it).
  for (std::int64_t n = std::int64_t(std::max(image_first, own.first)) * g.nx; n < std::int64_t(std::min(image_end, own.end)) * g.nx; ++n)
    mirror_ux_[n] = state_.ux[n], mirror_uy_[n] = state_.uy[n];
  time_samples([&] {
    auto held = [&](NodeField<S>& f) { return NodeArray{f.data(), sizeof(S), int(f.first_node() / g.nx)}; };
    const NodeArray damage{field.data(), sizeof(S), 0};
    comm_->exchange_mirror_rows({held(state_.ux), held(state_.uy), damage}, {held(mirror_ux_), held(mirror_uy_), damage}, g.nx,
                                rows_, below);
  });
  return {mirror_ux_, mirror_uy_};
}

template <class S, class Acc> std::string Engine<S, Acc>::bytes_to_root(const std::string& bytes) const {
  if (!comm_) return bytes;
  std::string all;
  time_samples([&] { all = comm_->gather_bytes(bytes); });
  return all;
}

template <class S, class Acc> std::int64_t Engine<S, Acc>::broken_bonds() const {
  if (!comm_) return kernel_->broken_bonds();
  const std::int64_t nx = grid_.shape.nx;
  const RowRange own = own_rows();
  const std::int64_t mine = kernel_->broken_bond_ends_of_nodes(own.first * nx, own.end * nx);
  std::int64_t all = 0;
  time_samples([&] { all = comm_->sum(mine); });
  return all / 2;
}

template <class S, class Acc> void Engine<S, Acc>::exchange_halo() {
  comm_->exchange_halo(node_arrays(Arrays::Halo), int(grid_.shape.nx), rows_, stencil_radius(scene_.grid.horizon_factor));
}

template <class S, class Acc> void Engine<S, Acc>::distributed_step() {
  const std::int64_t nx = grid_.shape.nx, first = rows_[comm_->rank()] * nx, end = rows_[comm_->rank() + 1] * nx;
  const bool load_changes = preloaded_ && preloaded_traction(step_ + 1) != applied_traction_;
  const bool velocity_verlet = scene_.numerics.integrator == Integrator::VelocityVerlet;
  double seconds = 0;  // this rank's work, without the waits in the halo exchange
  NodeField<S> uy_before;
  timed(seconds, [&] {
    if (load_changes) uy_before = state_.uy;
    if (velocity_verlet) kick_drift(state_, half_dt_, dt_, threads_, first, end, rounding_clock(step_));
    else position_verlet_kick_drift(state_, step_, dt_, threads_, first, end, rounding_clock(step_));
    if (scene_.numerics.single_precision_part == SinglePrecisionPart::Displacements)
      store_displacements_as_float(state_, first, end);
    if (load_changes) advance_load(uy_before, first, end);
  });
  timed(communication_.halo_seconds, [&] { exchange_halo(); });
  timed(seconds, [&] {
    evaluate_accelerations(step_ + 1);
    if (velocity_verlet) kick(state_, half_dt_, threads_, first, end, rounding_clock(step_ + 1));
  });
  ++step_;
  rebalance_ranks(seconds);
}

// The ranks' rows follow their measured speeds, as the thread bands do (kernel/schedule.hpp): a
// rank's core can be slower than another's for seconds at a time, and with fixed rows every step
// waits for the slowest rank in the halo exchange. Every kBalanceSteps steps the ranks share their
// smoothed times (one small collective), every rank moves the same edges, and the moved rows'
// state goes to its new owners. The split never changes a bit (the rows are the same rows).
// A test sets BRITTLE_TEST_SHUFFLE_RANK_ROWS to move edges at every step, whatever the times.
template <class S, class Acc> void Engine<S, Acc>::rebalance_ranks(double seconds) {
  constexpr int kBalanceSteps = 16;
  constexpr int kMaxRowsPerMove = 32;
  rank_seconds_ = rank_seconds_ == 0 ? seconds : 0.75 * rank_seconds_ + 0.25 * seconds;
  RowStarts next = rows_;
  if (shuffle_rank_rows_) {
    for (std::size_t b = 1; b + 1 < next.size(); ++b) {  // -6..6 rows, the same on every rank
      const int shift = int((step_ * 7 + std::int64_t(b) * 3) % 13) - 6;
      next[b] = std::clamp(next[b] + shift, next[b - 1] + 1, next[b + 1] - 1);
    }
  } else {
    if (++steps_since_balance_ < kBalanceSteps) return;
    steps_since_balance_ = 0;
    if (!move_edges_toward_faster(next, comm_->gather_all(rank_seconds_), kMaxRowsPerMove)) return;
  }
  if (next == rows_) return;
  // The rows a rank receives must lie in what it holds: it holds its old and new rows' windows
  // while they move, then the new one's.
  const int r = comm_->rank();
  hold_rows(std::min(rows_[r], next[r]), std::max(rows_[r + 1], next[r + 1]));
  comm_->move_rows(node_arrays(Arrays::Everything), grid_.shape.nx, rows_, next);
  rows_ = std::move(next);
  hold_rows(rows_[r], rows_[r + 1]);
  kernel_->set_rows(rows_[r], rows_[r + 1]);
  exchange_halo();  // the new halo rows too: the samples taken before the next step (the energy density) read them
  ++communication_.row_moves;
}

}  // namespace brittle
