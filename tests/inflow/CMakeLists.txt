# Inflow module tests: unit (API, bad input, allocation, determinism) and validation (peters_he_inflow.md §9).
rotorsim_gtest(inflow_unit_tests LABEL unit SOURCES test_inflow_unit.cpp TIMEOUT 120)
rotorsim_gtest(inflow_validation_tests LABEL validation SOURCES test_inflow_validation.cpp TIMEOUT 300)
