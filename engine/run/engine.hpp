#pragma once
// One simulation: grid, law, bond loop and state, advanced one Velocity-Verlet step at a time.
// A template over the scalar type and the force-sum accumulator, instantiated for every
// combination in run/instantiate.cpp and nowhere else.
#include "discretization/family.hpp"
#include "discretization/grid.hpp"
#include "integrator/position_verlet.hpp"
#include "integrator/velocity_verlet.hpp"
#include "kernel/force_kernel.hpp"
#include "observers/mirror_probe.hpp"
#include "parallel/communicator.hpp"
#include "run/static_preload.hpp"
#include "scene/scene.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace brittle {

template <class S> LawConstants<S> law_constants(const Scene& scene, const Grid<S>& grid);

// What the kernels read of the scene (KernelSetup), with the run's thread count (0: OpenMP's default).
inline KernelSetup kernel_setup(const Scene& scene, int threads = 0) {
  KernelSetup k;
  k.horizon_factor = scene.grid.horizon_factor;
  k.precrack = scene.precrack.enabled;
  k.order = scene.numerics.order;
  k.threads = threads;
  return k;
}

template <class S, class Acc> class Engine {
 public:
  // `threads`: the thread team of every parallel loop of the engine (0: OpenMP's default).
  // `processes`: a run split over more than one (run/distributed_engine.hpp): from the start
  // this process evaluates and integrates only its rows, exchanging the halo rows the stencil
  // reaches every step, and holds only those rows and their halo (rank 0: the plate, for the
  // files). synchronize() gives rank 0 the whole plate (before it saves it or takes a
  // snapshot): what the samples read (u, v, the bond state, the complementary work), or
  // everything (a as well: for a checkpoint and the outputs). Throws InputError for a kernel
  // that cannot be split, or more ranks than rows.
  explicit Engine(const Scene& scene, int threads = 0, Communicator* processes = nullptr);

  void step();  // advance by dt
  std::int64_t steps_done() const { return step_; }
  S time_step() const { return dt_; }

  const Scene& scene() const { return scene_; }
  const Grid<S>& grid() const { return grid_; }
  const State<S>& state() const { return state_; }
  State<S>& mutable_state() { return state_; }  // for tests that perturb the state
  const NodeField<S>& body_force() const { return body_force_y_; }
  // C, the integral of u . db V since the start (observers/energies.hpp): 0 for a sudden load; for
  // a preloaded run, the quasi-static preload's share (so that its work is the energy it stored)
  // plus the pulse's, kept node by node as the load rises (what a checkpoint keeps) and summed by
  // rows with the other energies.
  const Wide<S>& initial_complementary_work() const { return initial_complementary_work_; }  // the preload's share
  const NodeField<Wide<S>>& complementary_work_per_node() const { return complementary_work_per_node_; }
  const LawConstants<S>& law() const { return law_; }
  ForceKernel<S>& kernel() { return *kernel_; }
  const ForceKernel<S>& kernel() const { return *kernel_; }
  std::int64_t bond_entries() const { return kernel_->bond_entries(); }
  int threads() const { return threads_; }
  // loading.mode = preloaded: the static solve the run started from (nullptr for sudden).
  const PreloadSummary* preload() const { return preloaded_ ? &preload_ : nullptr; }

  // Recomputes a = F(u) / rho for the current u (tests use it after setting u by hand).
  void evaluate_accelerations() { evaluate_accelerations(step_); }
  // a(index) = F(u) / rho: the index keys the stochastic rounding's draws (core/stochastic_rounding.hpp).
  void evaluate_accelerations(std::int64_t index);
  RoundingClock rounding_clock(std::int64_t index) const { return {scene_.numerics.rounding_seed, index}; }

  // Continue from a checkpoint: the state (u, v and the accelerations a(u) of that step), the
  // step count and the complementary work, each the plate's (a split run's rank keeps its
  // rows and their halo); the bond state goes to kernel().restore_bond_state.
  void restore(State<S> state, std::int64_t step, NodeField<Wide<S>> complementary_work);

  enum class Gather { Samples, Everything };
  void synchronize(Gather what);
  // The energy density W_i at the current u (ForceKernel::energy_density); on a split run every
  // rank computes its own rows, and rank 0 receives the others' if `on_root` (for a snapshot).
  void energy_density(std::vector<Wide<S>>& out, bool on_root) const;
  Communicator* communicator() const { return comm_; }
  // The rows this process evaluates, [first, end): all of them unless the run is split.
  struct RowRange {
    int first, end;
  };
  RowRange own_rows() const;
  // What the checks and samples of a split run exchange instead of the plate (nothing on one
  // process). Before a mirror sample: u and `field` of the mirror images of this rank's rows
  // below the crack line (the mirror measures count each pair from below), from their owners
  // (Communicator::exchange_mirror_rows). Per-row results (one element per grid
  // row, this rank's rows filled: core/parallel.hpp's row_shares): rank 0 receives the other
  // ranks' rows, a few bytes each, and combines them in row order, so their bits do not depend
  // on the split. Sparse results: rank 0 receives every rank's bytes, in rank order.
  // Returns where the images' u is (the state itself on one process); `field`'s images arrive
  // in `field`, sized for the plate.
  MirrorImages<S> exchange_mirror_rows(std::vector<S>& field);
  template <class Share> void row_shares_to_root(std::vector<Share>& shares) const {
    // Shares travel as bytes, as every per-node array does: the ranks run the same binary.
    if (comm_) time_samples([&] { comm_->gather_rows({{shares.data(), sizeof(Share)}}, 1, rows_); });
  }
  std::string bytes_to_root(const std::string& bytes) const;
  // Bonds broken so far, each counted once. On a split run, every rank's own rows (a collective:
  // every rank calls it).
  std::int64_t broken_bonds() const;
  // This rank's wall time in the halo exchanges and in the gathers to rank 0 (this session),
  // and how often the ranks' rows moved toward the faster ranks (rebalance_ranks).
  struct Communication {
    double halo_seconds = 0, gather_seconds = 0;
    double sample_seconds = 0;  // the checks' and samples' exchanges (above), without the gathers
    std::int64_t row_moves = 0;
    std::int64_t plate_gathers = 0;  // synchronize(): rank 0 received the plate (snapshots, checkpoints, the end)
    std::int64_t largest_state_nodes = 0;  // the most nodes the state's arrays held (rows moving between ranks included)
  };
  const RowStarts& rank_rows() const { return rows_; }
  const Communication& communication() const { return communication_; }

 private:
  Scene scene_;
  Grid<S> grid_;
  LawConstants<S> law_;
  std::unique_ptr<ForceKernel<S>> kernel_;
  State<S> state_;
  NodeField<S> body_force_y_;    // +sigma/dx on the top row, -sigma/dx on the bottom row
  S applied_traction_{0};        // the sigma body_force_y_ was built from
  Wide<S> initial_complementary_work_{0};             // the preload's b . u V - elastic
  NodeField<Wide<S>> complementary_work_per_node_;  // the pulse's; empty for a sudden load
  int threads_ = 0;
  S dt_{0}, half_dt_{0};
  std::int64_t step_ = 0;
  bool preloaded_ = false;
  PreloadSummary preload_;
  Communicator* comm_ = nullptr;  // distribute(): the processes and each one's rows
  RowStarts rows_;
  NodeField<S> mirror_ux_, mirror_uy_;  // exchange_mirror_rows: the images of this rank's rows below the crack line
  mutable Communication communication_;
  double rank_seconds_ = 0;  // this rank's smoothed time of a step without the halo exchange
  int steps_since_balance_ = 0;
  bool shuffle_rank_rows_ = false;  // BRITTLE_TEST_SHUFFLE_RANK_ROWS (distribute)
  void distribute(Communicator& comm);  // the ranks' rows (the constructor's `processes`)
  void split_kernel();                  // this rank holds and evaluates its own rows from now on
  void distributed_step();
  template <class F> void time_samples(F&& exchange) const {
    const auto start = std::chrono::steady_clock::now();
    exchange();
    communication_.sample_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  void rebalance_ranks(double seconds);
  void exchange_halo();  // this rank's halo rows from their owners (u; s_crit if damage-dependent)
  // The nodes a rank holds for rows [first, end) of its own (rank 0: the plate; another rank:
  // those rows and the halo rows its evaluations read), and holding them from now on, for every
  // per-node array of the engine.
  struct NodeRange {
    std::int64_t first, end;
  };
  NodeRange held_nodes(RowRange rows) const;
  void hold_rows(int first, int end);
  enum class Arrays { Halo, Samples, Everything };
  std::vector<NodeArray> node_arrays(Arrays which);  // where they are now (restore moves them)

  // The body force of traction sigma (discretization/edge_traction.hpp), with the scene's
  // traction perturbation, if any, on top.
  void set_body_force(const S& traction);
  // loading.mode = preloaded: the traction at `step` (the preload, rising linearly to
  // loading.traction over loading.rise_time), and the body force of that traction.
  S preloaded_traction(std::int64_t step) const;
  void set_preloaded_body_force(std::int64_t step);
  // The load of step + 1 and its complementary work on nodes [first, end), given u_y before the drift.
  void advance_load(const NodeField<S>& uy_before, std::int64_t first, std::int64_t end);
};

}  // namespace brittle
