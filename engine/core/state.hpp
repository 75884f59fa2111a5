#pragma once
// The state of a run: displacement, velocity and acceleration of every node, in the run's
// scalar type. The integrator advances it; observers read it; checkpoints save and restore it.
#include <cstdint>
#include <vector>

namespace brittle {

template <class S> struct State {
  std::vector<S> ux, uy, vx, vy, ax, ay;
  void resize(std::int64_t nodes) {
    for (auto* f : {&ux, &uy, &vx, &vy, &ax, &ay}) f->assign(nodes, S(0));
  }
  std::int64_t nodes() const { return std::int64_t(ux.size()); }
};

}  // namespace brittle
