#include "io/provenance.hpp"

#include "core/build_info.hpp"
#include "kernel/simd.hpp"

#include <unistd.h>

#include <fstream>

namespace brittle {

nlohmann::json build_provenance() {
  return {{"commit", build::commit},   {"dirty", build::dirty},         {"version", build::version},
          {"compiler", build::compiler}, {"flags", build::flags},       {"build_type", build::build_type},
          {"engine_id", build::engine_id},
          {"packs", pack_description()},
          {"cpu", cpu_model()},         {"cores", online_cores()}};
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

// The fast kernel's SIMD packs in this build (simd.hpp): they change the speed, never the bits.
std::string pack_description() {
  if (simd::Pack<double>::width == 1) return "scalar: one node at a time";
  return std::string(simd::Pack<double>::isa) + ": " + std::to_string(simd::Pack<double>::width) + " doubles, " +
         std::to_string(simd::Pack<float>::width) + " floats, " + std::to_string(simd::Pack<DoubleDouble>::width) +
         " double-doubles";
}

int online_cores() { return int(::sysconf(_SC_NPROCESSORS_ONLN)); }

}  // namespace brittle
