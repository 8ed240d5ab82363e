# rotorsim rotor configuration: the NASA Langley two-metre model rotor (2MRTS) over the ROBIN body, as an
# isolated rotor in a wind tunnel (`rotorsim rotor --config config/model_rotor_robin.yaml ...`, docs/rotor_cli.md).
# A rotor file: main_rotor, blade, aero, inflow, environment, fuselage_mesh, rotor_model (no tail rotor, no
# mass: config/rotor_config.hpp). SI units; every key carries its unit. Body axes: x forward, y starboard,
# z down; the body origin is the rotor hub.
# Sources (../shared/reference/): [R] robin_reference.yaml and bo105_robin_data.md §4b (2MRTS rotor: R, chord,
# blades, NACA 0012, twist, rpm; medium-high confidence); [P] the paper §3.1 (ROBIN in the Langley tunnel);
# [E] = an ESTIMATE made for rotorsim where no public figure was found (the comment says what it rests on).
#
# The blade structure [E]: no 2MRTS blade mass or stiffness table was found. The blade below is the Bo105
# estimate of config/blades/bo105.yaml (docs/validation/blade.md) scaled to this rotor so that its
# non-dimensional dynamics are kept (the usual Mach/Lock scaling of a model rotor):
#   length scale s = R_model / R_Bo105 = 0.8606 / 4.91 = 0.17527, rotor speed ratio k = 221.27 / 44.4 = 4.9836,
#   chord ratio c = 0.066 / 0.27 = 0.24444 (the model's solidity 0.098 is higher than the Bo105's 0.070);
#   stations r/R unchanged;
#   mass per length x c s = 0.042845 (the Lock number gamma = rho a c R^4 / I_beta kept: I_beta ~ m R^3);
#   EI x (c s) k^2 s^4 = 1.00431e-3 (flap and lag frequencies per rev kept: EI / (m Omega^2 R^4) invariant);
#   polar inertia x (c s) c^2 = 2.56012e-3 (radius of gyration a fixed fraction of the chord, 0.26 c);
#   GJ x 2.56012e-3 k^2 s^2 = 1.95340e-3 and the pitch-control spring x 1.95340e-3 / s = 1.11448e-2
#   (torsion frequency per rev kept).
# The 2MRTS hub is described in the literature as articulated; that is not in the shared references, so the
# blade is kept hingeless (clamped), as the Bo105 blade it is scaled from: an estimate of the model's
# structure, not a description of its hub. Replace `root.flap`/`root.lag` by hinges when data are found.
schema_version: 1
name: model_rotor_robin

environment:
  altitude_m: 0.0                  # [E] Langley 14- by 22-Foot Subsonic Tunnel taken at sea level, ISA
  isa_temperature_offset_K: 0.0    # [E]
  gravity_m_s2: 9.80665            # standard gravity

main_rotor:
  n_blades: 4                      # [R]
  radius_m: 0.8606                 # [R] (0.860552 m in LSDOlab/BladeAD's 2MRTS definition)
  chord_m: 0.066                   # [R]
  omega_rad_s: 221.27284           # [R] 2113 rpm = 221.27284 rad/s (tip speed 190.4 m/s, tip Mach 0.56 at ISA)
  root_cutout_m: 0.1893            # [E] 0.22 R, the Bo105 file's root cut-out ratio (40 % Bo105 model rotor family)
  linear_twist_deg: -8.0           # [R] linear, zero at 0.75 R (the blade table below carries it too)
  precone_deg: 0.0                 # [E] no figure found
  shaft_tilt_forward_deg: 0.0      # [E] shaft normal to the ROBIN waterline; the tunnel sets the shaft angle (--shaft-alpha-deg)
  hub_position_m: {x: 0.0, y: 0.0, z: 0.0}   # the body origin is the hub; the body is placed by fuselage_mesh below
  rotation: counterclockwise_from_above      # [E] as the US rotors the ROBIN tests stand for; not stated in the references
  lift_slope_per_rad: 6.18         # NACA 0012 C_N_alpha at M 0.035 of config/airfoils/naca0012_lb.yaml (Lock number only)

