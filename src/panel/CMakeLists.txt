# Module 'panel' (rotorsim_panel): source panels, Hess-Smith influence, the rotor-plane operator.
target_link_libraries(rotorsim_panel PRIVATE fmt::fmt)
