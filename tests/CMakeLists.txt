# One GoogleTest binary; every TEST is its own ctest entry (gtest_discover_tests), so
# `ctest -j` spreads them over the cores. Sources mirror engine/: tests/<dir>/test_<file>.cpp.
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(brittle_tests ${TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_targets.cpp)
target_include_directories(brittle_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# QD (Debian libqd-dev) only here: an independent double-double the engine's own is checked against.
target_link_libraries(brittle_tests PRIVATE brittle_engine GTest::gtest GTest::gtest_main ${QD_LIBRARY})
target_compile_definitions(brittle_tests PRIVATE
  BRITTLE_BIN="$<TARGET_FILE:brittle>"
  BRITTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(brittle_tests brittle)
# ctest -j runs tests side by side: one OpenMP thread each unless a test asks for more
# (the determinism tests set two), and threads that wait sleep instead of spinning.
gtest_discover_tests(brittle_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
# The sanitizer build only: a program that leaks on purpose, which LeakSanitizer must still
# report with Open MPI's suppressions in force (sanitize/test_sanitizers.cpp).
if(BRITTLE_SANITIZE)
  add_executable(leak_probe sanitize/leak_probe.cpp)
  target_link_libraries(leak_probe PRIVATE brittle_engine)
  set_source_files_properties(sanitize/test_sanitizers.cpp PROPERTIES COMPILE_DEFINITIONS BRITTLE_LEAK_PROBE="$<TARGET_FILE:leak_probe>")
  add_dependencies(brittle_tests leak_probe)
endif()

# libFuzzer drivers (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DBRITTLE_FUZZ=ON; `make fuzz`.
if(BRITTLE_FUZZ)
  add_custom_target(fuzz_targets)
  foreach(target scene checkpoint study)
    add_executable(fuzz_${target} fuzz/libfuzzer_main.cpp fuzz/fuzz_targets.cpp)
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(fuzz_${target} PRIVATE BRITTLE_FUZZ_TARGET="${target}"
      BRITTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(fuzz_${target} PRIVATE brittle_engine)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets fuzz_${target})
  endforeach()
endif()
