#pragma once
// Drawing through gnuplot (a Debian package, not a library). The script is kept beside its
// figure (NAME.gp next to NAME.png), so anyone can redraw or restyle it with `gnuplot NAME.gp`;
// pngcairo output is byte-for-byte repeatable.
#include <string>

namespace brittle {

// True if a `gnuplot` executable is on PATH.
bool gnuplot_available();

// Writes `script` to DIRECTORY/STEM.gp and runs it there (data file names in it are relative to
// DIRECTORY). The script must `set output brittle_output`: it names DIRECTORY/OUTPUT when run by
// hand and a temporary twin when run here, which is renamed into place only if gnuplot succeeds,
// so a figure appears complete or not at all. Throws RunFailure with gnuplot's messages.
void run_gnuplot(const std::string& script, const std::string& directory, const std::string& output);

// A gnuplot string literal: single-quoted, with embedded single quotes doubled.
std::string gp_quote(const std::string& text);

}  // namespace brittle
