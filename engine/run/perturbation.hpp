#pragma once
// Controlled perturbations (scene keys perturbation.*): a mirror-asymmetric change of known
// relative size epsilon to one input of an otherwise exactly symmetric computation, so that
// its growth can be watched. Only the upper half (rows j >= ny/2) is touched:
//   coordinates: x += epsilon dx p, y += epsilon dx p' on every upper-half node;
//   traction:    b_y += b_y epsilon p on the top row (b_y = sigma / dx);
//   velocity:    v_x = epsilon v_ref p, v_y = epsilon v_ref p' on every upper-half node at t = 0,
//                v_ref = sigma / sqrt(rho E), the particle velocity behind a plane stress wave
//                of amplitude sigma (sigma / (rho c), c = sqrt(E / rho)).
// One kind touches both halves:
//   random_grid: x += epsilon dx p, y += epsilon dx p' on every node, the lower half too: a
//                node and its mirror image move independently, so the grid itself is not
//                mirror-symmetric (Sec. 3.1's "non-uniform or random grid"). The bonds stay
//                those of the lattice (the same partners, their |xi| taken from the moved
//                nodes) and every node keeps its volume dx^2: a randomly distorted lattice, not a
//                new discretisation with its own neighbour search.
// The pattern p of entry k is a fixed integer hash of k (node index n, or column i on the top
// row; component c gives k = 2n + c), mapped to [-1, 1] and divided by its largest magnitude
// over the entries perturbed, so max |change| / scale = epsilon exactly (up to the rounding of
// the one addition). An integer hash rather than a closed form such as sin(sqrt(2) i + sqrt(3) j):
// it needs no libm (sin's last bit differs between libraries), it is the same on every
// machine, and it excites every wavelength of the grid instead of one plane wave. Nothing
// depends on thread order, so a perturbed run is as reproducible as any other.
//
// The pre-crack is not affected: it is decided on grid indices (precrack.hpp), never on the
// perturbed coordinates, and bond families are stencil offsets, also indices.
#include "core/node_field.hpp"
#include "discretization/grid.hpp"
#include "scene/scene.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace brittle {

// SplitMix64's output function (Steele, Lea and Flood, OOPSLA 2014; Java's SplittableRandom):
// a bijection of 64-bit integers whose outputs pass BigCrush for consecutive inputs. Its top
// 53 bits, as k 2^-52 - 1, give a value in [-1, 1) exactly representable in double.
inline double perturbation_hash(std::uint64_t k) {
  std::uint64_t z = k + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1p-52 - 1.0;
}

// The pattern over `keys`: hash values divided by their largest magnitude, so max |p| = 1.
inline std::vector<double> perturbation_pattern(const std::vector<std::uint64_t>& keys) {
  std::vector<double> p(keys.size());
  double largest = 0;
  for (size_t k = 0; k < keys.size(); ++k) {
    p[k] = perturbation_hash(keys[k]);
    largest = std::max(largest, std::abs(p[k]));
  }
  if (largest > 0)
    for (double& v : p) v /= largest;
  return p;
}

// The first row a kind moves: the upper half's (ny / 2), or every row for random_grid.
inline int first_perturbed_row(const GridShape& g, PerturbationKind kind) {
  return kind == PerturbationKind::RandomGrid ? 0 : g.ny / 2;
}

// Keys 2n and 2n + 1 (x and y components) of every node from row `first_row` up, in index order.
inline std::vector<std::uint64_t> component_keys(const GridShape& g, int first_row) {
  std::vector<std::uint64_t> keys;
  for (int j = first_row; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::uint64_t n = std::uint64_t(g.index(i, j));
      keys.push_back(2 * n);
      keys.push_back(2 * n + 1);
    }
  return keys;
}

// The velocity scale of perturbation.kind = velocity, m/s.
inline double perturbation_velocity_scale(const Scene& scene) {
  return scene.loading.traction / std::sqrt(scene.material.density * scene.material.youngs_modulus);
}

template <class S> void perturb_coordinates(const Scene& scene, Grid<S>& grid) {
  if (!scene.perturbation.moves_nodes()) return;
  const GridShape& g = grid.shape;
  const int first_row = first_perturbed_row(g, scene.perturbation.kind);
  const std::vector<double> p = perturbation_pattern(component_keys(g, first_row));
  size_t k = 0;
  for (int j = first_row; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i, k += 2) {
      const int n = g.index(i, j);
      grid.x[n] += S(scene.perturbation.epsilon * p[k]) * grid.dx;
      grid.y[n] += S(scene.perturbation.epsilon * p[k + 1]) * grid.dx;
    }
}

template <class S> void perturb_traction(const Scene& scene, const GridShape& g, std::vector<S>& body_force_y) {
  if (scene.perturbation.kind != PerturbationKind::Traction) return;
  std::vector<std::uint64_t> keys(g.nx);
  for (int i = 0; i < g.nx; ++i) keys[i] = std::uint64_t(i);
  const std::vector<double> p = perturbation_pattern(keys);
  for (int i = 0; i < g.nx; ++i) {
    S& b = body_force_y[g.index(i, g.ny - 1)];
    b += b * S(scene.perturbation.epsilon * p[i]);
  }
}

template <class S> void perturb_velocity(const Scene& scene, const GridShape& g, NodeField<S>& vx, NodeField<S>& vy) {
  if (scene.perturbation.kind != PerturbationKind::Velocity) return;
  const std::vector<double> p = perturbation_pattern(component_keys(g, g.ny / 2));
  const double size = scene.perturbation.epsilon * perturbation_velocity_scale(scene);
  size_t k = 0;
  for (int j = g.ny / 2; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i, k += 2) {
      const int n = g.index(i, j);
      if (!vx.holds(n)) continue;  // a split run's rank: another rank's node
      vx[n] = S(size * p[k]);
      vy[n] = S(size * p[k + 1]);
    }
}

}  // namespace brittle
