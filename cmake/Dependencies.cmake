# Finds every dependency as the recipe in ../shared/reference/executive_and_deps.md shows (Debian 12).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED
             COMPONENTS kinsol cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(assimp 5.2 REQUIRED)          # Debian's 5.2.5 reports 5.2.4: never ask for 5.2.5
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)

# LCM 1.3 (Debian) ships no CMake package: an imported target by hand (pkg-config would need glib -dev).
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
if(NOT TARGET lcm::lcm)
  add_library(lcm::lcm UNKNOWN IMPORTED)
  set_target_properties(lcm::lcm PROPERTIES
    IMPORTED_LOCATION "${LCM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LCM_INCLUDE_DIR}")
endif()

# rotorsim_lcm_types(<package> <file.lcm>...): lcm-gen C++ headers into the build tree, plus Python
# modules for the tools/ scripts. Generated headers: <build>/lcmtypes/<package>/<type>.hpp.
set(ROTORSIM_LCM_OUT ${CMAKE_BINARY_DIR}/lcmtypes)
function(rotorsim_lcm_types package)
  add_library(lcmtypes INTERFACE)
  target_link_libraries(lcmtypes INTERFACE $<BUILD_INTERFACE:lcm::lcm>)
  if(NOT ARGN)
    return()
  endif()
  set(hpps)
  foreach(f IN LISTS ARGN)
    get_filename_component(type ${f} NAME_WE)
    list(APPEND hpps ${ROTORSIM_LCM_OUT}/${package}/${type}.hpp)
  endforeach()
  add_custom_command(OUTPUT ${hpps}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ROTORSIM_LCM_OUT}/python
    COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${ROTORSIM_LCM_OUT} ${ARGN}
    COMMAND ${LCM_GEN} --python --ppath ${ROTORSIM_LCM_OUT}/python ${ARGN}
    DEPENDS ${ARGN} COMMENT "lcm-gen C++ and Python types (${package})" VERBATIM)
  add_custom_target(lcmtypes_gen DEPENDS ${hpps})
  add_dependencies(lcmtypes lcmtypes_gen)
  target_include_directories(lcmtypes SYSTEM INTERFACE $<BUILD_INTERFACE:${ROTORSIM_LCM_OUT}>)
endfunction()
file(GLOB ROTORSIM_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lcmtypes/*.lcm)
rotorsim_lcm_types(rotorsim_lcm ${ROTORSIM_LCM_FILES})
