#pragma once
// Errors the user can fix (bad input: exit status 2) and failures of a run (exit status 3).
#include <stdexcept>
#include <string>

namespace brittle {

constexpr int kExitInputError = 2;
constexpr int kExitRunFailure = 3;
constexpr int kExitInterrupted = 130;  // the shell's convention for SIGINT

// Bad input: a scene, study, override, option or file. `key` names what is wrong.
class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& message)
      : std::runtime_error(key.empty() ? message : key + ": " + message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// A run that cannot go on (for example non-finite state from an unstable time step).
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SIGINT or SIGTERM: the run stopped cleanly after writing a checkpoint.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace brittle
