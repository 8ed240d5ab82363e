# Module 'blade': every .cpp in this directory belongs to the rotorsim library.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(rotorsim PRIVATE ${sources})
