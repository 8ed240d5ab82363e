# Rotor module tests: unit (frames, allocation, determinism) and validation (second methods, closed forms).
rotorsim_gtest(rotor_kinematics_tests LABEL unit SOURCES test_kinematics_unit.cpp)
rotorsim_gtest(rotor_kinematics_validation_tests LABEL validation SOURCES test_kinematics_second_method.cpp)
