# Module 'aircraft' (rotorsim_aircraft): the flying helicopter of paper §2.5 around the elastic rotor: rigid body
# (eqs 39-47), atmosphere, and (issue 15) tail rotor, empennage, fuselage loads, controls and the frame step.
