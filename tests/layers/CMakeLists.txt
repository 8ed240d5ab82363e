# The layers hold by construction: every #include of every module against cmake/module_graph.txt, and
# a check that the checker itself fails on reversed includes (scratch trees).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.includes_follow_the_module_graph
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME layers.checker_fails_on_a_reversed_include
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_layers.py)
set_tests_properties(layers.includes_follow_the_module_graph layers.checker_fails_on_a_reversed_include
                     PROPERTIES LABELS unit TIMEOUT 60)
