#pragma once
// Checkpoints: everything a run needs to continue and end with the same bits as a run that was
// never stopped — the state (u, v, a), the bond state, the step, and what has been recorded so
// far — in one HDF5 file, written atomically. The file's SHA-256, kept in its HDF5 user block,
// detects a truncated or corrupt file before HDF5 parses it; every dataset's shape is checked
// against the scene before it is read, so a crafted file cannot make the reader allocate or
// index out of bounds.
#include "core/errors.hpp"
#include "core/state.hpp"
#include "io/recording.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace brittle {

// A checkpoint that cannot be used (missing, truncated, corrupt, or not this run's).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class S> struct Checkpoint {
  std::string build;                    // identity of the binary that wrote it
  std::int64_t step = 0;
  double loop_seconds = 0;              // stepping time spent before this checkpoint
  State<S> state;
  NodeField<Wide<S>> complementary_work;  // per node, preloaded runs only (run/engine.hpp)
  std::vector<std::uint8_t> bond_bits;  // canonical, as ForceKernel::append_bond_state writes it
  std::vector<S> broken_energy;         // per node
  Recording<S> recording;
};

// DIR/NAME -> DIR/NAME.checkpoint.h5 and the one before it, DIR/NAME.checkpoint.previous.h5.
struct CheckpointPaths {
  std::string latest, previous;
};
CheckpointPaths checkpoint_paths(const std::string& dir_and_name);

// What `read` makes of the newest checkpoint of DIR/NAME, or of the one before it if the newest
// is unusable (for example cut short by a crash while it was being written). read(path) throws
// CheckpointError with the reason a file cannot be used; if neither can, an InputError on
// --resume lists every reason on its one line. `skipped`, if given, receives the reasons of the
// files passed over before the one used (empty if the newest was used).
template <class Read> auto read_first_usable_checkpoint(const std::string& dir_and_name, Read read,
                                                        std::string* skipped = nullptr) {
  const CheckpointPaths paths = checkpoint_paths(dir_and_name);
  std::string reasons;  // one line: "PATH: why; PATH: why"
  for (const std::string& path : {paths.latest, paths.previous}) {
    try {
      if (!std::filesystem::exists(path)) throw CheckpointError("missing");
      auto result = read(path);
      if (skipped) *skipped = reasons;
      return result;
    } catch (const CheckpointError& e) {
      reasons += (reasons.empty() ? "" : "; ") + path + ": " + e.what();
    }
  }
  throw InputError("--resume", "no usable checkpoint for " + dir_and_name + " (" + reasons + ")");
}

// What every checkpoint of a run must agree on: the resolved scene and the scalar type
// (checked by read_checkpoint) and the build (checked by the caller: Checkpoint::build).
struct CheckpointIdentity {
  nlohmann::json scene;  // resolved
  std::string scalar;
  std::string build;     // engine identity (build::engine_id) of the binary that writes it
};
std::string current_build_identity();

// Writes to a temporary file, keeps the old latest as previous, then renames into place.
template <class S>
void write_checkpoint(const CheckpointPaths& paths, const CheckpointIdentity& id, const Checkpoint<S>& cp);

// Reads and validates one file against what the scene implies (grid, bond-state bytes, steps).
template <class S>
Checkpoint<S> read_checkpoint(const std::string& path, const CheckpointIdentity& expected, int nx, int ny,
                              std::int64_t bond_bytes, std::int64_t total_steps);

// Rewrites the checksum of a file so it matches its bytes: only for the fuzz target, which
// must get mutated files past the checksum to exercise what lies behind it.
void reseal_checkpoint_for_fuzzing(const std::string& path);

// The resolved scene stored in a checkpoint file (to rebuild the run before reading the rest).
nlohmann::json checkpoint_scene(const std::string& path);

}  // namespace brittle
