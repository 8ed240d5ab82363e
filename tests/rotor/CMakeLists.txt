# Rotor module tests: unit (frames, allocation, determinism) and validation (second methods, closed forms).
rotorsim_gtest(rotor_hub_loads_tests LABEL validation SOURCES test_hub_loads.cpp TIMEOUT 60)
