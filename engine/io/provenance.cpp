#include "io/provenance.hpp"

#include "core/build_info.hpp"

#include <unistd.h>

#include <fstream>

namespace brittle {

nlohmann::json build_provenance() {
  return {{"commit", build::commit},   {"dirty", build::dirty},         {"version", build::version},
          {"compiler", build::compiler}, {"flags", build::flags},       {"build_type", build::build_type},
          {"engine_id", build::engine_id},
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

int online_cores() { return int(::sysconf(_SC_NPROCESSORS_ONLN)); }

}  // namespace brittle
