#pragma once
// Fuzz targets: each takes arbitrary bytes and must either accept them or refuse them with an
// InputError (the user-facing error). Anything else (another exception, a crash, a sanitizer
// report, a hang) is a bug. libFuzzer drives them (tests/fuzz/libfuzzer_main.cpp, `make fuzz`);
// the test suite replays the kept corpus and crashers through the same functions.
#include <cstddef>
#include <cstdint>
#include <string>

namespace brittle::fuzz {

// A scene document, optionally followed by "\n--set KEY=VALUE" lines (overrides).
int scene_target(const std::uint8_t* data, std::size_t size);

// Names of the targets, for the replay test and the libFuzzer drivers.
using Target = int (*)(const std::uint8_t*, std::size_t);
Target target_by_name(const std::string& name);

}  // namespace brittle::fuzz
