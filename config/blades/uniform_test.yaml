# Uniform test blade: the schema example of the blade-modes issue, for `rotorsim modes --blade`.
# Its nonrotating flap frequencies are (βL)² √(EI/(m L⁴)) with (βL)² = 3.5160, 22.0345, 61.6972.
name: uniform_test
radius_m: 4.91            # rotor radius R
root_offset_m: 0.0        # e·R, where the flexible blade starts
omega_rad_s: 44.4         # nominal rotor speed (omega_ratio multiplies it)
root:                     # `clamped` (hingeless) or a hinge with a spring (0 = free hinge)
  flap: clamped           # or {hinge_spring_N_m_per_rad: 113330}
  lag: clamped            # or {hinge_spring_N_m_per_rad: 0}
  torsion_spring_N_m_per_rad: .inf   # pitch-control stiffness (.inf = rigid)
stations:                 # radial tables, linear between rows, r_m from root_offset_m to radius_m
  r_m: [0.0, 4.91]
  mass_kg_per_m: [6.0, 6.0]
  flap_EI_N_m2: [1.0e5, 1.0e5]
  lag_EI_N_m2: [1.0e6, 1.0e6]
  torsion_GJ_N_m2: [1.0e4, 1.0e4]
  polar_inertia_kg_m: [0.03, 0.03]   # mass polar moment per length about the elastic axis
  cg_offset_m: [0.0, 0.0]            # section c.g. ahead of the elastic axis
  pretwist_deg: [0.0, -8.0]
