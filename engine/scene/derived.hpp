#pragma once
// Quantities that follow from a scene (in double, for reports and checks; the engine
// recomputes the ones it integrates with in the run's own scalar type).
#include "scene/scene.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>

namespace brittle {

struct Derived {
  double dx = 0;                // m
  double dy = 0;                // m: dx, except on a vertex grid (conventions.node_placement)
  double delta = 0;             // horizon, m
  double plate_width = 0;       // ny dx (vertex grid: grid.width), m
  double volume = 0;            // interior node area dx dy (per unit thickness), m^2
  double micromodulus = 0;      // c, eq. 8 (or conventions.micromodulus)
  double critical_stretch = 0;  // s0, eq. 10 (or conventions.micromodulus)
  double body_force = 0;        // sigma / dx on the loaded rows, N/m^3
  double stable_time_step = 0;  // Silling-Askari bound for an interior node, s
  double wave_speed = 0;        // bar wave speed sqrt(E / rho) (bond-based 2D: nu = 1/3), m/s
  int stencil_size = 0;         // offsets in a complete family
  std::int64_t nodes = 0;
  std::int64_t bonds = 0;          // family entries, each bond counted at both ends (as LAMMPS)
  std::int64_t precrack_bonds = 0; // bonds the pre-crack removed (each counted once)
  std::int64_t steps = 0;          // time.end / dt
  std::int64_t memory_bytes = 0;   // estimate of the engine's resident state
};

Derived derive(const Scene& scene);

// Bytes of one number of the run's scalar type (sizeof, as the engine stores it).
int scalar_bytes(ScalarKind kind);

// Silling-Askari (2005) eq. for the bond-based model: dt < sqrt(2 rho / sum_p V_p c / |xi_p|).
double stable_time_step(const Scene& scene);

// Time (s) -> step index; the schema guarantees it is a whole number of steps.
std::int64_t step_of(double time, double time_step);
// A sampling interval (s) -> steps between samples: at least one step, never longer than asked.
std::int64_t steps_between(double interval, double time_step);

nlohmann::json derived_json(const Derived& d);

}  // namespace brittle
