# Aircraft module tests: the rigid body of paper eqs 39-47 against Euler's equations solved in full, the
# conservation laws of a torque-free body, closed-form gravity and kinematics, a rotation-matrix integration.
rotorsim_gtest(aircraft_rigid_body_tests LABEL validation SOURCES test_rigid_body.cpp)
rotorsim_gtest(aircraft_tail_rotor_tests LABEL validation SOURCES test_tail_rotor.cpp)
rotorsim_gtest(aircraft_empennage_tests LABEL validation SOURCES test_empennage.cpp)
rotorsim_gtest(aircraft_step_tests LABEL validation SOURCES test_aircraft_step.cpp TIMEOUT 120)
# The loads held over the RK4 stages against a CVODE reference that re-evaluates the airframe loads at every right
# side and interpolates the rotor's frame loads (docs/aircraft.md "Held loads vs a CVODE reference"); CVODE for this
# test only.
rotorsim_gtest(aircraft_held_loads_cvode_tests LABEL validation SOURCES test_held_loads_cvode.cpp TIMEOUT 300
               LIBS SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
# The blades as a rigid part of the airframe: mass properties in closed form, and the rotor's D'Alembert loads under a
# held acceleration before and after the aircraft takes their rigid share out (aircraft/rotor_rigid_inertia.hpp).
rotorsim_gtest(aircraft_rotor_rigid_inertia_tests LABEL validation SOURCES test_rotor_rigid_inertia.cpp TIMEOUT 120)
# The body accelerations the rotor sees, extrapolated to t_n against the one-frame lag, with a 0.5 ms flight as the
# reference (aircraft_model.hpp stage 2): the hover whirl of the rigid-share correction.
rotorsim_gtest(aircraft_body_acceleration_feed_tests LABEL validation SOURCES test_body_acceleration_feed.cpp TIMEOUT 300)
# The main-rotor wake on the fuselage (aircraft/fuselage_wake.hpp): the vortex cylinder's factor against its ring sum,
# the skewed column's cover, and the hover download against the large-angle table by hand.
rotorsim_gtest(aircraft_fuselage_wake_tests LABEL validation SOURCES test_fuselage_wake.cpp TIMEOUT 120)
