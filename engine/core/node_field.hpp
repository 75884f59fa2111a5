#pragma once
// A per-node array that holds a window of the plate's nodes, [first_node(), end_node()), and is indexed by
// the node's index in the plate. One process holds the whole plate (first_node() = 0); a rank of a
// split run holds its own rows and the halo rows its evaluations read (run/engine.hpp), so that
// its memory follows its rows rather than the plate.
//
// There is no conversion to std::vector: code that indexes the values by window position says
// so (values()), and code that indexes by node cannot be handed a window by mistake.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace brittle {

template <class T> class NodeField {
 public:
  using value_type = T;
  NodeField() = default;
  explicit NodeField(std::vector<T> plate) : values_(std::move(plate)) {}  // the whole plate

  T& operator[](std::int64_t node) { return values_[std::size_t(node - first_)]; }
  const T& operator[](std::int64_t node) const { return values_[std::size_t(node - first_)]; }

  std::int64_t first_node() const { return first_; }  // the node values()[0] holds
  std::int64_t end_node() const { return first_ + std::int64_t(values_.size()); }
  std::int64_t size() const { return std::int64_t(values_.size()); }
  bool empty() const { return values_.empty(); }
  T* data() { return values_.data(); }  // node first_node()
  const T* data() const { return values_.data(); }
  auto begin() const { return values_.begin(); }  // the window's values, in node order
  auto end() const { return values_.end(); }
  auto begin() { return values_.begin(); }
  auto end() { return values_.end(); }
  const std::vector<T>& values() const { return values_; }

  bool holds(std::int64_t node) const { return node >= first_ && node < end_node(); }

  // The whole plate of `nodes` nodes, each `value`; nodes [first, end), each `value`.
  void assign(std::int64_t nodes, const T& value) { assign(0, nodes, value); }
  void assign(std::int64_t first, std::int64_t end, const T& value) {
    values_.assign(std::size_t(end - first), value);
    first_ = first;
  }
  NodeField& operator=(std::vector<T> plate) {
    values_ = std::move(plate);
    first_ = 0;
    return *this;
  }
  // Holds nodes [first, end) from now on: the values of the nodes in both windows are kept,
  // the others are T().
  void rewindow(std::int64_t first, std::int64_t end) {
    if (first == first_ && end == end_node()) return;
    std::vector<T> next(std::size_t(end - first), T());
    for (std::int64_t n = std::max(first, first_); n < std::min(end, end_node()); ++n)
      next[std::size_t(n - first)] = (*this)[n];
    values_ = std::move(next);
    first_ = first;
  }

 private:
  std::vector<T> values_;
  std::int64_t first_ = 0;
};

}  // namespace brittle
