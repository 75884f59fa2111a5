# Benchmarks (`make bench`), never part of `make` or `make test`: the targets are excluded from
# `all`. Google Benchmark comes from Debian's libbenchmark-dev (scripts/install-deps.sh bench).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench targets skipped (scripts/install-deps.sh bench)")
  return()
endif()
add_executable(brittle_bench_step EXCLUDE_FROM_ALL bench_step.cpp)
target_link_libraries(brittle_bench_step PRIVATE brittle_engine benchmark::benchmark)
target_compile_definitions(brittle_bench_step PRIVATE BRITTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(brittle_bench_step PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_custom_target(bench_programs DEPENDS brittle_bench_step brittle)
