# The installable package works for another project (find_package(rotorsim) -> rotorsim::rotorsim).
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/install_check "${CMAKE_CXX_FLAGS}")
set_tests_properties(install.find_package_consumer PROPERTIES LABELS unit TIMEOUT 300 RUN_SERIAL TRUE)
