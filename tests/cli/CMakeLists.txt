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
rotorsim_gtest(fly_cli_tests LABEL integration SOURCES test_fly_cli.cpp TIMEOUT 120)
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
# Label validation: each test trims the aircraft and marches every perturbation (2-5 s each).
rotorsim_gtest(derivs_cli_tests LABEL validation SOURCES test_derivs_cli.cpp TIMEOUT 120)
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
rotorsim_gtest(response_cli_tests LABEL integration SOURCES test_response_cli.cpp TIMEOUT 120)
add_dependencies(response_cli_tests rotorsim_cli)
target_compile_definitions(response_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# tools/paper_report.py --quick (issue 16, item 4; label validation: it runs a dozen trims and marches, about 60 s): docs/validation/paper.md's generator on the fast model; the report
# holds its sections and the numbers the CLI printed (derivatives from its JSON, its --table1 counts, trim, response).
rotorsim_gtest(paper_report_tests LABEL validation SOURCES test_paper_report.cpp TIMEOUT 600)
add_dependencies(paper_report_tests rotorsim_cli)
target_compile_definitions(paper_report_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")

# `rotorsim loads` on a fast model (15 states, modes 2,1,1, 10 elements, targets from the weight): the JSON's cases, runs and
# five loads, the CSV files' shapes, the weight's C_T by hand, every bad option -> exit 2 naming it (docs/loads_cli.md).
rotorsim_gtest(loads_cli_tests LABEL unit SOURCES test_loads_cli.cpp TIMEOUT 120)
add_dependencies(loads_cli_tests rotorsim_cli)
target_compile_definitions(loads_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim loads` validation: the 4/rev filter and the blade-sum closed form on hand-built signals, the Bo105's blade sum
# against blade 0's k = 4m harmonics, and the paper's §3.4 claims printed MET / NOT MET (issue 16, "Blade loads").
rotorsim_gtest(loads_validation LABEL validation SOURCES test_loads_validation.cpp TIMEOUT 1200)
add_dependencies(loads_validation rotorsim_cli)
target_compile_definitions(loads_validation PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# Issue 18 items 1-2: every case row of docs/errors.md (command line, exit code, message) run as written; the doc's
# table is the test's table, so the two cannot drift.
rotorsim_gtest(errors_doc_tests LABEL integration SOURCES test_errors_doc.cpp TIMEOUT 300)
add_dependencies(errors_doc_tests rotorsim_cli rotorsim_inject)
# `rotorsim batch` on fast scenarios: response's files byte for byte with 2 and 5 jobs; a bad file, an output-name
# collision and a divergence do not stop the others (summary, exit 2 / 3); bad options -> exit 2 (docs/batch_cli.md).
# Label validation: it trims and flies several aircraft, one-by-one and in the pool (3-5 s each).
rotorsim_gtest(batch_cli_tests LABEL validation SOURCES test_batch_cli.cpp TIMEOUT 180)
add_dependencies(batch_cli_tests rotorsim_cli)
target_compile_definitions(batch_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
