# Section aerodynamics tests: unit (tables, readers, errors, allocation, determinism, robustness)
# and validation (closed forms, Wagner/Theodorsen, steady limit, step-size convergence, dynamic stall).
rotorsim_gtest(aero_unit_tests LABEL unit SOURCES test_airfoil_table.cpp test_lb_unit.cpp TIMEOUT 120)
rotorsim_gtest(aero_validation_tests LABEL validation SOURCES test_lb_indicial.cpp test_lb_theodorsen.cpp
               test_lb_steady.cpp test_lb_dynamic_stall.cpp TIMEOUT 300)
