#pragma once
// The names a study file uses for the values of an enumeration (figure kinds, table kinds, ...),
// in one table per enumeration: parsing looks names up here, code switches on the values.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace brittle {

// The names a study file uses for the values of an enumeration, in one table per enumeration.
template <class E> using NameTable = std::vector<std::pair<E, std::string>>;

template <class E> std::vector<std::string> names_of(const NameTable<E>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.push_back(entry.second);
  return out;
}
template <class E> const std::string& name_of(const NameTable<E>& table, E value) {
  for (const auto& entry : table)
    if (entry.first == value) return entry.second;
  throw std::logic_error("a value missing from its name table");
}

}  // namespace brittle