blade:                             # [E] the Bo105 estimate scaled to the model rotor (see the top of the file)
  radius_m: 0.8606                 # must equal main_rotor.radius_m
  root_offset_m: 0.06485           # [E] 0.0754 R, the Bo105 blade's clamp station ratio
  omega_rad_s: 221.27284           # must equal main_rotor.omega_rad_s
  root:
    flap: clamped                  # [E] hingeless (see the top of the file)
    lag: clamped
    torsion_spring_N_m_per_rad: 222.9   # [E] 2.0e4 x 1.11448e-2
  stations:                        # rows at the Bo105 blade's r/R: 0.0754 | 0.1440 | 0.2037 | 0.9165 | 1
    r_m:                [0.06485,    0.12392,    0.17527,    0.78874,    0.8606]
    mass_kg_per_m:      [0.5141,     0.5141,     0.2322,     0.2322,     0.3856]      # [E] Bo105 x 0.042845
    flap_EI_N_m2:       [15.065,     15.065,     8.035,      8.035,      8.035]       # [E] Bo105 x 1.00431e-3
    lag_EI_N_m2:        [55.24,      55.24,      301.29,     301.29,     301.29]      # [E] Bo105 x 1.00431e-3
    torsion_GJ_N_m2:    [23.441,     23.441,     11.720,     11.720,     11.720]      # [E] Bo105 x 1.95340e-3
    polar_inertia_kg_m: [1.3825e-4,  1.3825e-4,  6.9123e-5,  6.9123e-5,  9.2164e-5]  # [E] Bo105 x 2.56012e-3
    cg_offset_m:        [0.0,        0.0,        0.0,        0.0,        0.0]         # [E] c.g. on the elastic axis
    pretwist_deg:       [5.397,      4.848,      4.371,      -1.332,     -2.000]      # [R] -8 deg linear over R, zero at 0.75 R

aero:
  blade_airfoil_file: airfoils/naca0012_lb.yaml   # [R] NACA 0012; table and L-B set as documented in that file
  lb_mode: full                    # full | attached_only | quasi_steady
  shed_wake_lag: false             # as config/bo105.yaml: Peters-He carries the shed wake (docs/rotor.md "Decisions")

inflow:                            # Peters-He + wake distortion; as config/bo105.yaml (paper: 62 states)
  states: 62
  wake_distortion: on
  curvature_gain:                  # [E] J-GenHel's UH-60 schedule, as config/bo105.yaml (no model-rotor value found)
    schedule_airspeed_kt: [0.0, 20.0, 40.0, 160.0]
    schedule_k_re: [1.5, 1.5, 0.0, 0.0]
  time_constants:                  # [E] as config/bo105.yaml
    skew_coefficient: 0.6790635
    spacing_coefficient: 0.6790635
    curvature_coefficient: 0.6790635
  curvature_denominator_min: 0.001
  skew_refresh_tolerance: 0.005
  mass_flow_floor: 1.0e-6

fuselage_mesh:                     # the ROBIN body (src/panel/robin.cpp generator, meshes/README.md)
  mesh: ../meshes/robin_900.obj    # [P] the paper's 900 panels; ROBIN axes (x aft from the nose, z up), units of its length unit
  scale: 1.014                     # [P][E] 1.014 m per ROBIN unit, the paper's §3.1 scale of the Langley ROBIN body (length 2.028 m);
                                   #   the 2MRTS body length itself was not found (robin_reference.yaml)
  rotation_deg: {x: 0.0, y: 180.0, z: 0.0}     # ROBIN (x aft, z up) -> body (x forward, z down)
  # [E] the hub at the ROBIN station (0.696, 0, 0.322) units (panel/robin.hpp kRobinHubEstimate: the station of the
  # ROBIN CFD literature; paper Fig. 1 puts it at X ~ 0.7 m): 0.7057 m aft of the nose, 0.3265 m above the ROBIN
  # axis, 0.126 m above the pylon top (z 0.1975 units). The hub is the body origin, so the mesh moves by
  # +(0.696, 0, 0.322) x 1.014 m after the rotation.
  translation_m: {x: 0.705744, y: 0.0, z: 0.326508}
  method: direct                   # paper eq. 8; neumann = the full no-penetration solve (--fuselage overrides)
  warp_split_threshold: 0.02
  evaluation_grid:                 # the radial stations are the rotor's element centres (rotorsim rotor)
    n_radial: 20
    n_azimuth: 72                  # 5 deg
    n_skew: 19                     # 0..90 deg in 5 deg steps

rotor_model:                       # discretisation (each key optional; defaults 20, equal_annuli, 6/6/6, 0.01, 0.002 s)
  n_elements: 20
  element_spacing: equal_annuli
  modes_per_dof: {flap: 6, lag: 6, torsion: 6}
  damping_ratio: {flap: 0.01, lag: 0.01, torsion: 0.01}   # [E] structural damping, of critical
  dt_s: 0.0004                     # 5.07 deg of azimuth at 2113 rpm, the paper's 5 deg per step (the 2 ms frame would be 25 deg)
