// libFuzzer entry point; the target is chosen at compile time (BRITTLE_FUZZ_TARGET).
#include "fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto target = brittle::fuzz::target_by_name(BRITTLE_FUZZ_TARGET);
  return target(data, size);
}
