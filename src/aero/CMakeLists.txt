# Module 'aero' (rotorsim_aero): aerofoil tables and Leishman-Beddoes unsteady aerodynamics.
target_link_libraries(rotorsim_aero PRIVATE fmt::fmt)

# The batched L-B kernel holds more live vectors than the 16 registers and spills heavily; a
# register-pressure-aware first scheduling pass and live-range shrinkage cut the spills (AVX2 full
# 128 -> 113 ns/element on the Zen 1 project machine, measured when added; the SSE2 path lost ~4 ns).
# Scheduling and register allocation only: no reassociation, no contraction, so every result bit is
# unchanged (test_lb_batch checks it against lb_step). GCC options (the project's compiler); other
# compilers build the file with the defaults.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(lb_batch.cpp PROPERTIES
    COMPILE_OPTIONS "-fschedule-insns;-fsched-pressure;--param=sched-pressure-algorithm=2;-flive-range-shrinkage;-fno-tree-pre")
endif()
