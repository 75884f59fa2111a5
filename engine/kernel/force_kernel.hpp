#pragma once
// What the integrator needs from a bond loop. Two implementations give the same bits: the
// reference gather kernel (reference_kernel.hpp) and the fast stencil kernel (fast_kernel.hpp).
#include "core/scalar.hpp"
#include "model/law_constants.hpp"
#include "discretization/stencil.hpp"  // FamilyOrder

#include <cstdint>
#include <vector>

namespace brittle {

// What a kernel reads of the scene besides the grid and the law: a small value, so that the
// kernels do not depend on the scene's layout.
struct KernelSetup {
  double horizon_factor = 4.01;  // delta / dx: the stencil
  bool precrack = false;         // bonds crossing the pre-crack (discretization/precrack.hpp) are missing
  FamilyOrder order = FamilyOrder::Search;
  int threads = 0;               // the kernel's thread team: 0 is OpenMP's default (all cores unless set)
};

template <class S> class ForceKernel {
 public:
  virtual ~ForceKernel() = default;
  // a_i = (sum_j f_ij V + b_i) / rho at displacement u, summed by each node in its family
  // order. With fracture, bonds whose stretch exceeds s_crit are broken here.
  virtual void accelerations(const S* ux, const S* uy, const S* by, S* ax, S* ay) = 0;
  // D_i = 1 - intact / bonds at t = 0 (pre-crack bonds in the denominator if so asked).
  virtual void damage(std::vector<S>& out) const = 0;
  // D_i = 1 - intact / bonds at t = 0, never counting the pre-crack's bonds: the damage the run
  // itself has done, which the crack tracker reads (with precrack.counts_as_damage the two rows
  // along the pre-crack start at D = 20/48 of damage(), which the tracker would count as crack at
  // its default outputs.crack.damage_threshold, observers/crack_tracker.hpp). The same bits
  // as damage() unless precrack.counts_as_damage.
  virtual void damage_excluding_precrack(std::vector<S>& out) const = 0;
  // damage() (or damage_excluding_precrack()) of the nodes [begin, end) only, into `out` sized
  // for every node, the others left as they are: a split run's own rows.
  virtual void damage_of_nodes(std::vector<S>& out, std::int64_t begin, std::int64_t end, bool excluding_precrack) const = 0;
  // Family entries at t = 0 (each bond counted at both ends, like LAMMPS's partner entries).
  virtual std::int64_t bond_entries() const = 0;
  // Bonds broken so far, each counted once.
  virtual std::int64_t broken_bonds() const = 0;
  // Strain energy density W_i = 1/2 sum_j (c s^2 |xi| / 2) V over intact bonds (eq. 7).
  virtual void energy_density(const S* ux, const S* uy, std::vector<Wide<S>>& out) const = 0;
  // Energy the broken bonds held when they broke, summed in node order.
  virtual Wide<S> broken_bond_energy() const = 0;
  // Of the nodes [begin, end): the energy their broken bonds held (each end's share, summed in
  // node order) and their broken bond ends (a bond between two of them counts twice).
  virtual Wide<S> broken_bond_energy_of_nodes(std::int64_t begin, std::int64_t end) const = 0;
  virtual std::int64_t broken_bond_ends_of_nodes(std::int64_t begin, std::int64_t end) const = 0;
  // Canonical bond state: per node (in index order), one bit per search-order stencil slot,
  // set if the bond exists and is intact; the same bytes for every kernel and family order.
  virtual void append_bond_state(std::vector<std::uint8_t>& bytes) const = 0;

  // For checkpoints: this end's share of the energy of each node's broken bonds, and the
  // restore of a saved state (canonical bits as written by append_bond_state). Throws
  // std::invalid_argument if the bits name a bond the grid does not have.
  virtual std::vector<S> broken_energy_per_node() const = 0;
  virtual void restore_bond_state(const std::vector<std::uint8_t>& bits, const std::vector<S>& broken_energy) = 0;

  // For runs split over processes (run/engine.hpp): evaluate only rows [first, end), which
  // changes no bit (a bond with an end outside the rows is evaluated at both ends, as across
  // thread bands), and the per-node arrays of the bond state as (pointer, bytes per node):
  // all of them, or only those the partners' evaluations read (`partners_read`: the
  // damage-dependent s_crit). Kernels that cannot be split return false.
  virtual bool set_rows(int /*first*/, int /*end*/) { return false; }
  struct NodeBytes {
    void* data;
    std::size_t bytes;
  };
  virtual std::vector<NodeBytes> bond_arrays(bool /*partners_read*/) { return {}; }

  // The arrays of u, b and a that accelerations() and energy_density() are handed hold the nodes
  // from `node` on (a split run's rank holds its rows and their halo: core/node_field.hpp), so
  // node n is element n - node; 0 (the default) for arrays of the whole plate. Their other
  // arrays (damage, energy density, the bond state) are the plate's.
  void set_state_first_node(std::int64_t node) { state_first_node_ = node; }
  std::int64_t state_first_node() const { return state_first_node_; }

  // The seed and time index of the next evaluation's stochastic rounding
  // (core/stochastic_rounding.hpp); kernels of round-to-nearest scalars ignore it.
  virtual void set_rounding_clock(const RoundingClock& /*clock*/) {}

 private:
  std::int64_t state_first_node_ = 0;
};

}  // namespace brittle
