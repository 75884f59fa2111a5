#include "run/scene_hash.hpp"

#include "io/sha256.hpp"

namespace brittle {

std::string scene_sha256(const LoadedScene& scene) { return sha256_hex(scene.resolved.dump()); }

}  // namespace brittle
