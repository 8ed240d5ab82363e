# Precompiled headers: the third-party and standard headers every file of a kind parses (Eigen; gtest in the
# tests) are parsed once per kind and reused by every target of that kind. A cold release build went from
# 16.0 to 14.1 min on 2 cores with them (docs/reliability.md, "CI time"). Project headers stay out, so
# editing one never rebuilds the precompiled header. ROTORSIM_PRECOMPILED_HEADERS=OFF builds without.
#
# Not for the CLI (apps/): its cost is CLI11 2.1's code (validators, formatter: about 7 s of -O3 per file that
# includes it), which a precompiled header does not save, and forcing CLI11 into its other files made them
# slower (measured: 343 -> 435 CPU s for apps/).
#
# rotorsim_precompiled_headers(<target> <kind>): kind is library (the module libraries) or test (the ctest and
# benchmark executables). A header is valid only for the flags it was built with (-fPIC for libraries, -fPIE for
# executables, -Wpedantic's predefined macros; CMake adds -Winvalid-pch, so under ROTORSIM_WERROR a mismatch is a
# build error, never a silent fallback). So each kind has its own, built by a small anchor target of that kind
# that links only the third-party libraries (the targets reusing it wait for nothing else).
set(ROTORSIM_PCH_STD <algorithm> <array> <cmath> <cstddef> <cstdint> <functional> <limits> <memory> <optional>
    <sstream> <string> <string_view> <utility> <vector>)
set(ROTORSIM_PCH_library <Eigen/Dense> ${ROTORSIM_PCH_STD})
set(ROTORSIM_PCH_test <gtest/gtest.h> <Eigen/Dense> <fstream> ${ROTORSIM_PCH_STD})

function(rotorsim_pch_anchor kind)
  set(anchor rotorsim_pch_${kind})
  set(source ${PROJECT_BINARY_DIR}/pch/${kind}_anchor.cpp)
  file(WRITE ${source} "// Builds the precompiled header of kind ${kind} (cmake/PrecompiledHeaders.cmake).\n")
  if(kind STREQUAL "library")
    add_library(${anchor} OBJECT ${source})
    target_link_libraries(${anchor} PRIVATE Eigen3::Eigen)
  else()
    file(APPEND ${source} "int main() { return 0; }\n")
    add_executable(${anchor} EXCLUDE_FROM_ALL ${source})
    target_link_libraries(${anchor} PRIVATE GTest::gtest Eigen3::Eigen)
  endif()
  target_compile_features(${anchor} PRIVATE cxx_std_20)
  rotorsim_warnings(${anchor})
  target_precompile_headers(${anchor} PRIVATE ${ROTORSIM_PCH_${kind}})
  set_property(GLOBAL PROPERTY ROTORSIM_PCH_ANCHOR_${kind} ${anchor})
endfunction()

function(rotorsim_precompiled_headers target kind)
  if(NOT ROTORSIM_PRECOMPILED_HEADERS)
    return()
  endif()
  if(NOT DEFINED ROTORSIM_PCH_${kind})
    message(FATAL_ERROR "rotorsim_precompiled_headers: unknown kind '${kind}' (library or test)")
  endif()
  get_property(anchor GLOBAL PROPERTY ROTORSIM_PCH_ANCHOR_${kind})
  if(NOT anchor)
    rotorsim_pch_anchor(${kind})
    get_property(anchor GLOBAL PROPERTY ROTORSIM_PCH_ANCHOR_${kind})
  endif()
  target_precompile_headers(${target} REUSE_FROM ${anchor})
endfunction()
