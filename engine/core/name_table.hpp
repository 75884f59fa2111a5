#pragma once
// The names of an enumeration's values (in scene files, study files, summaries and reports), in
// one table per enumeration: parsing looks names up here, code switches on the values, and
// what a file says is the table's name of what the code did.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace brittle {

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
// The value named `name`, or nullptr.
template <class E> const E* value_named(const NameTable<E>& table, const std::string& name) {
  for (const auto& entry : table)
    if (entry.second == name) return &entry.first;
  return nullptr;
}

}  // namespace brittle
