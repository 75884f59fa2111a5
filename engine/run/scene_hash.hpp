#pragma once
// scene_sha256: the identity of a run's scene, the SHA-256 of its resolved JSON (every key,
// defaults filled in). A run's summary records it and a study compares the two to decide
// whether a run is up to date, so both call this one function.
#include "scene/scene.hpp"

#include <string>

namespace brittle {

std::string scene_sha256(const LoadedScene& scene);

}  // namespace brittle
