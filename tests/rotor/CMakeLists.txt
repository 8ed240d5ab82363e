# Rotor module tests: unit (frames, allocation, determinism) and validation (second methods, closed forms).
# Element loads and modal forcing (rotor/section_loads.hpp, modal_forcing.hpp, root_loads.hpp): hand cases,
# closed forms and D'Alembert (validation); the whole stage's allocation, determinism and batch-vs-lb_step (unit).
rotorsim_gtest(rotor_section_loads_tests LABEL validation SOURCES test_section_loads.cpp test_modal_forcing.cpp test_hover_thrust.cpp)
rotorsim_gtest(rotor_section_stage_tests LABEL unit SOURCES test_section_loads_unit.cpp test_flow_angle.cpp)
