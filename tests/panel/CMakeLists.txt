# Panel-method tests: kernels, mesh loading/checks, operator, ROBIN geometry, config and CLI (unit);
# exact flows and the paper's ROBIN case (validation).
rotorsim_gtest(panel_unit_tests LABEL unit
  SOURCES test_kernel.cpp test_mesh.cpp test_operator.cpp test_robin.cpp test_fuselage_mesh_config.cpp
          test_panel_cli.cpp)
add_dependencies(panel_unit_tests rotorsim_cli)
rotorsim_gtest(panel_validation_tests LABEL validation TIMEOUT 600
  SOURCES test_sphere.cpp test_spheroid.cpp test_robin_case.cpp)
# Sign conventions (wake-skew side, wake downwash, body rotation) against hand computations and closed
# forms (issue 13).
rotorsim_gtest(panel_sign_tests LABEL validation TIMEOUT 300 SOURCES test_sign_conventions.cpp)
