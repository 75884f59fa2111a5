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

// A checkpoint file of either scene of kCheckpointScenes (double). The bytes are tried twice:
// as they are (the checksum check must refuse almost all of them), and re-sealed with a correct
// checksum, so the HDF5 parsing and shape validation behind the checksum are fuzzed too.
int checkpoint_target(const std::uint8_t* data, std::size_t size);
// Sudden loading, and preloaded (whose checkpoints also hold the complementary work per node).
extern const char* const kCheckpointScenes[2];

// A study file, placed in a directory laid out like studies/ (its scenes and the paper file
// resolve to the repository's own). Loading validates it completely, as `brittle study` does.
int study_target(const std::uint8_t* data, std::size_t size);

// Names of the targets, for the replay test and the libFuzzer drivers.
using Target = int (*)(const std::uint8_t*, std::size_t);
Target target_by_name(const std::string& name);

}  // namespace brittle::fuzz
