# Module 'blade' (rotorsim_blade): modal analysis of rotating nonuniform blades (flap, lag, torsion).
