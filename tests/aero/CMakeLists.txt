# Section aerodynamics tests: unit (tables, readers, errors, allocation, determinism, robustness)
# and validation (closed forms, Wagner/Theodorsen, steady limit, step-size convergence, dynamic stall).
rotorsim_gtest(aero_unit_tests LABEL unit SOURCES test_airfoil_table.cpp test_lb_unit.cpp TIMEOUT 120)
# The batched (structure-of-arrays, SIMD) step against lb_step, element by element.
rotorsim_gtest(aero_batch_tests LABEL unit SOURCES test_lb_batch.cpp TIMEOUT 120)
# The copy contract of LbBatch (a value: copies and moves outlive the original).
rotorsim_gtest(aero_batch_copy_tests LABEL unit SOURCES test_lb_batch_copy.cpp test_lb_alpha_history.cpp TIMEOUT 60)
rotorsim_gtest(aero_validation_tests LABEL validation SOURCES test_lb_indicial.cpp test_lb_theodorsen.cpp
               test_lb_steady.cpp test_lb_dynamic_stall.cpp test_lb_submodels.cpp
               test_lb_pitch_rate.cpp test_lb_theodorsen_total.cpp test_lb_regression.cpp TIMEOUT 300)
# Wall-clock ratios (label timing, serial): batch against one-element step, and against the 2 ms frame.
rotorsim_gtest(aero_timing LABEL timing SERIAL SOURCES test_lb_timing.cpp TIMEOUT 120)
# The shipped aerofoil data against their sources (issue 13): NACA 23012 moment law and moment stall,
# NACA 0012 static-stall Mach trend, the Kirchhoff separation point without the friction drag.
rotorsim_gtest(aero_data_tests LABEL validation SOURCES test_airfoil_data.cpp TIMEOUT 120)
