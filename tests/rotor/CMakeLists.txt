# Rotor module tests: unit (frames, allocation, determinism) and validation (second methods, closed forms).
# Hub loads and multi-blade coordinates against hand-worked cases.
rotorsim_gtest(rotor_hub_loads_tests LABEL validation SOURCES test_hub_loads.cpp TIMEOUT 60)
# Modal response and elastic rates: unit (layout, bad input, branch continuity, allocation, determinism) and
# validation (closed forms, the matrix exponential, RK4, 20 deg azimuth steps, the rates comparison).
rotorsim_gtest(rotor_modal_unit_tests LABEL unit SOURCES test_modal_unit.cpp TIMEOUT 60)
rotorsim_gtest(rotor_tension_tests LABEL unit SOURCES test_tension_stiffening.cpp TIMEOUT 60)
rotorsim_gtest(rotor_modal_validation_tests LABEL validation SOURCES test_modal_response.cpp test_modal_rates.cpp test_modal_coupling.cpp
  TIMEOUT 120)
rotorsim_gtest(rotor_kinematics_tests LABEL unit SOURCES test_kinematics_unit.cpp)
rotorsim_gtest(rotor_kinematics_validation_tests LABEL validation SOURCES test_kinematics_second_method.cpp)
# Element loads and modal forcing (rotor/section_loads.hpp, modal_forcing.hpp, root_loads.hpp): hand cases,
# closed forms and D'Alembert (validation); the whole stage's allocation, determinism and batch-vs-lb_step (unit).
rotorsim_gtest(rotor_section_loads_tests LABEL validation SOURCES test_section_loads.cpp test_modal_forcing.cpp test_hover_thrust.cpp)
rotorsim_gtest(rotor_section_stage_tests LABEL unit SOURCES test_section_loads_unit.cpp test_flow_angle.cpp)
# The assembled rotor step (rotor/rotor_model.hpp): closed-form hover thrust, momentum theory with Peters-He in the
# loop, the mirrored rotor, elastic blades, and the step's contract (no allocation, bit-identical, state copies).
rotorsim_gtest(rotor_step_tests LABEL validation SOURCES test_rotor_step.cpp TIMEOUT 300)
# The fuselage coupling in the step (identity with the panel operator, the ROBIN up/downwash pattern, the grid
# check) and the multi-blade flap rates that drive the wake distortion.
rotorsim_gtest(rotor_coupling_tests LABEL validation SOURCES test_rotor_fuselage.cpp TIMEOUT 120)
rotorsim_gtest(rotor_controls_tests LABEL unit SOURCES test_rotor_controls.cpp)
# REGRESSION PIN (not truth): 2 s of the elastic Bo105 rotor at mu = 0.2 against the numbers of the unoptimised step
# (tests/data/rotor/bo105_mu02_regression.csv; how to regenerate: the top of the test file). Guards the speed-ups.
rotorsim_gtest(rotor_regression_tests LABEL unit SOURCES test_rotor_regression.cpp TIMEOUT 120)
# The blade-at-once kinematics of the frame path against element_kinematics, bit for bit (unit).
rotorsim_gtest(rotor_kinematics_batch_tests LABEL unit SOURCES test_kinematics_batch.cpp)
# The step's stages 2-4 (written over a blade's elements at once) against the element-by-element formulation, bit for bit.
rotorsim_gtest(rotor_frame_path_tests LABEL unit SOURCES test_rotor_frame_path.cpp)
# Blade moments at any station (rotor/blade_moments.hpp): curvature and force-integration forms against closed forms.
rotorsim_gtest(rotor_blade_moments_tests LABEL validation SOURCES test_blade_moments.cpp TIMEOUT 120)
# Issue 14's step-size items on the assembled elastic rotor (2 ms vs 0.5 ms, 20 deg of azimuth): both FAIL on
# 2026-12-17 and are kept failing (docs/rotor.md); the rows that locate the step-size error are printed.
rotorsim_gtest(rotor_step_size_tests LABEL validation SOURCES test_step_size.cpp TIMEOUT 600)
# eq 79 vs eq 80 on the Bo105 elastic rotor (the issue's item, and its diagnosis); see docs/rotor.md.
# The blade inboard of the cut-out: inertia-only points against closed forms (rotor/root_inertia.hpp).
rotorsim_gtest(rotor_root_inertia_tests LABEL unit SOURCES test_root_inertia.cpp)
rotorsim_gtest(rotor_root_inertia_forcing_tests LABEL validation SOURCES test_root_inertia_modal_forcing.cpp)
rotorsim_gtest(rotor_eq79_eq80_tests LABEL validation SOURCES test_eq79_eq80.cpp TIMEOUT 600)
# The shed wake counted once (collective ramp, L-B lags on/off against the indicial delay) and the hover power split.
rotorsim_gtest(rotor_validation_tests LABEL validation SOURCES test_shed_wake_power.cpp TIMEOUT 600)
