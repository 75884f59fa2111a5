#include "scene/rank_memory.hpp"

#include <algorithm>

namespace brittle {

namespace {

// Measured on 803 x 322, 1603 x 642 and 6403 x 2562 (bench/notes.md, "Memory per rank"): the
// resident memory that does not grow with the plate (libraries, MPI's buffers), and rank 0's
// memory beyond a rank that does not write, over NAME.h5's size (2.4 at 1603 x 642, 2.7 at
// 6403 x 2562: the file image grows by doubling, and its datasets are copied as they are written).
constexpr std::int64_t kFixedRoot = 43LL << 20, kFixedOther = 25LL << 20;
constexpr double kFileImageFactor = 2.5;

// A field's components at a node: damage 1 (and the crack tracker's copy when the pre-cut bonds
// count as damage), displacement and velocity 2, energy density 1.
int components(Field f, const Scene& s) {
  switch (f) {
    case Field::Damage: return s.precrack.counts_as_damage ? 2 : 1;
    case Field::Displacement:
    case Field::Velocity: return 2;
    case Field::EnergyDensity: return 1;
  }
  return 0;
}

}  // namespace

RankMemory rank_memory(const Scene& scene, const Derived& d, int ranks) {
  const std::int64_t s = scalar_bytes(scene.numerics.scalar), nodes = d.nodes;
  const bool wide = s > 8;  // long double and binary128 fields get a double copy for viewers
  // run/write_outputs.hpp: x and y in double, x and y in S, and the points (x, y, 0) in double;
  // then at every snapshot each field in S, its double copy if S is wide, and a vector's (x, y, 0)
  // for viewers, in S or double, whichever is narrower.
  const std::int64_t grid = nodes * (2 * 8 + 2 * s + 3 * 8), viewer = std::min<std::int64_t>(s, 8);
  std::int64_t in_file = 0, held = 0;  // a snapshot's bytes
  for (const Field f : scene.outputs.fields) {
    const std::int64_t c = components(f, scene);
    const bool vector = f == Field::Displacement || f == Field::Velocity;
    held += nodes * c * s;
    in_file += nodes * c * s + (wide ? nodes * c * 8 : 0) + (vector ? nodes * 3 * viewer : 0);
  }
  const auto snapshots = std::int64_t(scene.outputs.snapshots.size());
  RankMemory m;
  m.output_file = grid + snapshots * in_file;
  m.snapshots = snapshots * held;
  m.root = kFixedRoot + d.memory_bytes + m.snapshots + std::int64_t(kFileImageFactor * double(m.output_file));
  m.other = ranks > 1 ? kFixedOther + d.memory_bytes : 0;
  return m;
}

}  // namespace brittle
