# Strict YAML reading: located messages, ranges, unknown keys, the resolved-values record.
rotorsim_gtest(config_tests LABEL unit SOURCES test_config_node.cpp)
# The rotor-only configuration and its mapping onto RotorOptions, the disc check, the tunnel fuselage.
rotorsim_gtest(config_rotor_tests LABEL unit SOURCES test_rotor_config.cpp)
# The aircraft configuration mapped onto AircraftOptions (the one place config meets the aircraft physics).
rotorsim_gtest(config_aircraft_options_tests LABEL unit SOURCES test_aircraft_options.cpp)
# The panel-build size guard (issue 18, unbounded work): estimate vs hand counts and the measured 6.2 GB build.
rotorsim_gtest(config_build_limits_tests LABEL unit SOURCES test_build_limits.cpp)
# The strict PLY reader against assimp's OBJ reading of the same random meshes; damaged files located.
rotorsim_gtest(config_ply_file_tests LABEL unit SOURCES test_ply_file.cpp)
