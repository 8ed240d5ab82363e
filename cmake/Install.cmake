# Installable package: find_package(rotorsim) gives rotorsim::rotorsim (headers + the module libraries
# behind one umbrella target; each module is also there as rotorsim::rotorsim_<module>).
include(CMakePackageConfigHelpers)
set(install_targets rotorsim rotorsim_core rotorsim_math)
foreach(module IN LISTS ROTORSIM_MODULES)
  list(APPEND install_targets rotorsim_${module})
endforeach()
install(TARGETS ${install_targets} EXPORT rotorsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/rotorsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/rotorsim/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotorsim)
install(EXPORT rotorsimTargets NAMESPACE rotorsim::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorsim)
configure_package_config_file(cmake/rotorsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorsim)
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorsim/config)
install(DIRECTORY tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorsim/tools FILES_MATCHING PATTERN "*.py")
# The paper's Table 1 (rotorsim derivs --table1 reads it through shipped_data).
install(FILES tests/data/table1_bo105.csv DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorsim/tests/data)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/meshes)
  install(DIRECTORY meshes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorsim/meshes)
endif()
