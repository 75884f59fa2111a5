#pragma once
// `brittle study FILE --list`: a study's runs as loaded, every sweep expanded (name, scene,
// label, each override in the order it is applied, reference, and the SHA-256 of the resolved
// scene, which decides whether a run is up to date), then its groups; one fact per line, so two
// listings compare line by line. Nothing runs and nothing is written.
#include "study/study_file.hpp"

#include <string>

namespace brittle {

std::string study_listing(const Study& study);

}  // namespace brittle
