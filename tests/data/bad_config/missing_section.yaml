# Malformed copy of config/bo105.yaml for tests/cli (missing section); made by tools/make_bad_configs.py
# rotorsim aircraft configuration: a Bo105-like hingeless-rotor helicopter (the embedded default).
# SI units; every key carries its unit (_m, _kg, _deg, _rad_s ...). Angles in degrees only where the
# key says _deg. Body axes at the CG: x forward, y starboard, z down.
# Sources (see ../shared/reference/): [H] bo105_helisim.yaml = Padfield's Helisim Bo105 set from the public
# Toucan code (medium confidence); [C] NASA CR-3144 (Heffley 1979) via bo105.yaml (medium);
# [E] = an ESTIMATE made for rotorsim where no public figure was found (the comment says what it rests on).
schema_version: 1
name: bo105

environment:
  altitude_m: 0.0                  # sea level, ISA
  isa_temperature_offset_K: 0.0
  gravity_m_s2: 9.80665            # standard gravity

mass:                              # [H] Padfield Helisim Bo105 (CR-3144 nominal: 2096 kg, 1803/4892/4428/0)
  mass_kg: 2200.0
  Ixx_kg_m2: 1433.0
  Iyy_kg_m2: 4973.0
  Izz_kg_m2: 4099.0
  Ixz_kg_m2: 660.0

main_rotor:
  n_blades: 4                      # [H][C]
  radius_m: 4.91                   # [H][C]
  chord_m: 0.27                    # [H][C]
  omega_rad_s: 44.4                # [H]; CR-3144: 424 rpm = 44.40 rad/s
  root_cutout_m: 1.08              # [E] 0.22 R, the root cut-out of the 40 % Bo105 model rotor family (HART), scaled
  linear_twist_deg: -8.0           # [C] linear, tip minus root; [H] -0.14 rad
  precone_deg: 2.5                 # [E] 2.5 deg, the precone quoted for the Bo105/HART rotor in the literature; not in the references
  shaft_tilt_forward_deg: 3.0      # [H][C]
  hub_position_m: {x: -0.0163, y: 0.0, z: -1.48}   # [H] from the CG; sign of x not checked against the book
  rotation: counterclockwise_from_above            # Bo105 main rotor; advancing blade on the starboard side
  lift_slope_per_rad: 6.113        # [H] NACA 23012 section lift slope used by Helisim (Lock number 5.087)

tail_rotor:
  n_blades: 2                      # [H][C] teetering
  radius_m: 0.95                   # [H][C]
  chord_m: 0.18                    # [C]; consistent with [H] solidity 0.12 = 2*0.18/(pi*0.95)
  omega_rad_s: 233.1               # [H] 5.25 x main rotor speed (CR-3144 gives 5.24)
  linear_twist_deg: 0.0            # [C]
  delta3_deg: 45.0                 # [H]
  lift_slope_per_rad: 5.7          # [H]
  profile_drag_delta0: 0.008       # [H] Cd = delta0 + delta2 CT^2 form
  profile_drag_delta2: 9.5         # [H]
  hub_position_m: {x: -6.0163, y: -0.3175, z: -1.72}   # [H] x, z; [C] butt line -12.5 in (port side) for y
  thrust_axis_body: {x: 0.0, y: 1.0, z: 0.0}          # pushes the tail to starboard against the main-rotor torque

horizontal_stabiliser:             # [H] early version of the Toucan code
  area_m2: 0.803                   # [H] (CR-3144: 0.809)
  lift_slope_per_rad: 3.262        # [H]
  incidence_deg: 4.0               # [H] 0.0698 rad as coded (a later version has -0.0698: sign unverified)
  position_m: {x: -4.5763, y: 0.0, z: -0.5}   # [H]

vertical_fin:
  area_m2: 0.805                   # [H]
  lift_slope_per_rad: 2.704        # [H]
  incidence_deg: -4.65             # [H] -0.08116 rad
  position_m: {x: -5.4323, y: 0.0, z: -1.0}   # [H]

fuselage_polynomials:              # [H] Padfield App. 4B: F = c0 + c1 a + c2 a^2 + c3 a^3 at 30.48 m/s, a in rad
  reference_speed_m_s: 30.48       # 100 ft/s; forces scale with dynamic pressure
  X_N_vs_alpha_rad: [-580.6, -454.0, 6.2, 4648.9]       # eq 4B.6
  Y_N_vs_beta_rad: [-6.9, -2399.0, -1.7, 12.7]          # eq 4B.7
  Z_N_vs_alpha_rad: [-51.1, -1202.0, 1515.7, -604.2]    # eq 4B.8 (the remainder from [H])
  M_N_m_vs_alpha_rad: [-1191.8, 12752.0, 8201.3, -5796.7]
  N_N_m_vs_beta_rad: [0.0, -10028.0]

fuselage_wake:                     # the main-rotor wake on the fuselage loads (aircraft/fuselage_wake.hpp): the hover download
  enabled: true
  edge_half_width_m: 0.25          # [E] the wake column's edge as a shear layer (the empennage's value)
  # [E] eight stations along the stand-in body (meshes/bo105_fuselage.obj, 1.07 m wide, x -5.6..+3.0 m): each at its
  # slice's centre line and mid-height, weighted by the slice's plan area in m^2 (7.0 m^2 in all; weights normalise).
  points:
    - {position_m: {x: 2.43, y: 0.0, z: -0.07}, weight: 1.06}
    - {position_m: {x: 1.36, y: 0.0, z: -0.23}, weight: 1.15}
    - {position_m: {x: 0.29, y: 0.0, z: -0.26}, weight: 1.15}
    - {position_m: {x: -0.78, y: 0.0, z: -0.26}, weight: 1.15}
    - {position_m: {x: -1.85, y: 0.0, z: -0.18}, weight: 1.03}
    - {position_m: {x: -2.92, y: 0.0, z: -0.18}, weight: 0.75}
    - {position_m: {x: -3.99, y: 0.0, z: -0.23}, weight: 0.48}
    - {position_m: {x: -5.06, y: 0.0, z: -0.26}, weight: 0.28}

