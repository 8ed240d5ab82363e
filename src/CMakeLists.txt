# One library target per module, linked by the graph in cmake/module_graph.txt (the one place it is
# written; tools/check_layers.py checks the #include lines against the same file). core and math are
# header-only; each other module is a shared library rotorsim_<module> built from src/<module>/*.cpp,
# and src/<module>/CMakeLists.txt adds what the module needs from outside (fmt, yaml-cpp, assimp, LCM).
file(STRINGS ${PROJECT_SOURCE_DIR}/cmake/module_graph.txt graph_lines REGEX "^[a-z_]+:")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/module_graph.txt)

# Below every module: the public headers (include/rotorsim/...) and core's error kinds.
add_library(rotorsim_core INTERFACE)
target_include_directories(rotorsim_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rotorsim_core INTERFACE cxx_std_20)
add_library(rotorsim_math INTERFACE)
target_link_libraries(rotorsim_math INTERFACE rotorsim_core Eigen3::Eigen)

set(ROTORSIM_MODULES)
foreach(line IN LISTS graph_lines)
  string(REGEX MATCH "^([a-z_]+):(.*)$" _ "${line}")
  set(module ${CMAKE_MATCH_1})
  string(STRIP "${CMAKE_MATCH_2}" deps)
  separate_arguments(deps)
  if(module STREQUAL "core" OR module STREQUAL "math" OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module})
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(sources)
    set(scope PUBLIC)
    add_library(rotorsim_${module} SHARED ${sources})
    rotorsim_warnings(rotorsim_${module})
    rotorsim_precompiled_headers(rotorsim_${module} library)
    set_target_properties(rotorsim_${module} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
  else()  # a module of headers only (so far)
    set(scope INTERFACE)
    add_library(rotorsim_${module} INTERFACE)
  endif()
  add_library(rotorsim::${module} ALIAS rotorsim_${module})
  target_link_libraries(rotorsim_${module} ${scope} rotorsim_core)
  foreach(dep IN LISTS deps)
    if(NOT TARGET rotorsim_${dep} AND NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dep} AND NOT dep MATCHES "^(core|math)$")
      continue()  # a planned module (no src/<dep>/ yet)
    endif()
    if(NOT TARGET rotorsim_${dep})
      message(FATAL_ERROR "cmake/module_graph.txt: module '${module}' uses '${dep}', which is not defined above it "
                          "(a module may only use the modules listed before it)")
    endif()
    target_link_libraries(rotorsim_${module} ${scope} rotorsim_${dep})
  endforeach()
  list(APPEND ROTORSIM_MODULES ${module})
  add_subdirectory(${module})
endforeach()
set(ROTORSIM_MODULES ${ROTORSIM_MODULES} PARENT_SCOPE)

# The umbrella every consumer (apps, tests, find_package(rotorsim)) links: all modules.
add_library(rotorsim INTERFACE)
add_library(rotorsim::rotorsim ALIAS rotorsim)
foreach(module IN LISTS ROTORSIM_MODULES)
  target_link_libraries(rotorsim INTERFACE rotorsim_${module})
endforeach()
