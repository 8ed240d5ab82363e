# Math-layer unit tests: every test_*.cpp here joins one executable (label unit).
file(GLOB math_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
rotorsim_gtest(math_tests LABEL unit SOURCES ${math_tests})
