# Module 'aero': every .cpp in this directory belongs to the rotorsim library.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(rotorsim PRIVATE ${sources})

# The batched L-B kernel (one step_block holds a few hundred live vectors in 16 registers) spills
# heavily; a register-pressure-aware first scheduling pass and live-range shrinkage cut the spills
# (AVX2 Full 128 -> 113 ns/element on the Zen 1 bench machine, portable 173 -> 177). Scheduling and register allocation
# only: no reassociation, no contraction, so every result bit is unchanged (test_lb_batch checks it
# against lb_step). The source property must be set in the directory of the target.
# GCC options (the project's compiler); other compilers build the file with the defaults.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lb_batch.cpp TARGET_DIRECTORY rotorsim PROPERTIES
    COMPILE_OPTIONS "-fschedule-insns;-fsched-pressure;--param=sched-pressure-algorithm=2;-flive-range-shrinkage;-fno-tree-pre")
endif()
