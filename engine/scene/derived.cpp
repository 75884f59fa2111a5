#include "scene/derived.hpp"

#include "discretization/precrack.hpp"
#include "discretization/stencil.hpp"
#include "discretization/vertex_grid.hpp"
#include "model/conventions.hpp"
#include "model/material.hpp"

#include <algorithm>
#include <cmath>

namespace brittle {

int scalar_bytes(ScalarKind kind) {
  return visit_scalar(kind, [](auto type) { return int(sizeof(typename decltype(type)::type)); });
}

double stable_time_step(const Scene& scene) {
  const GridShape shape = grid_shape(scene.grid);
  const double dx = shape.dx, dy = shape.row_spacing();
  const double delta = scene.grid.horizon_factor * std::max(dx, dy);
  const double c = micromodulus_of<double>(scene.conventions.micromodulus, scene.material.youngs_modulus, delta);
  // Linearised PMB bond stiffness c / |xi| per unit volume of the partner, summed over a
  // complete (interior) family: the stiffest node of the grid sets the bound.
  // Nodes moved by a perturbation (each coordinate by at most epsilon dx) bring a bond's ends
  // closer by at most 2 sqrt(2) epsilon dx: the bound takes every bond that much shorter, so it
  // holds for the stiffest node of the moved grid too. Without a perturbation the shift is 0.
  const double shift = scene.perturbation.moves_nodes() ? 2 * std::sqrt(2.0) * scene.perturbation.epsilon : 0.0;
  double stiffness = 0;
  if (!scene.grid.vertex) {
    for (const auto& o : search_order_stencil(scene.grid.horizon_factor))
      stiffness += dx * dx * c / (dx * (std::sqrt(double(o.di * o.di + o.dj * o.dj)) - shift));
  } else {
    for (const auto& o : vertex_stencil(scene.grid.horizon_factor, dx, dy))
      stiffness += dx * dy * c / (std::hypot(o.di * dx, o.dj * dy) - shift * dx);
  }
  return std::sqrt(2.0 * scene.material.density / stiffness);
}

std::int64_t step_of(double time, double time_step) { return std::llround(time / time_step); }

std::int64_t steps_between(double interval, double time_step) {
  return std::max<std::int64_t>(1, std::int64_t(std::floor(interval / time_step * (1 + 1e-9))));
}

Derived derive(const Scene& scene) {
  Derived d;
  const int nx = scene.grid.nx, ny = scene.grid.ny;
  const GridShape shape = grid_shape(scene.grid);
  d.dx = shape.dx;
  d.dy = shape.row_spacing();
  d.delta = scene.grid.horizon_factor * std::max(d.dx, d.dy);
  d.plate_width = scene.grid.vertex ? scene.grid.width : ny * d.dx;
  d.volume = d.dx * d.dy;
  const MicromodulusForm form = scene.conventions.micromodulus;
  d.micromodulus = micromodulus_of<double>(form, scene.material.youngs_modulus, d.delta);
  d.critical_stretch = critical_stretch_of<double>(form, scene.material.fracture_energy, scene.material.youngs_modulus, d.delta);
  // Force sigma dx per loaded node over its volume: dx^2, or dx dy / 2 on a vertex grid's edge.
  d.body_force = scene.grid.vertex ? 2 * scene.loading.traction / d.dy : scene.loading.traction / d.dx;
  d.stable_time_step = stable_time_step(scene);
  d.wave_speed = std::sqrt(scene.material.youngs_modulus / scene.material.density);
  const auto stencil = scene.grid.vertex ? vertex_stencil(scene.grid.horizon_factor, d.dx, d.dy)
                                         : search_order_stencil(scene.grid.horizon_factor);
  d.stencil_size = int(stencil.size());
  d.nodes = std::int64_t(nx) * ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (const auto& o : stencil) {
        const int i2 = i + o.di, j2 = j + o.dj;
        if (i2 < 0 || i2 >= nx || j2 < 0 || j2 >= ny) continue;
        if (scene.precrack.enabled && bond_crosses_precrack(nx, ny, i, j, i2, j2)) {
          ++d.precrack_bonds;
          continue;
        }
        ++d.bonds;
      }
  d.precrack_bonds /= 2;  // seen from both ends
  d.steps = step_of(scene.time.end, scene.numerics.time_step);
  const std::int64_t s = scalar_bytes(scene.numerics.scalar);
  // Per node: u, v, a (2 each), coordinates, body force, damage. The reference kernel keeps per
  // family entry a partner index, xi, |xi| and a state byte; the fast kernel per node and end
  // one 32-bit word of bond bits per 32 forward slots (and a copy of the initial ones), two
  // counters, the broken-bond energy and s_crit, plus per thread (assume 2) ring buffers of
  // about 2 rows per forward slot, two components, of a padded row.
  const std::int64_t node_state = d.nodes * (10 * s + 16);
  if (scene.numerics.kernel == KernelKind::Reference) {
    d.memory_bytes = node_state + d.bonds * (4 + 3 * s + 1);
  } else {
    const std::int64_t forward_slots = d.stencil_size / 2, words = (forward_slots + 31) / 32;
    const std::int64_t ring = forward_slots * 2 * 2 * (nx + 32) * s;
    d.memory_bytes = node_state + d.nodes * (16 * words + 8 + 2 * s) + 2 * ring;
  }
  return d;
}

nlohmann::json derived_json(const Derived& d) {
  nlohmann::json out = {{"dx", d.dx},
          {"delta", d.delta},
          {"plate_width", d.plate_width},
          {"node_volume", d.volume},
          {"micromodulus", d.micromodulus},
          {"critical_stretch", d.critical_stretch},
          {"body_force", d.body_force},
          {"stable_time_step", d.stable_time_step},
          {"wave_speed", d.wave_speed},
          {"stencil_size", d.stencil_size},
          {"nodes", d.nodes},
          {"bonds", d.bonds},
          {"precrack_bonds", d.precrack_bonds},
          {"steps", d.steps},
          {"memory_bytes_estimate", d.memory_bytes}};
  if (d.dy != d.dx) out["dy"] = d.dy;  // vertex grids only (conventions.node_placement = vertex), so other summaries keep their keys
  return out;
}

}  // namespace brittle
