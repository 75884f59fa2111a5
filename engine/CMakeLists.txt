# The engine library (everything but the command line) and the `brittle` command.

# Build provenance, regenerated at every build by cmake/build_info.cmake.
string(TOUPPER "${CMAKE_BUILD_TYPE}" BUILD_TYPE_UPPER)
string(JOIN " " BRITTLE_FLAGS_STRING ${BRITTLE_COMPILE_FLAGS} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${BUILD_TYPE_UPPER}})
set(BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(brittle_build_info_gen
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BUILD_INFO_CPP}
          -DPROJECT_VERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          "-DFLAGS=${BRITTLE_FLAGS_STRING}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DLIBRARIES=HDF5 ${HDF5_VERSION}, Boost ${Boost_VERSION}, Eigen ${Eigen3_VERSION}, nlohmann_json ${nlohmann_json_VERSION}, libpng ${PNG_VERSION_STRING}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${BUILD_INFO_CPP}
  COMMENT "Recording commit and flags")
add_library(brittle_build_info STATIC ${BUILD_INFO_CPP})
add_dependencies(brittle_build_info brittle_build_info_gen)
target_include_directories(brittle_build_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ENGINE_SOURCES EXCLUDE REGEX "/cli/")
add_library(brittle_engine STATIC ${ENGINE_SOURCES})
target_include_directories(brittle_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(brittle_engine SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(brittle_engine PUBLIC
  OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} nlohmann_json::nlohmann_json
  OpenSSL::Crypto Boost::headers PNG::PNG Eigen3::Eigen ${QUADMATH_LIBRARY} MPI::MPI_C brittle_build_info)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(brittle ${CLI_SOURCES})
target_link_libraries(brittle PRIVATE brittle_engine CLI11::CLI11)
set_target_properties(brittle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
