# Copy of config/blades/bo105.yaml with a blade mass of 1e308 kg/m (docs/errors.md: the modal analysis names the property).
# Bo105-like hingeless blade, stand-alone: the same data as the `blade:` section of ../bo105.yaml.
# ESTIMATE: no public full-scale Bo105 mass/stiffness tables were found; docs/validation/blade.md documents
# every choice. Built from the geometry [C][H] and shaped so the rotating frequencies at 44.4 rad/s meet the
# figures quoted for the Bo105 (1st flap 1.12/rev, 1st lag 0.70/rev, 1st torsion 3.6/rev, 4th flap near
# 8/rev; themselves unverified), with the flapping inertia and Lock number of Padfield's Helisim set [H].
# Result (tests/blade, BladeBo105Validation): flap 1.115, 2.86, 5.18, 8.14 /rev; lag 0.703 /rev;
# torsion 3.71 /rev; I_beta 231.8 kg m^2; Lock number 5.07.
name: bo105_blade_estimate
radius_m: 4.91                     # [H][C]
root_offset_m: 0.37                # [E] 0.075 R: clamped at the hub's blade-holder flange; hub inboard rigid
omega_rad_s: 44.4                  # [H]
root:
  flap: clamped                    # hingeless: cantilever at root_offset_m
  lag: clamped
  torsion_spring_N_m_per_rad: 2.0e4  # [E] pitch-control (pitch link / swashplate) stiffness in series with the blade
stations:
  # rows: hub flange | end of the root fittings ("neck", soft in lag) at 0.144 R, the paper's "effective
  # blade root" | end of the root transition | start of the tip balance mass | tip
  r_m:                [0.37,   0.707,  1.0,    4.5,    4.91]
  mass_kg_per_m: [1.0e308, 1.0e308, 1.0e308, 1.0e308, 1.0e308]     # [E] root fittings; uniform blade; tip weight: I_beta 231.8 [H]
  flap_EI_N_m2:       [1.5e4,  1.5e4,  8.0e3,  8.0e3,  8.0e3]   # [E] root sets 1.12/rev, blade sets the 4th flap ~8/rev
  lag_EI_N_m2:        [5.5e4,  5.5e4,  3.0e5,  3.0e5,  3.0e5]   # [E] soft-in-plane neck: 0.70/rev
  torsion_GJ_N_m2:    [1.2e4,  1.2e4,  6.0e3,  6.0e3,  6.0e3]   # [E] with the control spring: 3.6/rev
  polar_inertia_kg_m: [0.054,  0.054,  0.027,  0.027,  0.036]   # [E] m k^2, k ~ 0.26 chord about the 1/4-chord axis
  cg_offset_m:        [0.0,    0.0,    0.0,    0.0,    0.0]     # [E] c.g. on the elastic axis (the usual design target)
  pretwist_deg:       [5.40,   4.85,   4.37,  -1.50,  -2.00]    # [C] -8 deg linear over R, zero at 0.75 R
