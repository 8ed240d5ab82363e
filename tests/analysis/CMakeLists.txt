# Analysis module tests (src/analysis): the wind-tunnel conventions (unit), the march to a periodic state and
# the trim (validation: closed forms, second evaluations).
rotorsim_gtest(analysis_wind_tunnel_tests LABEL unit SOURCES test_wind_tunnel.cpp TIMEOUT 60)
rotorsim_gtest(analysis_march_tests LABEL validation SOURCES test_rotor_march.cpp TIMEOUT 120)
rotorsim_gtest(analysis_trim_tests LABEL validation SOURCES test_rotor_trim.cpp TIMEOUT 300)
rotorsim_gtest(analysis_aircraft_trim_tests LABEL validation SOURCES test_aircraft_trim.cpp TIMEOUT 300)
