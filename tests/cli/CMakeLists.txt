# Tests that run the rotorsim executable as a user would (exit codes and messages).
rotorsim_gtest(cli_tests LABEL unit SOURCES test_config_cli.cpp)
add_dependencies(cli_tests rotorsim_cli)
target_compile_definitions(cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
# `rotorsim rotor`: a short prescribed run (JSON fields), the --points/--loads-out files, every bad input -> exit 2.
rotorsim_gtest(rotor_cli_tests LABEL unit SOURCES test_rotor_cli.cpp)
add_dependencies(rotor_cli_tests rotorsim_cli)
target_compile_definitions(rotor_cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
