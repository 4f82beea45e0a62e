cmake_minimum_required(VERSION 3.25)
project(rotor VERSION 0.1.0 DESCRIPTION "Lateral rotordynamics of flexible rotors" LANGUAGES C CXX)

option(ROTOR_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(ROTOR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(ROTOR_WERROR "Treat compiler warnings as errors" OFF)
option(ROTOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTOR_FUZZ "Build the libFuzzer targets in fuzz/ (clang++ only; see scripts/fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every dependency is a Debian package (see README); nothing is downloaded at build time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spectra 1.0 REQUIRED)  # header-only shift-invert Arnoldi (libspectra-dev)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(LAPACK REQUIRED)  # Fortran LAPACK; C prototypes from lapack.h (liblapacke-dev)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-png cairo-svg pangocairo)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Warning flags shared by every target of the project.
add_library(rotor_warnings INTERFACE)
target_compile_options(rotor_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${ROTOR_WERROR}>:-Werror>)
if(ROTOR_SANITIZE)
  target_compile_options(rotor_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=all)
  target_link_options(rotor_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(ROTOR_FUZZ)  # every target instrumented for libFuzzer's coverage, and sanitized
  target_compile_options(rotor_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                  -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(rotor_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(lib)
add_subdirectory(report)
include(cmake/rotor_install.cmake)  # cmake --install, the CMake package, CPack

if(ROTOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROTOR_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ROTOR_BUILD_BENCHMARKS)
  if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
