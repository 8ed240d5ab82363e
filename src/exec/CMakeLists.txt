# Module 'exec' (rotorsim_exec): fixed-step frame scheduler, clocks, LCM bridge, record and replay.
target_link_libraries(rotorsim_exec PRIVATE fmt::fmt lcmtypes)
