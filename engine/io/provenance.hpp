#pragma once
// Provenance of a run: the build (commit, dirty flag, compiler, flags), the arithmetic and the
// machine. Written into every HDF5 file, summary and report.
#include <nlohmann/json.hpp>

#include <string>

namespace brittle {

nlohmann::json build_provenance();
std::string pack_description();
std::string cpu_model();
int online_cores();

}  // namespace brittle
