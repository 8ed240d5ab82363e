# Executive tests. unit: logic with fake clocks and memq://; validation: closed-form demo models,
# determinism and replay (short realtime runs assert only equality), udpm on loopback (serial);
# timing: fast-mode time ratio and a short pacing run; soak: the 20 s realtime pacing run.
rotorsim_gtest(exec_unit LABEL unit TIMEOUT 120
  SOURCES test_lockfree.cpp test_frame_stats.cpp test_scheduler.cpp test_input_latch.cpp test_input_log.cpp
          test_scenario_config.cpp test_control_schedule.cpp test_lcm_memq.cpp test_zero_alloc.cpp test_model_state.cpp
          exec_test_support.cpp
  LIBS lcmtypes)
rotorsim_gtest(exec_validation LABEL validation TIMEOUT 180
  SOURCES test_demo_models.cpp test_determinism.cpp test_bad_input.cpp exec_test_support.cpp
  LIBS lcmtypes)
rotorsim_gtest(exec_udpm LABEL validation TIMEOUT 120 SERIAL
  SOURCES test_udpm.cpp exec_test_support.cpp
  LIBS lcmtypes)
rotorsim_gtest(exec_cli LABEL unit TIMEOUT 120
  SOURCES test_cli.cpp exec_test_support.cpp
  LIBS lcmtypes)
add_dependencies(exec_cli rotorsim_cli rotorsim_inject)
rotorsim_gtest(exec_timing LABEL timing TIMEOUT 120 SERIAL
  SOURCES test_timing.cpp exec_test_support.cpp
  LIBS lcmtypes)
rotorsim_gtest(exec_soak LABEL soak TIMEOUT 120 SERIAL
  SOURCES test_soak.cpp exec_test_support.cpp
  LIBS lcmtypes)
# Fault injection (issue 18 item 5): divergence guard, dead injector, LCM unavailable / lost, flood, stalled
# recorder, replay of another model; in process (memq://, seams), a few seconds of realtime runs, serial.
rotorsim_gtest(exec_faults LABEL integration TIMEOUT 120 SERIAL
  SOURCES test_faults.cpp test_faults_cli.cpp exec_test_support.cpp
  LIBS lcmtypes)
add_dependencies(exec_faults rotorsim_cli)
# Soak of the aircraft (issue 18 item 6): ROTORSIM_SOAK_SECONDS (default 120 s simulated; 3600 the long form).
rotorsim_gtest(exec_soak_aircraft LABEL soak TIMEOUT 900 SERIAL
  SOURCES test_soak_aircraft.cpp exec_test_support.cpp
  LIBS lcmtypes)
