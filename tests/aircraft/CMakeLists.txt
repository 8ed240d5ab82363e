# Aircraft module tests: the rigid body of paper eqs 39-47 against Euler's equations solved in full, the
# conservation laws of a torque-free body, closed-form gravity and kinematics, a rotation-matrix integration.
rotorsim_gtest(aircraft_rigid_body_tests LABEL validation SOURCES test_rigid_body.cpp)
rotorsim_gtest(aircraft_tail_rotor_tests LABEL validation SOURCES test_tail_rotor.cpp)
rotorsim_gtest(aircraft_empennage_tests LABEL validation SOURCES test_empennage.cpp)
rotorsim_gtest(aircraft_step_tests LABEL validation SOURCES test_aircraft_step.cpp TIMEOUT 120)
