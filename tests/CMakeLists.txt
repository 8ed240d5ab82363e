# ctest suite. Labels: unit (fast, per module), validation (physics against independent truth),
# integration (whole CLI processes: flights, fault injection, every documented error; seconds each),
# timing (wall-clock ratios, run serially), soak (long runs). tools/test runs unit + validation + integration.
include(GoogleTest)  # GTest and benchmark are found at the top level (bench/ needs them too)

# Counting allocator and other test helpers, linked into every test executable.
add_library(rotorsim_test_support STATIC support/alloc_counter.cpp)
target_include_directories(rotorsim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(rotorsim_test_support PUBLIC GTest::gtest)
rotorsim_warnings(rotorsim_test_support)

# rotorsim_gtest(<name> LABEL <label> SOURCES <files...> [TIMEOUT s] [SERIAL]):
# one executable; each TEST becomes one ctest entry carrying the label.
function(rotorsim_gtest name)
  cmake_parse_arguments(T "SERIAL" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE rotorsim rotorsim_test_support GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ROTORSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  rotorsim_warnings(${name})
  rotorsim_precompiled_headers(${name} test)
  set(props LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT})
  if(T_SERIAL)
    list(APPEND props RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${name}." PROPERTIES ${props})
endfunction()

# rotorsim_benchmark(<name> SOURCES <files...>): a Google Benchmark executable (not a ctest entry).
function(rotorsim_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE rotorsim rotorsim_test_support benchmark::benchmark lcmtypes ${B_LIBS})
  target_compile_definitions(${name} PRIVATE ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  rotorsim_warnings(${name})
  rotorsim_precompiled_headers(${name} test)
endfunction()

foreach(module layers tools math config blade aero inflow panel rotor fuselage aircraft analysis exec flight cli install fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
