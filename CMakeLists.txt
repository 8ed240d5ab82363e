# rotorsim: real-time helicopter flight-dynamics engine (see README.md, ../shared/DESIGN.md).
cmake_minimum_required(VERSION 3.25)
project(rotorsim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Real-time hingeless-rotor helicopter flight dynamics")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTORSIM_BUILD_TESTS "Build the ctest suite and benchmarks" ON)
option(ROTORSIM_WERROR "Treat warnings in project code as errors" ON)
option(ROTORSIM_PRECOMPILED_HEADERS "Parse Eigen (and gtest in the tests) once per kind of target (cmake/PrecompiledHeaders.cmake)" ON)
# libFuzzer binaries of tests/fuzz (preset `fuzz`, docs/reliability.md); the corpus replay tests exist without it.
option(ROTORSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(ROTORSIM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ROTORSIM_FUZZ=ON needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                      "use `cmake --preset fuzz` (clang-14, apt packages clang-14 libclang-rt-14-dev)")
endif()
# Coverage for libFuzzer and the sanitizers, on the code that reads outside bytes only (tests/fuzz).
set(ROTORSIM_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

include(GNUInstallDirs)
# Installed executables find the installed librotorsim next to them (prefix/bin -> prefix/lib).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/PrecompiledHeaders.cmake)

# The engine: one library target per module (src/CMakeLists.txt, graph in cmake/module_graph.txt) and
# the umbrella target rotorsim (rotorsim::rotorsim) that links them all.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/rotorsim/version.hpp @ONLY)

add_subdirectory(src)
if(ROTORSIM_FUZZ)  # the configuration loader's fuzz target links this library: instrument it
  target_compile_options(rotorsim_config PRIVATE ${ROTORSIM_FUZZ_FLAGS})
endif()
add_subdirectory(apps)
if(ROTORSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
