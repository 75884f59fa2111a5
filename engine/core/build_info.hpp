#pragma once
// Where a binary came from: recorded in every output (STYLE.md: "every output carries its provenance").
namespace brittle::build {

extern const char* const commit;        // git commit of the sources, captured at build time
extern const char* const dirty;         // "true" if tracked files differed from that commit, "false", or "unknown"
extern const char* const version;       // project version
extern const char* const compiler;      // compiler id and version
extern const char* const flags;         // every compile flag of the engine
extern const char* const build_type;
// SHA-256 of the engine sources that decide a run's bits, plus compiler, flags and libraries
// (cmake/build_info.cmake says exactly what): equal ids mean a rerun would give the same outputs.
extern const char* const engine_id;

}  // namespace brittle::build
