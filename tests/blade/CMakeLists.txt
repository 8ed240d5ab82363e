# Blade modal analysis tests: unit (shape functions, blade-file parsing, sampling, determinism) and
# validation (closed forms, published tables, a finite-element second method, the Bo105-like targets).
rotorsim_gtest(blade_unit_tests LABEL unit
  SOURCES test_shape_functions.cpp test_blade_config.cpp test_mode_sampling.cpp)
rotorsim_gtest(blade_validation_tests LABEL validation TIMEOUT 120
  SOURCES test_uniform_beam.cpp test_hinged_and_torsion.cpp test_second_method.cpp test_bo105_blade.cpp
          test_blade_integrals.cpp)
# The `rotorsim modes` CLI, run as a child process (kept apart so a CLI build problem elsewhere does not
# hide the library tests above).
rotorsim_gtest(blade_cli_tests LABEL unit SOURCES test_modes_cli.cpp)
add_dependencies(blade_cli_tests rotorsim_cli)
