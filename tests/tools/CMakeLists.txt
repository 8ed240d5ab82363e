# The mutation files stay applicable: every mutation's old text occurs once in its file (tools/mutate --check, no
# build), and the check itself fails on a stale mutation (a scratch mutation file).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME tools.every_mutation_still_applies
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/mutate --check)
add_test(NAME tools.mutate_check_fails_on_a_stale_mutation
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_mutate_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.every_mutation_still_applies tools.mutate_check_fails_on_a_stale_mutation
                     PROPERTIES LABELS unit TIMEOUT 60)
