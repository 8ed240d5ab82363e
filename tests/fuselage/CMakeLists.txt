# Fuselage loads (fuselage/fuselage_loads.hpp): the Helisim polynomials by hand, dynamic-pressure scaling,
# continuity through the blend, the large-angle limits, sideways flight.
rotorsim_gtest(fuselage_loads_tests LABEL validation SOURCES test_fuselage_loads.cpp)
