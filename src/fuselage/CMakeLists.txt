# Module 'fuselage' (rotorsim_fuselage): the fuselage's own aerodynamic loads (issue 15 item 4).
