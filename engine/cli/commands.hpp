#pragma once
// Subcommands of `brittle` (run, check, keys, study); each file adds one to the app and does its work in its callback.
#include <CLI/CLI.hpp>

namespace brittle {

void register_run(CLI::App& app);
void register_check(CLI::App& app);
void register_keys(CLI::App& app);
void register_study(CLI::App& app);

}  // namespace brittle
