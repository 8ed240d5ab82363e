# Module 'inflow' (rotorsim_inflow): Peters-He finite-state wake, wake distortion and curvature.
