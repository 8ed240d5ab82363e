# Tests that run the rotorsim executable as a user would (exit codes and messages).
rotorsim_gtest(cli_tests LABEL unit SOURCES test_config_cli.cpp)
add_dependencies(cli_tests rotorsim_cli)
target_compile_definitions(cli_tests PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
