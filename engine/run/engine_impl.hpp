#pragma once
// Definitions of Engine<S, Acc>; included only by run/instantiate.cpp.
#include "core/errors.hpp"
#include "discretization/edge_traction.hpp"
#include "discretization/stored_coordinates.hpp"
#include "run/perturbation.hpp"
#include "kernel/reference_kernel.hpp"
#include "model/conventions.hpp"
#include "model/material.hpp"
#include "observers/energies.hpp"
#include "run/engine.hpp"
#include "run/distributed_engine.hpp"

#include <algorithm>

namespace brittle {

template <class S> LawConstants<S> law_constants(const Scene& scene, const Grid<S>& grid) {
  LawConstants<S> law;
  const S dx = grid.dx, dy = grid.dy;  // the grid's spacings (dy = dx but on a vertex grid)
  // numerics.single_precision_constants: a constant listed is rounded to float where it is made.
  const SingleConstants& single = scene.numerics.single_constants;
  auto made = [](bool in_float, const S& x) { return in_float ? stored_as_float(x) : x; };
  const S delta = made(single.delta, S(scene.grid.horizon_factor) * (dx < dy ? dy : dx));
  const S youngs = S(scene.material.youngs_modulus);
  const MicromodulusForm form = scene.conventions.micromodulus;
  law.volume = dx * dy;
  law.c_volume = made(single.micromodulus, micromodulus_of<S>(form, youngs, delta)) * law.volume;
  law.density = S(scene.material.density);
  law.s0 = made(single.critical_stretch, critical_stretch_of<S>(form, S(scene.material.fracture_energy), youngs, delta));
  law.damage_dependent = {law.s0, S(scene.fracture.alpha), S(scene.fracture.beta), S(scene.fracture.gamma)};
  // The choices the loops read, whole (model/law_constants.hpp).
  law.fracture = scene.fracture;
  law.numerics = scene.numerics;
  law.precrack = scene.precrack;
  return law;
}

template <class S, class Acc>
std::unique_ptr<ForceKernel<S>> make_kernel(const Scene& scene, const Grid<S>& grid, const LawConstants<S>& law,
                                            int threads);

template <class S, class Acc>
Engine<S, Acc>::Engine(const Scene& scene, int threads, Communicator* processes)
    : scene_(scene), grid_(make_grid<S>(scene.grid)), law_(law_constants<S>(scene, grid_)), threads_(threads) {
  perturb_coordinates(scene_, grid_);  // before the kernel takes its bond vectors from the grid
  store_coordinates(grid_, scene.grid.coordinate_decimals,
                    scene.numerics.single_precision_part == SinglePrecisionPart::Coordinates);
  kernel_ = make_kernel<S, Acc>(scene_, grid_, law_, threads_);
  const std::int64_t n_nodes = grid_.shape.nodes();
  if (processes) distribute(*processes);  // the rows, before any per-node array is allocated
  // A split run's rank allocates only the rows it holds; but the static preload and C's start
  // are computed over the plate, whose rows it drops at the end of this constructor.
  const bool plate_first = !comm_ || scene.loading.mode == LoadingMode::Preloaded;
  const NodeRange held = plate_first ? NodeRange{0, n_nodes} : held_nodes(own_rows());
  state_.resize(held.first, held.end);
  kernel_->set_state_first_node(held.first);
  perturb_velocity(scene_, grid_.shape, state_.vx, state_.vy);
  set_body_force(S(scene.loading.traction));
  dt_ = S(scene.numerics.time_step);
  if (scene.numerics.single_constants.time_step) dt_ = stored_as_float(dt_);
  half_dt_ = dt_ / S(2);
  if (scene.loading.mode == LoadingMode::Preloaded) {
    // At rest in the static equilibrium under the preload (sudden runs never come here).
    PreloadedStart<S> start = static_preload<S>(scene, grid_, law_, preload_solver_settings());
    preloaded_ = true;
    preload_ = start.summary;
    if (preload_.preload > scene.loading.traction)
      throw InputError("loading.traction", "must be at least the preload, loading.preload_fraction * sigma_crit = " +
                                               std::to_string(preload_.preload) + " Pa for this grid; got " +
                                               std::to_string(scene.loading.traction) + " Pa");
    state_.ux = std::move(start.ux);
    state_.uy = std::move(start.uy);
    set_preloaded_body_force(0);
    // The preload was applied quasi-statically to a conservative body, so its work is the energy
    // it stored: C = b . u V - elastic, and the balance starts at zero.
    std::vector<Wide<S>> density;
    const EnergyShare<S> sums = sum_in_row_order(plate_energy_shares(grid_.shape, state_, body_force_y_, law_, *kernel_, density));
    initial_complementary_work_ = sums.load_work - sums.elastic;
    complementary_work_per_node_.assign(n_nodes, Wide<S>(0));
  }
  if (comm_) split_kernel();  // after the preload's energies, which are the plate's
  // a(0) = F(u(0)) / rho (sudden: u = 0, so b / rho); a split run's rank its own rows (the halo's
  // u is every rank's u(0)).
  evaluate_accelerations();
}

template <class S, class Acc> void Engine<S, Acc>::set_body_force(const S& traction) {
  const S sigma = scene_.numerics.single_constants.traction ? stored_as_float(traction) : traction;
  std::vector<S> plate = edge_traction_body_force(grid_.shape, sigma, loaded_row_thickness(grid_));
  perturb_traction(scene_, grid_.shape, plate);
  body_force_y_ = std::move(plate);
  body_force_y_.rewindow(state_.first_node(), state_.end_node());  // a split run's window (distribute)
  applied_traction_ = traction;
}

template <class S, class Acc> S Engine<S, Acc>::preloaded_traction(std::int64_t step) const {
  const Scene::Loading& load = scene_.loading;
  const double t = double(step) * scene_.numerics.time_step;
  const double rise = load.rise_time > 0 ? std::min(1.0, t / load.rise_time) : 1.0;
  return S(preload_.preload) + S(load.traction - preload_.preload) * S(rise);
}

template <class S, class Acc> void Engine<S, Acc>::set_preloaded_body_force(std::int64_t step) {
  const S traction = preloaded_traction(step);
  if (traction != applied_traction_) set_body_force(traction);  // unchanged once the pulse has risen
}

template <class S, class Acc> void Engine<S, Acc>::evaluate_accelerations(std::int64_t index) {
  kernel_->set_rounding_clock(rounding_clock(index));
  kernel_->accelerations(state_.ux.data(), state_.uy.data(), body_force_y_.data(), state_.ax.data(), state_.ay.data());
}

template <class S, class Acc>
void Engine<S, Acc>::restore(State<S> state, std::int64_t step, NodeField<Wide<S>> complementary_work) {
  const std::int64_t nodes = grid_.shape.nodes();
  if (state.nodes() != nodes) throw std::invalid_argument("state has the wrong number of nodes");
  if (complementary_work.size() != (preloaded_ ? nodes : 0))
    throw std::invalid_argument("complementary work has the wrong number of nodes");
  state_ = std::move(state);
  step_ = step;
  complementary_work_per_node_ = std::move(complementary_work);
  if (comm_) hold_rows(own_rows().first, own_rows().end);
  kernel_->set_state_first_node(state_.first_node());
  if (preloaded_) set_preloaded_body_force(step_);
}

template <class S, class Acc> void Engine<S, Acc>::step() {
  if (comm_) return distributed_step();
  const std::int64_t nodes = grid_.shape.nodes();
  const bool load_changes = preloaded_ && preloaded_traction(step_ + 1) != applied_traction_;
  const NodeField<S> uy_before = load_changes ? state_.uy : NodeField<S>();
  const bool velocity_verlet = scene_.numerics.integrator == Integrator::VelocityVerlet;
  if (velocity_verlet) kick_drift(state_, half_dt_, dt_, threads_, 0, -1, rounding_clock(step_));
  else position_verlet_kick_drift(state_, step_, dt_, threads_, 0, -1, rounding_clock(step_));
  if (scene_.numerics.single_precision_part == SinglePrecisionPart::Displacements) store_displacements_as_float(state_);
  if (load_changes) advance_load(uy_before, 0, nodes);
  evaluate_accelerations(step_ + 1);
  if (velocity_verlet) kick(state_, half_dt_, threads_, 0, -1, rounding_clock(step_ + 1));
  ++step_;
}

// While the pulse rises, node n's share of C grows by the trapezoid 1/2 (u_n + u_n+1) (b_n+1 - b_n) V:
// with the kicks' 1/2 (b_n + b_n+1) (u_n+1 - u_n), b . u V - C stays the discrete work. Kept per
// node, so that each rank adds its own rows' shares and the total is summed in node order.
template <class S, class Acc>
void Engine<S, Acc>::advance_load(const NodeField<S>& uy_before, std::int64_t first, std::int64_t end) {
  const NodeField<S> by_before = body_force_y_;
  set_preloaded_body_force(step_ + 1);
  using W = Wide<S>;
  for (std::int64_t n = first; n < end; ++n)
    if (body_force_y_[n] != by_before[n])
      complementary_work_per_node_[n] +=
          W(0.5) * (W(uy_before[n]) + W(state_.uy[n])) * (W(body_force_y_[n]) - W(by_before[n])) * W(law_.volume);
}

}  // namespace brittle
