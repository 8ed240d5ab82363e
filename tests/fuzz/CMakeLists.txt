# Fuzz targets (docs/reliability.md, "Fuzzing"): one LLVMFuzzerTestOneInput per reader of outside bytes.
# Every build: fuzz_replay_<target> runs the corpus tests/fuzz/<target>/ (seeds and every crash found)
# once as ctest entry fuzz_corpus.<target> (label unit).
# With ROTORSIM_FUZZ=ON (clang, preset `fuzz`): fuzz_<target> is the libFuzzer binary. It compiles its
# reader's sources itself, with coverage and the address + undefined sanitizers, and links nothing else of
# rotorsim, so the fuzz build is a dozen files (CI builds it cold in seconds). The configuration loader is
# the exception: it links rotorsim_config, instrumented in this build (top-level CMakeLists.txt), and so the
# physics libraries below it (plain clang -O1), which costs minutes: tools/sanitize --fuzz runs it, CI not.
set(ROTORSIM_FUZZ_TARGETS aircraft_config airfoil_table mesh input_log controls_decoder)

foreach(t ${ROTORSIM_FUZZ_TARGETS})
  add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${t} PRIVATE rotorsim lcmtypes)
  target_compile_definitions(fuzz_replay_${t} PRIVATE ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  rotorsim_warnings(fuzz_replay_${t})
  add_test(NAME fuzz_corpus.${t} COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/${t})
  # Under the sanitizers (asan preset): assimp's own leak on a bad PLY body is suppressed, reason in lsan.supp.
  set_tests_properties(fuzz_corpus.${t} PROPERTIES LABELS unit TIMEOUT 120
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endforeach()

if(ROTORSIM_FUZZ)
  set(src ${CMAKE_SOURCE_DIR}/src)
  # rotorsim_fuzz_target(<t> SOURCES <reader sources> LIBS <third-party libraries>)
  function(rotorsim_fuzz_target t)
    cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(fuzz_${t} fuzz_${t}.cpp ${F_SOURCES})
    target_include_directories(fuzz_${t} PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/include)
    target_link_libraries(fuzz_${t} PRIVATE ${F_LIBS})
    target_compile_definitions(fuzz_${t} PRIVATE ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    target_compile_options(fuzz_${t} PRIVATE ${ROTORSIM_FUZZ_FLAGS})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endfunction()
  rotorsim_fuzz_target(airfoil_table SOURCES ${src}/config/airfoil_csv.cpp ${src}/config/text_file.cpp ${src}/aero/airfoil_table.cpp
                       LIBS fmt::fmt)
  rotorsim_fuzz_target(mesh SOURCES ${src}/config/mesh_file.cpp ${src}/config/ply_file.cpp ${src}/config/text_file.cpp ${src}/panel/mesh.cpp ${src}/panel/panel_geometry.cpp
                       LIBS fmt::fmt assimp::assimp Eigen3::Eigen)
  rotorsim_fuzz_target(input_log SOURCES ${src}/exec/input_log.cpp ${src}/config/text_file.cpp LIBS fmt::fmt lcmtypes)
  rotorsim_fuzz_target(controls_decoder SOURCES ${src}/exec/control_decoder.cpp LIBS lcmtypes)
  rotorsim_fuzz_target(aircraft_config LIBS rotorsim_config)
endif()

# Writes the binary LCM seeds (run once by hand, see the file); not part of `all`.
add_executable(fuzz_make_lcm_seeds EXCLUDE_FROM_ALL make_lcm_seeds.cpp)
target_link_libraries(fuzz_make_lcm_seeds PRIVATE lcmtypes)
