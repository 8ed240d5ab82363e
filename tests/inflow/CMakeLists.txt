# Inflow module tests: unit (API, bad input, allocation, determinism) and validation (peters_he_inflow.md §9;
# the plain second implementation of Peters–He in plain_peters_he.cpp and the hand-derived cases).
rotorsim_gtest(inflow_unit_tests LABEL unit SOURCES test_inflow_unit.cpp TIMEOUT 120)
rotorsim_gtest(inflow_validation_tests LABEL validation SOURCES test_inflow_validation.cpp plain_peters_he.cpp TIMEOUT 300)
rotorsim_gtest(inflow_reference_tests LABEL validation SOURCES test_inflow_plain_reference.cpp test_inflow_curvature_reference.cpp plain_peters_he.cpp TIMEOUT 300)
