#pragma once
// Definitions of Engine<S, Acc>; included only by run/instantiate.cpp.
#include "core/errors.hpp"
#include "discretization/perturbation.hpp"
#include "kernel/reference_kernel.hpp"
#include "model/material.hpp"
#include "run/engine.hpp"

namespace brittle {

template <class S> LawConstants<S> law_constants(const Scene& scene, const S& dx) {
  LawConstants<S> law;
  const S delta = S(scene.grid.horizon_factor) * dx;
  const S youngs = S(scene.material.youngs_modulus);
  law.volume = dx * dx;
  law.c_volume = micromodulus<S>(youngs, delta) * law.volume;
  law.density = S(scene.material.density);
  law.s0 = critical_stretch<S>(S(scene.material.fracture_energy), youngs, delta);
  law.damage_dependent = {law.s0, S(scene.fracture.alpha), S(scene.fracture.beta), S(scene.fracture.gamma)};
  law.model = scene.fracture.model;
  law.break_before_force = scene.fracture.break_before_force;
  law.precrack_counts_as_damage = scene.precrack.counts_as_damage;
  return law;
}

template <class S, class Acc>
std::unique_ptr<ForceKernel<S>> make_kernel(const Scene& scene, const Grid<S>& grid, const LawConstants<S>& law,
                                            int threads);

template <class S, class Acc>
Engine<S, Acc>::Engine(const Scene& scene, int threads)
    : scene_(scene), grid_(make_grid<S>(scene.grid)), law_(law_constants<S>(scene, grid_.dx)), threads_(threads) {
  perturb_coordinates(scene_, grid_);  // before the kernel takes its bond vectors from the grid
  kernel_ = make_kernel<S, Acc>(scene_, grid_, law_, threads_);
  const std::int64_t n_nodes = grid_.shape.nodes();
  state_.resize(n_nodes);
  perturb_velocity(scene_, grid_.shape, state_.vx, state_.vy);
  body_force_y_.assign(n_nodes, S(0));
  const S traction_force = S(scene.loading.traction) / grid_.dx;  // b = sigma / dx on one row
  for (int i = 0; i < grid_.shape.nx; ++i) {
    body_force_y_[grid_.shape.index(i, grid_.shape.ny - 1)] = traction_force;
    body_force_y_[grid_.shape.index(i, 0)] = -traction_force;
  }
  perturb_traction(scene_, grid_.shape, body_force_y_);
  dt_ = S(scene.numerics.time_step);
  half_dt_ = dt_ / S(2);
  evaluate_accelerations();  // a(0) = F(u = 0) / rho = b / rho
}

template <class S, class Acc> void Engine<S, Acc>::evaluate_accelerations() {
  kernel_->accelerations(state_.ux.data(), state_.uy.data(), body_force_y_.data(), state_.ax.data(), state_.ay.data());
}

template <class S, class Acc> void Engine<S, Acc>::restore(State<S> state, std::int64_t step) {
  if (state.nodes() != state_.nodes()) throw std::invalid_argument("state has the wrong number of nodes");
  state_ = std::move(state);
  step_ = step;
}

template <class S, class Acc> void Engine<S, Acc>::step() {
  kick_drift(state_, half_dt_, dt_, threads_);
  evaluate_accelerations();
  kick(state_, half_dt_, threads_);
  ++step_;
}

}  // namespace brittle
