cmake_minimum_required(VERSION 3.25)
project(brittle VERSION 0.1.0 LANGUAGES C CXX)

# Every build option with its default and why (MFEM's config/defaults.cmake idea).
option(BRITTLE_NATIVE "Compile for this machine's instruction set (-march=native). \
Results do not depend on it: IEEE add/mul/div/sqrt are correctly rounded on every ISA \
and FMA contraction is off, so only speed changes." ON)
option(BRITTLE_TESTS "Build the GoogleTest suite" ON)
option(BRITTLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BRITTLE_FUZZ "Build the libFuzzer targets (needs clang; implies the sanitizers)" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# gnu++17: Boost.Multiprecision's float128 needs GCC's __float128 literals (Q suffix).
set(CMAKE_CXX_EXTENSIONS ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism guard: refuse flags that let the compiler reorder or fuse floating-point work.
foreach(flags_var CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_DEBUG CMAKE_CXX_FLAGS_RELWITHDEBINFO)
  if("${${flags_var}}" MATCHES "fast-math|-Ofast|fp-contract=fast|-ffp-contract=on")
    message(FATAL_ERROR "${flags_var} contains '${CMAKE_MATCH_0}': brittle's results must not depend on "
                        "the optimizer, so fast-math and FMA contraction are refused.")
  endif()
endforeach()

set(BRITTLE_FP_FLAGS -ffp-contract=off -fno-fast-math -fno-math-errno)
set(BRITTLE_WARNINGS -Wall -Wextra)
set(BRITTLE_ARCH_FLAGS "")
if(BRITTLE_NATIVE)
  set(BRITTLE_ARCH_FLAGS -march=native)
endif()
set(BRITTLE_SANITIZE_FLAGS "")
if(BRITTLE_FUZZ)
  set(BRITTLE_SANITIZE ON)
  list(APPEND BRITTLE_SANITIZE_FLAGS -fsanitize=fuzzer-no-link)
endif()
if(BRITTLE_SANITIZE)
  list(APPEND BRITTLE_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
endif()
# One list, used for every target and recorded verbatim in every output's provenance.
set(BRITTLE_COMPILE_FLAGS ${BRITTLE_FP_FLAGS} ${BRITTLE_WARNINGS} ${BRITTLE_ARCH_FLAGS} ${BRITTLE_SANITIZE_FLAGS})
add_compile_options(${BRITTLE_COMPILE_FLAGS})
if(BRITTLE_SANITIZE)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(MPI REQUIRED COMPONENTS C)  # engine/parallel: used only when launched by mpirun
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Boost 1.74 REQUIRED)
find_package(PNG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_library(QUADMATH_LIBRARY NAMES quadmath libquadmath.so.0 REQUIRED)
find_library(QD_LIBRARY NAMES qd REQUIRED)  # QD's double-double: the tests' independent check (Debian libqd-dev)
# clang (fuzz builds) does not search GCC's private include dir, where quadmath.h lives; copy
# just that header (the dir also holds GCC's own intrinsics headers, which clang must not see).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  file(GLOB QUADMATH_HEADER /usr/lib/gcc/x86_64-linux-gnu/*/include/quadmath.h)
  list(GET QUADMATH_HEADER 0 QUADMATH_HEADER)
  configure_file(${QUADMATH_HEADER} ${CMAKE_BINARY_DIR}/quadmath-include/quadmath.h COPYONLY)
  include_directories(SYSTEM ${CMAKE_BINARY_DIR}/quadmath-include)
endif()

add_subdirectory(engine)
if(BRITTLE_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# The sanitizer build keeps Open MPI's components loaded to the end, so that LeakSanitizer's
# reports name their libraries (tests/sanitize/keep_components_loaded.cpp says why).
if(BRITTLE_SANITIZE)
  set(BRITTLE_KEEP_LOADED_PROGRAMS brittle)
  if(TARGET leak_probe)
    list(APPEND BRITTLE_KEEP_LOADED_PROGRAMS leak_probe)
  endif()
  foreach(program ${BRITTLE_KEEP_LOADED_PROGRAMS})
    target_sources(${program} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitize/keep_components_loaded.cpp)
    target_link_options(${program} PRIVATE -Wl,--export-dynamic-symbol=dlclose)
  endforeach()
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
