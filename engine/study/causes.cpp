#include "study/causes.hpp"

#include "core/errors.hpp"
#include "core/json_input.hpp"
#include "study/json_fields.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace brittle {

using json = nlohmann::json;

std::string claim_id_of(const std::string& reference) { return reference.substr(0, reference.find('@')); }

const CauseEntry* Causes::find(const std::string& statement, const std::string& configuration, const std::string& grid) const {
  for (const auto& e : entries) {
    // A results file written before results recorded their grids matches an entry of any grid.
    if (e.statement != statement || (!e.grid.empty() && e.grid != grid && grid != kGridNotRecorded)) continue;
    if (std::find(e.configurations.begin(), e.configurations.end(), configuration) != e.configurations.end()) return &e;
  }
  return nullptr;
}

Causes load_causes(const std::string& file, const std::vector<Claim>& paper_claims) {
  Causes out;
  out.file = file;
  if (!std::filesystem::exists(file)) return out;
  const json doc = read_json_input(file, "causes");
  const JsonFields top(doc, "", {"conventions", "causes"}, file);
  std::map<std::string, const Claim*> by_id;
  std::vector<std::string> ids;
  for (const auto& c : paper_claims) {
    by_id[c.id] = &c;
    ids.push_back(c.id);
  }
  std::set<std::string> seen;  // statement + configuration + grid
  const json& list = top.array("causes");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = element_path("causes", i);
    const JsonFields f(list[i], path, {"statement", "configurations", "grid", "cause", "measured_by", "unexplained", "ruled_out"}, file);
    CauseEntry e;
    e.path = path;
    e.statement = f.text("statement");
    const auto it = by_id.find(e.statement);
    if (it == by_id.end()) f.fail("statement", "no claim '" + e.statement + "' in the paper file; " + did_you_mean(e.statement, ids));
    if (it->second->statement_id != it->second->id)
      f.fail("statement", "'" + e.statement + "' tests the statement of '" + it->second->statement_id + "'; name that one");
    e.configurations = f.texts_or("configurations");
    if (e.configurations.empty()) f.fail("configurations", "expected a non-empty list of configuration names");
    for (const auto& c : e.configurations)
      if (!valid_configuration(c)) f.fail("configurations", "'" + c + "' may use only lower-case letters, digits, '_' and '-'");
    e.grid = f.text_or("grid", "");
    if (f.has("cause") == f.has("unexplained")) f.fail("cause", "give exactly one of 'cause' (with 'measured_by') and 'unexplained'");
    e.unexplained = f.has("unexplained");
    e.text = f.text(e.unexplained ? "unexplained" : "cause");
    if (e.unexplained && f.has("measured_by")) f.fail("measured_by", "an unexplained difference names the claims that rule causes out ('ruled_out')");
    if (!e.unexplained && f.has("ruled_out")) f.fail("ruled_out", "a measured cause names the claims that measure it ('measured_by')");
    const std::string key = e.unexplained ? "ruled_out" : "measured_by";
    e.claims = f.texts_or(key);
    if (!e.unexplained && e.claims.empty()) f.fail(key, "a measured cause names at least one claim that measures it");
    for (size_t k = 0; k < e.claims.size(); ++k)
      if (!by_id.count(claim_id_of(e.claims[k])))
        throw InputError(element_path(f.path(key), k), "no claim '" + claim_id_of(e.claims[k]) + "' in the paper file; " +
                                                           did_you_mean(claim_id_of(e.claims[k]), ids) + " in " + file);
    for (const auto& c : e.configurations)
      if (!seen.insert(e.statement + "|" + c + "|" + e.grid).second)
        f.fail("configurations", "statement '" + e.statement + "' in configuration '" + c + "' has an entry before this one");
    out.entries.push_back(std::move(e));
  }
  return out;
}

}  // namespace brittle
