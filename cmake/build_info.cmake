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
  # Dirty: tracked files differ from HEAD (untracked run outputs are git-ignored).
  execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no
                  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE status ERROR_QUIET)
  if(status STREQUAL "")
    set(BRITTLE_DIRTY "false")
  else()
    set(BRITTLE_DIRTY "true")
  endif()
endif()
configure_file("${SOURCE_DIR}/engine/core/build_info.cpp.in" "${OUTPUT}" @ONLY)
