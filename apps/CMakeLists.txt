# rotorsim: the CLI. Each subcommand lives in apps/rotorsim/cmd_<name>.cpp and registers itself.
file(GLOB rotorsim_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotorsim/*.cpp)
add_executable(rotorsim_cli ${rotorsim_cli_sources})
set_target_properties(rotorsim_cli PROPERTIES OUTPUT_NAME rotorsim
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(rotorsim_cli PRIVATE rotorsim CLI11::CLI11 fmt::fmt yaml-cpp lcmtypes)
target_compile_definitions(rotorsim_cli PRIVATE
  ROTORSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ROTORSIM_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rotorsim")
rotorsim_warnings(rotorsim_cli)
install(TARGETS rotorsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

file(GLOB inject_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotorsim-inject/*.cpp)
if(inject_sources)
  add_executable(rotorsim_inject ${inject_sources})
  set_target_properties(rotorsim_inject PROPERTIES OUTPUT_NAME rotorsim-inject
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_link_libraries(rotorsim_inject PRIVATE rotorsim CLI11::CLI11 fmt::fmt lcmtypes)
  rotorsim_warnings(rotorsim_inject)
  install(TARGETS rotorsim_inject RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
