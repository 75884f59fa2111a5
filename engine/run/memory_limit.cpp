#include "run/memory_limit.hpp"

#include "core/errors.hpp"
#include "scene/rank_memory.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace brittle {

namespace {

// "3.9 GiB", or "43.1 MiB" below a GiB.
std::string size_text(std::int64_t bytes) {
  const bool large = bytes >= (1LL << 30);
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", double(bytes) / double(large ? 1LL << 30 : 1LL << 20), large ? "GiB" : "MiB");
  return text;
}

std::int64_t positive_env(const char* name) {
  const char* text = std::getenv(name);
  if (!text) return 0;
  const long long value = std::strtoll(text, nullptr, 10);
  return value > 0 ? value : 0;
}

}  // namespace

std::int64_t machine_memory() {
  const std::int64_t test = positive_env("BRITTLE_TEST_MACHINE_MEMORY");
  return test > 0 ? test : std::int64_t(sysconf(_SC_PHYS_PAGES)) * std::int64_t(sysconf(_SC_PAGESIZE));
}

int ranks_here() {
  const std::int64_t local = positive_env("OMPI_COMM_WORLD_LOCAL_SIZE");
  return local > 0 ? int(local) : 1;
}

void check_memory_fits(const Scene& scene, const Derived& derived, Communicator& processes) {
  const RankMemory need = rank_memory(scene, derived, processes.size());
  together(processes, [&] {
    const std::int64_t mine = processes.rank() == 0 ? need.root : need.other, here = machine_memory() / ranks_here();
    if (mine <= here) return;
    const std::string ranks = std::to_string(processes.size());
    throw InputError("grid.nx", std::to_string(scene.grid.nx) + " x " + std::to_string(scene.grid.ny) + " needs about " +
                                    size_text(mine) + " on rank " + std::to_string(processes.rank()) + " of " + ranks +
                                    " (brittle check --ranks " + ranks + "), and this machine has " + size_text(here) +
                                    " for each of its ranks; allowed: a grid whose every rank fits");
  });
}

}  // namespace brittle
