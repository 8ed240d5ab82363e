# Fuzz targets (docs/reliability.md, "Fuzzing"): one LLVMFuzzerTestOneInput per reader of outside bytes.
# Every build: fuzz_replay_<target> runs the corpus tests/fuzz/<target>/ (seeds and every crash found)
# once as ctest entry fuzz_corpus.<target> (label unit). With ROTORSIM_FUZZ=ON (clang, preset `fuzz`):
# fuzz_<target> is the libFuzzer binary (tools/sanitize --fuzz runs each for a few seconds).
set(ROTORSIM_FUZZ_TARGETS aircraft_config airfoil_table mesh input_log controls_decoder)

foreach(t ${ROTORSIM_FUZZ_TARGETS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${t}.cpp)
  add_executable(fuzz_replay_${t} ${src} replay_main.cpp)
  target_link_libraries(fuzz_replay_${t} PRIVATE rotorsim lcmtypes)
  target_compile_definitions(fuzz_replay_${t} PRIVATE ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  rotorsim_warnings(fuzz_replay_${t})
  add_test(NAME fuzz_corpus.${t} COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/${t})
  set_tests_properties(fuzz_corpus.${t} PROPERTIES LABELS unit TIMEOUT 120)
  if(ROTORSIM_FUZZ)
    add_executable(fuzz_${t} ${src})
    target_link_libraries(fuzz_${t} PRIVATE rotorsim lcmtypes)
    target_compile_definitions(fuzz_${t} PRIVATE ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    rotorsim_warnings(fuzz_${t})
  endif()
endforeach()

# Writes the binary LCM seeds (run once by hand, see the file); not part of `all`.
add_executable(fuzz_make_lcm_seeds EXCLUDE_FROM_ALL make_lcm_seeds.cpp)
target_link_libraries(fuzz_make_lcm_seeds PRIVATE lcmtypes)
