cmake_minimum_required(VERSION 3.25)
project(minav VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Closed-loop simulation testbed for appearance-based navigation by mutual information")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MINAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MINAV_WERROR "Treat compiler warnings as errors" OFF)
option(MINAV_BUILD_SIMULATOR "Build the simulator (engine/, the minav CLI); OFF builds navigation/ alone" ON)
option(MINAV_BUILD_TESTS "Build the test suite" ON)
option(MINAV_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(MINAV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments every target)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(cmake/MinavOptions.cmake)
include(cmake/MinavDependencies.cmake)

add_subdirectory(core)
add_subdirectory(navigation)
if(MINAV_BUILD_SIMULATOR)
  add_subdirectory(engine)
  add_subdirectory(tools)
endif()

if(MINAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets do not need the test suite (./dev fuzz builds them without it).
if(MINAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/MinavInstall.cmake)
