# Tests that run the rotorsim executable as a user would (exit codes and messages).
rotorsim_gtest(cli_tests LABEL unit SOURCES test_config_cli.cpp)
add_dependencies(cli_tests rotorsim_cli)
target_compile_definitions(cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim rotor`: a short prescribed run (JSON fields), the --points/--loads-out files, every bad input -> exit 2.
rotorsim_gtest(rotor_cli_tests LABEL unit SOURCES test_rotor_cli.cpp)
add_dependencies(rotor_cli_tests rotorsim_cli)
target_compile_definitions(rotor_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim rotor` validation: the fuselage's effect on the trimmed lateral cyclic (issue 14, fuselage coupling).
rotorsim_gtest(rotor_cli_validation LABEL validation SOURCES test_rotor_cli_validation.cpp)
add_dependencies(rotor_cli_validation rotorsim_cli)
target_compile_definitions(rotor_cli_validation PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim trim` on a fast model (15 states, fuselage off, modes 2,1,1): CSV and JSON, a hover trim balanced by hand,
# the sweep's warm starts, every bad input -> exit 2, unreachable -> 2 with the residuals, divergence -> 3.
rotorsim_gtest(trim_cli_tests LABEL unit SOURCES test_trim_cli.cpp)
add_dependencies(trim_cli_tests rotorsim_cli)
target_compile_definitions(trim_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim fly` on a fast model: columns and units, a schedule step read back, the trimmed start holds, a divergence
# flushed and dumped, bad schedule rows and options -> exit 2 naming file:line / the option.
rotorsim_gtest(fly_cli_tests LABEL unit SOURCES test_fly_cli.cpp TIMEOUT 120)
add_dependencies(fly_cli_tests rotorsim_cli)
target_compile_definitions(fly_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim bench` on a fast model (modes 2,1,1, 0.1-0.2 s flights): the CSV's columns and rows, the ratios' definitions
# from the printed numbers, the generated mesh's panel count, 3 states, the JSON, every bad option -> exit 2.
rotorsim_gtest(bench_cli_tests LABEL unit SOURCES test_bench_cli.cpp TIMEOUT 120)
add_dependencies(bench_cli_tests rotorsim_cli)
target_compile_definitions(bench_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim derivs` on a fast model (15 states, fuselage off, modes 2,1,1): the JSON's derivatives by name, A, B, A8 against
# closed forms of its own trim, the control senses, the modes' times, --threads determinism, the CSV, --table1, bad
# options -> exit 2.
rotorsim_gtest(derivs_cli_tests LABEL unit SOURCES test_derivs_cli.cpp TIMEOUT 120)
add_dependencies(derivs_cli_tests rotorsim_cli)
target_compile_definitions(derivs_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# Issue 17's three time-ratio targets through `rotorsim bench` (label timing, serial, short: 2 s in hover each).
rotorsim_gtest(bench_timing LABEL timing SERIAL SOURCES test_bench_timing.cpp TIMEOUT 300)
add_dependencies(bench_timing rotorsim_cli)
target_compile_definitions(bench_timing PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# Issue 18's numeric-option rule on inflow, aero and rotorsim-inject: nan, inf, empty, trailing text, out of range -> 2.
rotorsim_gtest(numeric_options_tests LABEL unit SOURCES test_numeric_options.cpp TIMEOUT 120)
add_dependencies(numeric_options_tests rotorsim_cli rotorsim_inject)
target_compile_definitions(numeric_options_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")

# `rotorsim response` on a fast model: three variants with fly's header, the schedule read back, variants differ, bad
# scenarios exit 2 naming file:line (docs/response_cli.md).
rotorsim_gtest(response_cli_tests LABEL unit SOURCES test_response_cli.cpp TIMEOUT 120)
add_dependencies(response_cli_tests rotorsim_cli)
target_compile_definitions(response_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim batch` on fast scenarios: response's files byte for byte with 2 and 5 jobs; a bad file, an output-name
# collision and a divergence do not stop the others (summary, exit 2 / 3); bad options -> exit 2 (docs/batch_cli.md).
rotorsim_gtest(batch_cli_tests LABEL unit SOURCES test_batch_cli.cpp TIMEOUT 180)
add_dependencies(batch_cli_tests rotorsim_cli)
target_compile_definitions(batch_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
