# The aircraft flown by the executive (src/flight). unit: the FrameModel adapter (state value, no allocation,
# divergence); validation: `rotorsim run` from the trim (equilibrium, exact replay, divergence dump);
# timing: the aircraft's time ratio in fast mode.
rotorsim_gtest(flight_unit LABEL unit TIMEOUT 120 SOURCES test_aircraft_frame_model.cpp)
rotorsim_gtest(flight_validation LABEL validation TIMEOUT 300 SOURCES test_run_aircraft.cpp LIBS lcmtypes)
rotorsim_gtest(flight_cli LABEL unit TIMEOUT 120 SOURCES test_run_cli.cpp)
add_dependencies(flight_cli rotorsim_cli)
target_compile_definitions(flight_cli PRIVATE ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
rotorsim_gtest(flight_timing LABEL timing TIMEOUT 180 SERIAL SOURCES test_flight_timing.cpp)
