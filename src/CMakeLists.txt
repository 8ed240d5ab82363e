# Each module directory adds its sources to the one `rotorsim` library (see the top-level CMakeLists).
foreach(module config blade aero inflow panel exec)
  add_subdirectory(${module})
endforeach()
