#pragma once
// Reading one JSON object of a study or reference file against the keys it may have: an unknown
// key fails with the nearest known key suggested, a wrong type names the key's full path
// (e.g. "runs[2].scene") and what was expected. Every failure is an InputError (exit status 2).
#include "core/name_table.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace brittle {

// "array[3]" style element path.
std::string element_path(const std::string& array_path, size_t index);
// The known name nearest to `name`, as "did you mean 'x'?" text (empty if none is known).
std::string did_you_mean(const std::string& name, const std::vector<std::string>& known);

class JsonFields {
 public:
  // `path` is where `object` sits ("" for the top level, "runs[2]", ...); `where` names the file.
  JsonFields(const nlohmann::json& object, std::string path, std::vector<std::string> allowed, std::string where);

  std::string path(const std::string& key) const;  // full path of a key
  bool has(const std::string& key) const;
  const nlohmann::json& at(const std::string& key) const;  // required (any type)

  std::string text(const std::string& key) const;  // required string
  std::string text_or(const std::string& key, const std::string& fallback) const;
  double number(const std::string& key) const;
  std::optional<double> number_if(const std::string& key) const;
  int integer_or(const std::string& key, int fallback) const;
  bool flag_or(const std::string& key, bool fallback) const;
  std::vector<std::string> texts_or(const std::string& key) const;  // list of strings, default empty
  std::vector<double> numbers(const std::string& key) const;        // required non-empty list of numbers
  const nlohmann::json& array(const std::string& key) const;        // required list
  const nlohmann::json& array_or_empty(const std::string& key) const;
  // Required string, one of the table's names: "unknown WHAT 'x'; did you mean 'y'?" otherwise.
  template <class E> E choice(const std::string& key, const NameTable<E>& table, const std::string& what) const {
    const std::string name = text(key);
    for (const auto& entry : table)
      if (entry.second == name) return entry.first;
    fail(key, "unknown " + what + " '" + name + "'; " + did_you_mean(name, names_of(table)));
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const nlohmann::json& object_;
  std::string path_, where_;
};

}  // namespace brittle
