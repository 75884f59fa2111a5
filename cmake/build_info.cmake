# Runs at every build (not only at configure time), so the commit and dirty flag in each
# output describe the sources the binary was built from. configure_file rewrites the
# generated source only when its text changes, so an unchanged tree rebuilds nothing.
find_package(Git QUIET)
set(BRITTLE_COMMIT "unknown")
set(BRITTLE_DIRTY "unknown")
if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE BRITTLE_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    set(BRITTLE_COMMIT "none")
  endif()
  # Dirty: tracked files differ from HEAD (untracked run outputs are git-ignored), apart from
  # the generated pages and benchmark results (reports/, bench/results/): a binary built while
  # `make bench` or a study had rewritten them was built from the commit's sources, and calling
  # it dirty marked every run it made (bench/notes.md, 2026-12-18).
  execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no -- .
                          ":(exclude)reports" ":(exclude)bench/results"
                  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE status ERROR_QUIET)
  if(status STREQUAL "")
    set(BRITTLE_DIRTY "false")
  else()
    set(BRITTLE_DIRTY "true")
  endif()
endif()

# Engine identity: what decides the bits of a run's outputs. SHA-256 over the contents of
# every engine source that `brittle run` compiles (engine/ minus the command line, the study
# runner and the renderers, which only read finished runs), plus compiler, flags, build type
# and the versions of the libraries compiled in. Unlike the commit it does not change when a
# commit touches only reports, studies, tests or docs, and unlike a hash of the binary it is
# known before the engine is compiled (the engine links this file) and does not depend on
# the build directory's path. `brittle study` reruns a run whose summary records another one.
file(GLOB_RECURSE engine_files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/engine/*")
list(FILTER engine_files EXCLUDE REGEX "^engine/(cli|study|render)/")
list(SORT engine_files)
set(identity "compiler ${COMPILER}\nflags ${FLAGS}\nbuild type ${BUILD_TYPE}\nlibraries ${LIBRARIES}\n")
foreach(f IN LISTS engine_files)
  file(SHA256 "${SOURCE_DIR}/${f}" file_hash)
  string(APPEND identity "${file_hash}  ${f}\n")
endforeach()
string(SHA256 BRITTLE_ENGINE_ID "${identity}")
configure_file("${SOURCE_DIR}/engine/core/build_info.cpp.in" "${OUTPUT}" @ONLY)
