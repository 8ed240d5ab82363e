# Analysis module tests (src/analysis): the wind-tunnel conventions (unit), the march to a periodic state and
# the trim (validation: closed forms, second evaluations).
rotorsim_gtest(analysis_wind_tunnel_tests LABEL unit SOURCES test_wind_tunnel.cpp TIMEOUT 60)
rotorsim_gtest(analysis_march_tests LABEL validation SOURCES test_rotor_march.cpp TIMEOUT 120)
rotorsim_gtest(analysis_trim_tests LABEL validation SOURCES test_rotor_trim.cpp TIMEOUT 300)
rotorsim_gtest(analysis_aircraft_trim_tests LABEL validation SOURCES test_aircraft_trim.cpp TIMEOUT 300)
# Issue 15's trim validation list on config/bo105.yaml (33 states, explicit switches): the sweep to mu 0.36, the power
# minimum, hover thrust and downloads, the fuselage-interaction findings, the CR-3144 hover trim.
rotorsim_gtest(analysis_aircraft_trim_validation LABEL validation SOURCES test_aircraft_trim_validation.cpp TIMEOUT 300)
# The stability-and-control-derivative machinery (analysis/derivatives.hpp) against closed forms: a synthetic linear
# load model recovered to 1e-6, the rigid-body and Euler Jacobians by hand and by differences, the primed
# normalisation, the mode names and figures of a system with prescribed eigenvalues, threads, bad input.
rotorsim_gtest(analysis_derivatives_tests LABEL unit SOURCES test_derivatives.cpp TIMEOUT 60)
# The Bo105's derivatives at Table 1's condition (80 kt, 914 m, 33 states): insensitive to halving the steps (2 %), A
# against the aircraft's own accelerations, Table 1 beside ours without and with the fuselage interaction (direct,
# neumann), the issue's interaction bands.
rotorsim_gtest(analysis_derivatives_validation LABEL validation SOURCES test_derivatives_validation.cpp TIMEOUT 300)
# The trim of `rotorsim bench` (the Jacobian re-formed every 10 iterations) against the full Newton at 80 kt on
# config/bo105.yaml: both converge, the bench's in fewer frames, its point a trim by a second, independent march.
rotorsim_gtest(analysis_trim_jacobian_reuse_tests LABEL unit SOURCES test_trim_jacobian_reuse.cpp TIMEOUT 120)
# Derivatives by forced oscillation (analysis/oscillation_derivatives.hpp): the fundamental's fit against closed forms
# (unit), and on the Bo105 at Table 1's condition the in-phase parts at 0.5 rad/s against the quasi-static derivatives
# (a second method, 2 %), the 2 and 4 rad/s values printed and the damping moments' lag.
rotorsim_gtest(analysis_fundamental_fit_tests LABEL unit SOURCES test_fundamental_fit.cpp TIMEOUT 60)
rotorsim_gtest(analysis_oscillation_validation LABEL validation SOURCES test_oscillation_derivatives_validation.cpp TIMEOUT 300)
