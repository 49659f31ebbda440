cmake_minimum_required(VERSION 3.25)
project(finerl VERSION 0.1.0 LANGUAGES CXX C)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FINERL_BUILD_TESTS "Build the test suite" ON)
option(FINERL_BUILD_BENCH "Build the Google Benchmarks" ON)
option(FINERL_WERROR "Treat warnings as errors" OFF)
# The Python module (python/, docs/python.md); skipped with a message when pybind11 or Python is missing.
option(FINERL_PYTHON "Build the Python module finerl (pybind11)" ON)
# libFuzzer targets for the parsers of user-supplied files (docs/testing.md, "Fuzzing"): builds only
# tests/fuzz and the torch-free libraries it links, with -fsanitize=fuzzer,address,undefined. Needs clang.
option(FINERL_FUZZ "Build only the libFuzzer targets (tests/fuzz) and their torch-free libraries" OFF)
# Unity build of the LibTorch targets (docs/testing.md, "Build time"): a target marked UNITY in
# finerl_library / finerl_test compiles all its sources as one translation unit. Parsing LibTorch's headers
# is most of a torch file's compile time (20-30 s of CPU), so the seven ACER-family agent sources take 41 s of
# CPU as one unit against 229 s as seven.
option(FINERL_UNITY_BUILD "Compile each LibTorch target's sources as one unit (CMake UNITY_BUILD)" ON)

# Sanitizers for every target (docs/testing.md, "Sanitizer build"): e.g. -DFINERL_SANITIZE=address,undefined.
# UBSan findings abort the test (no recovery), so a report fails the run like an assertion.
set(FINERL_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every finerl target (empty: none)")
if(FINERL_SANITIZE)
  add_compile_options(-fsanitize=${FINERL_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FINERL_SANITIZE})
  if(FINERL_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

# Clang 16 is the oldest Debian clang that compiles the sources (clang 14 rejects C++20 lambda captures of
# structured bindings). LibTorch is never compiled with it: the fuzz build leaves out every torch library.
if(FINERL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_LESS 16)
    message(FATAL_ERROR "FINERL_FUZZ=ON needs clang >= 16 with libFuzzer (Debian 12: apt-get install "
                        "clang-16 libclang-rt-16-dev; configure with CC=clang-16 CXX=clang++-16, as "
                        "`make fuzz` does); the C++ compiler is ${CMAKE_CXX_COMPILER_ID} "
                        "${CMAKE_CXX_COMPILER_VERSION}")
  endif()
  if(FINERL_SANITIZE)
    message(FATAL_ERROR "FINERL_FUZZ=ON brings its own sanitizers (address, undefined): "
                        "leave FINERL_SANITIZE empty")
  endif()
  # -O1 after the build type's -O3: the usual libFuzzer trade-off of speed against compile time.
  add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer
                      -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/finerl_helpers.cmake)

if(NOT FINERL_FUZZ)
  find_package(Torch REQUIRED)
endif()
find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(BLAS REQUIRED)  # the flat-buffer MLP engine calls CBLAS directly (OpenBLAS at run time)

# The fuzz build: the torch-free layers and tests/fuzz only. src/algo and src/hrl also define torch libraries,
# so they are added EXCLUDE_FROM_ALL: only what a fuzz target links (finerl_agent_reference through
# finerl_train, finerl_hrl_core) is built from them.
if(FINERL_FUZZ)
  add_subdirectory(src/core)
  add_subdirectory(src/env)
  add_subdirectory(src/replay)
  add_subdirectory(src/algo EXCLUDE_FROM_ALL)
  add_subdirectory(src/hrl EXCLUDE_FROM_ALL)
  add_subdirectory(src/train)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

# Layers, bottom to top (arrows point down only; see docs/architecture.md).
add_subdirectory(src/core)
add_subdirectory(src/env)
add_subdirectory(src/replay)
add_subdirectory(src/explore)
add_subdirectory(src/nn)
add_subdirectory(src/algo)
add_subdirectory(src/hrl)
add_subdirectory(src/train)
add_subdirectory(apps/finerl)

if(FINERL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Examples (docs/deploy.md): built with the project, after tests/ so that their ctest entries are registered.
add_subdirectory(examples/control_loop)
if(FINERL_PYTHON)  # after enable_testing(): it registers test_python
  add_subdirectory(python)
endif()
if(FINERL_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# ---- install + find_package(finerl) ----
install(DIRECTORY include/finerl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT finerlTargets NAMESPACE finerl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/finerl)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/finerlConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/finerlConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/finerl)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/finerlConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/finerlConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/finerlConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/finerl)
