#include "study/json_fields.hpp"

#include "core/errors.hpp"
#include "scene/schema.hpp"

#include <algorithm>

namespace brittle {
namespace {

using json = nlohmann::json;

std::string describe(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return std::string(v.type_name()) + " " + s;
}

}  // namespace

std::string element_path(const std::string& array_path, size_t index) {
  return array_path + "[" + std::to_string(index) + "]";
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& known) {
  if (known.empty()) return "";
  return "did you mean '" + nearest_key(name, known) + "'?";
}

JsonFields::JsonFields(const json& object, std::string path, std::vector<std::string> allowed, std::string where)
    : object_(object), path_(std::move(path)), where_(std::move(where)) {
  if (!object_.is_object())
    throw InputError(path_.empty() ? "(top level)" : path_, "expected an object, got " + describe(object_) + " in " + where_);
  for (auto it = object_.begin(); it != object_.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(it.key(), "unknown key; " + did_you_mean(it.key(), allowed) + " (allowed here: " + list + ")");
    }
}

std::string JsonFields::path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void JsonFields::fail(const std::string& key, const std::string& message) const {
  throw InputError(path(key), message + " in " + where_);
}

bool JsonFields::has(const std::string& key) const { return object_.contains(key) && !object_.at(key).is_null(); }

const json& JsonFields::at(const std::string& key) const {
  if (!has(key)) fail(key, "required");
  return object_.at(key);
}

std::string JsonFields::text(const std::string& key) const {
  const json& v = at(key);
  if (!v.is_string()) fail(key, "expected a string, got " + describe(v));
  return v.get<std::string>();
}

std::string JsonFields::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

double JsonFields::number(const std::string& key) const {
  const json& v = at(key);
  if (!v.is_number()) fail(key, "expected a number, got " + describe(v));
  return v.get<double>();
}

std::optional<double> JsonFields::number_if(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

int JsonFields::integer_or(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const json& v = at(key);
  if (!v.is_number_integer()) fail(key, "expected an integer, got " + describe(v));
  return v.get<int>();
}

bool JsonFields::flag_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const json& v = at(key);
  if (!v.is_boolean()) fail(key, "expected true or false, got " + describe(v));
  return v.get<bool>();
}

std::vector<std::string> JsonFields::texts_or(const std::string& key) const {
  std::vector<std::string> out;
  if (!has(key)) return out;
  const json& v = at(key);
  if (!v.is_array()) fail(key, "expected a list of strings, got " + describe(v));
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string())
      throw InputError(element_path(path(key), i), "expected a string, got " + describe(v[i]) + " in " + where_);
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

std::vector<double> JsonFields::numbers(const std::string& key) const {
  const json& v = at(key);
  if (!v.is_array() || v.empty()) fail(key, "expected a non-empty list of numbers, got " + describe(v));
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number())
      throw InputError(element_path(path(key), i), "expected a number, got " + describe(v[i]) + " in " + where_);
    out.push_back(v[i].get<double>());
  }
  return out;
}

const json& JsonFields::array(const std::string& key) const {
  const json& v = at(key);
  if (!v.is_array()) fail(key, "expected a list, got " + describe(v));
  return v;
}

const json& JsonFields::array_or_empty(const std::string& key) const {
  static const json empty = json::array();
  return has(key) ? array(key) : empty;
}

}  // namespace brittle
