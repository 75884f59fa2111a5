#pragma once
// A study file's runs, written out one by one or as sweeps, turned into one entry per run when
// the file is read, before anything is checked, so every check of a run applies to each run a
// sweep gives (studies/README.md has the rules, with an example each).
//
//   "set": ["grid.nx=203", "grid.ny=82"],                       every run, first
//   "names": {"numerics.scalar": {"long double": "ldouble"}},    a value's form in names
//   "runs": [{"name": "c-{numerics.scalar}-{variant}", "scene": "scenes/fig4a.json",
//             "label": "{numerics.scalar}, {variant}",
//             "matrix": {"numerics.scalar": ["float", "long double"],
//                        "variant": [{"name": "paper", "label": "the paper's set"},
//                                    {"name": "edges", "label": "edge rows", "set": ["conventions.edge_rows=unbreakable"]}]},
//             "set": ["time.end=4.6e-05"],
//             "except": [{"numerics.scalar": "float", "variant": "edges"}],
//             "where": [{"match": {"numerics.scalar": "long double"}, "set": ["time.end=1e-05"]}]}]
//
// A matrix key is a scene key with a list of values, or a name of one's own with a list of
// {name, label, set} objects. A run entry with a matrix stands for one run per cell (one value of
// each key), minus the cells an `except` names; its name, label, scene and reference are templates
// whose {KEY} takes the cell's value: in the name, scene and reference its short form (`names`, or
// the object's name), in the label its full form (the value, or the object's label). The name
// must name every swept key. Cells run in the order the name names the keys, the first slowest.
// A run's overrides are the study's set, the cell's values in that order, the entry's set, then
// each matching `where` rule's set; a key set again keeps its first place and takes the last value.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace brittle {

struct RunEntry {
  std::string name, label, scene, reference;  // scene as written: relative to the study file
  std::string elastic_twin;                   // the run's elastic twin, or "" (a template in a sweep, as reference)
  std::vector<std::string> sets;              // KEY=VALUE, one per key, in the order they apply
  int ranks = 1;                              // up to this many ranks under mpirun (study/run_plan.hpp)
  std::string path;                           // where the file writes it ("runs[3]"), for messages
};

// The runs of a study document (its "set", "names" and "runs"), in order. Throws InputError
// naming the key and `where` (the study file) for a bad entry or sweep: an unknown matrix key,
// a template naming a key that is not swept, an `except` or `where` that matches nothing, two
// runs with one name.
std::vector<RunEntry> expand_runs(const nlohmann::json& study, const std::string& where);

}  // namespace brittle
