# Google Benchmark executables, one per bench_<module>.cpp, built into <build>/bench/.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  rotorsim_benchmark(${name} SOURCES ${src})
endforeach()
