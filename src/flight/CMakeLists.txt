# Module 'flight' (rotorsim_flight): the aircraft as the executive's FrameModel (the adapter around
# aircraft_step) and its build-and-trim from the configuration for `rotorsim run`.
target_link_libraries(rotorsim_flight PRIVATE fmt::fmt)
