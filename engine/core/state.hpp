#pragma once
// The state of a run: displacement, velocity and acceleration of every node, in the run's
// scalar type. The integrator advances it; observers read it; checkpoints save and restore it.
// Each array holds the same window of nodes (core/node_field.hpp): the plate, or on a rank of
// a split run its own rows and their halo.
#include "core/node_field.hpp"

#include <cstdint>

namespace brittle {

template <class S> struct State {
  NodeField<S> ux, uy, vx, vy, ax, ay;
  void resize(std::int64_t nodes) { resize(0, nodes); }  // the plate, at rest
  void resize(std::int64_t first, std::int64_t end) {    // nodes [first, end), at rest
    for (auto* f : {&ux, &uy, &vx, &vy, &ax, &ay}) f->assign(first, end, S(0));
  }
  std::int64_t nodes() const { return ux.size(); }  // held: the window's
  std::int64_t first_node() const { return ux.first_node(); }
  std::int64_t end_node() const { return ux.end_node(); }
  // Every array holds nodes [first, end) from now on (NodeField::rewindow).
  void rewindow(std::int64_t first, std::int64_t end) {
    for (auto* f : {&ux, &uy, &vx, &vy, &ax, &ay}) f->rewindow(first, end);
  }
};

}  // namespace brittle
