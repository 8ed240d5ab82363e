# Aircraft module tests: the rigid body of paper eqs 39-47 against Euler's equations solved in full, the
# conservation laws of a torque-free body, closed-form gravity and kinematics, a rotation-matrix integration;
# the ISA atmosphere against the standard's table.
rotorsim_gtest(aircraft_rigid_body_tests LABEL validation SOURCES test_rigid_body.cpp test_atmosphere.cpp)
rotorsim_gtest(aircraft_tail_rotor_tests LABEL validation SOURCES test_tail_rotor.cpp)
rotorsim_gtest(aircraft_empennage_tests LABEL validation SOURCES test_empennage.cpp)
