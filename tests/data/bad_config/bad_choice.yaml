# Malformed copy of config/bo105.yaml for tests/cli (bad choice); made by tools/make_bad_configs.py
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
  rotation: sideways            # Bo105 main rotor; advancing blade on the starboard side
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

controls:                          # pilot input in % of travel maps linearly onto blade angles
  collective:                      # span [P] (the paper's theta_0^R = 19.6 deg, text of its Fig. 9), offset [E]; travel [C]
    at_0_pct_deg: 0.0
    at_100_pct_deg: 19.6
    travel_m: 0.2286
  # Cyclic senses (rotor/rotor_controls.hpp: theta = theta0 + theta1c cos psi + theta1s sin psi, psi from aft in the
  # direction of rotation, counterclockwise from above: 90 deg = starboard): flapping peaks about 90 deg after the
  # pitch, so forward stick needs theta1s < 0 and right stick theta1c < 0 (reversed before 2026-12-17: docs/trim_cli.md).
  # [P] = the reference paper (shared/reference/paper.md). The cyclic spans are its theta_1s^R = 15.5 and theta_1c^R =
  # 10 deg, centred [E] on the trims of docs/trim_cli.md; until 2026-12-17 they were estimates of 22 and 14 deg, which
  # made the per-% control derivatives about twice the identified ones (docs/derivs_cli.md).
  longitudinal_cyclic:             # span [P], centred [E]; theta_1s, forward stick (100 %) = nose-down cyclic; travel [C]
    at_0_pct_deg: 7.75
    at_100_pct_deg: -7.75
    travel_m: 0.3078
  lateral_cyclic:                  # span [P], centred [E]; theta_1c, right stick (100 %) = roll-right cyclic; travel [C]
    at_0_pct_deg: 5.0
    at_100_pct_deg: -5.0
    travel_m: 0.2197
  pedal:                           # [E] tail-rotor collective, right pedal (100 %); travel [C]
    at_0_pct_deg: -8.0
    at_100_pct_deg: 22.0
    travel_m: 0.1102

blade:                             # [E] ESTIMATE: Bo105-like elastic blade; no public Bo105 mass/stiffness tables were
  # found. Built and justified in docs/validation/blade.md; identical to config/blades/bo105.yaml. Its rotating
  # frequencies at 44.4 rad/s: flap 1.115, 2.86, 5.18, 8.14 /rev; lag 0.703 /rev; torsion 3.71 /rev (targets
  # 1.12, 4th near 8, 0.70, 3.6 /rev, themselves unverified); I_beta 231.8 kg m^2, Lock number 5.07 [H].
  radius_m: 4.91                   # [H][C] must equal main_rotor.radius_m
  root_offset_m: 0.37              # [E] 0.075 R: clamped at the hub's blade-holder flange; hub inboard rigid
  omega_rad_s: 44.4                # [H] must equal main_rotor.omega_rad_s
  root:
    flap: clamped                  # hingeless: cantilever at root_offset_m
    lag: clamped
    torsion_spring_N_m_per_rad: 2.0e4   # [E] pitch-control stiffness in series with the blade
  stations:                        # [E] rows: hub flange | end of the root fittings ("neck", soft in lag) at 0.144 R
    # | end of the root transition | start of the tip balance mass | tip
    r_m:                [0.37,   0.707,  1.0,    4.5,    4.91]
    mass_kg_per_m:      [12.0,   12.0,   5.42,   5.42,   9.0]     # [E] gives I_beta 231.8 kg m^2 [H]
    flap_EI_N_m2:       [1.5e4,  1.5e4,  8.0e3,  8.0e3,  8.0e3]   # [E] root sets 1.12/rev, blade the 4th flap ~8/rev
    lag_EI_N_m2:        [5.5e4,  5.5e4,  3.0e5,  3.0e5,  3.0e5]   # [E] soft-in-plane neck: 0.70/rev
    torsion_GJ_N_m2:    [1.2e4,  1.2e4,  6.0e3,  6.0e3,  6.0e3]   # [E] with the control spring: 3.6/rev
    polar_inertia_kg_m: [0.054,  0.054,  0.027,  0.027,  0.036]   # [E] m k^2, k ~ 0.26 chord about the 1/4-chord axis
    cg_offset_m:        [0.0,    0.0,    0.0,    0.0,    0.0]     # [E] c.g. on the elastic axis
    pretwist_deg:       [5.40,   4.85,   4.37,  -1.50,  -2.00]    # [C] -8 deg linear over R, zero at 0.75 R

executive:                         # real-time executive (src/exec); rates must divide the frame rate
  frame_period_s: 0.002            # design card: fixed 2 ms frame (500 Hz)
  state_rate_Hz: 100.0             # design card: state publication at 100 Hz
  blade_loads_rate_Hz: 10.0        # [E] lower rate for blade loads (issue 7 asks for "a lower rate")
  stats_rate_Hz: 2.0               # issue 7: statistics at 1-10 Hz
  trajectory_rate_Hz: 100.0        # rows of --out traj.csv
  lcm_url: "udpm://239.255.76.67:7667?ttl=0"   # LCM's default group/port; ttl=0 keeps traffic on this host
  channels:
    state: ROTORSIM_STATE
    controls: ROTORSIM_CONTROLS
    applied_controls: ROTORSIM_APPLIED   # inputs as latched, with their frame: what --replay reproduces
    blade_loads: ROTORSIM_BLADE_LOADS
    stats: ROTORSIM_EXEC_STATS
  lcm_queue_capacity: 2000         # LCM 1.3 default is 30 messages per subscription (reference note 2.1)
  input_timeout_s: 1.0             # [E] injector silent this long: last input held, warning published
  overrun:
    policy: catch_up               # catch_up | skip | abort
    max_catch_up_debt_s: 0.02      # [E] 10 frames; the VM timer hiccups reach 4.5 ms (reference note 5)
    abort_consecutive: 250         # abort policy only: 0.5 s of consecutive overruns
    abort_overrun_s: 0.1           # abort policy only: one overrun of 50 frames
  model: bo105                     # what `rotorsim run` flies: bo105 (this aircraft, trimmed) | demo_rigid_body | demo_spring_mass (the executive's test models)
  demo_rigid_body:                 # [E] demonstration values (executive tests), no aircraft data: mass and inertia from `mass:`
    thrust_per_pct_N: 400.0        # [E] hover at 53.9 % collective with mass_kg and gravity above
    roll_moment_per_pct_N_m: 100.0 # [E] 10 % lateral stick -> 0.7 rad/s^2 roll acceleration
    pitch_moment_per_pct_N_m: 200.0  # [E]
    yaw_moment_per_pct_N_m: 100.0  # [E]
  demo_spring_mass:                # [E] demonstration values
    natural_frequency_Hz: 1.0
    damping_ratio: 0.2
    acceleration_per_pct_m_s2: 0.1

rotor_model:                       # the assembled rotor's discretisation (src/rotor; every key optional)
  n_elements: 20                   # per blade (the paper's 20)
  element_spacing: equal_annuli    # equal_annuli | equal_width
  modes_per_dof: {flap: 6, lag: 6, torsion: 6}   # the paper's 6 per DOF
  damping_ratio: {flap: 0.01, lag: 0.01, torsion: 0.01}   # [E] structural, fraction of critical (no public Bo105 figure)
  dt_s: 0.002                      # the rotor's step for trims and `rotorsim rotor` (`rotorsim run` uses executive.frame_period_s)
  # steps_per_frame: 2            # the rotor's own steps per frame, 1..16; absent = what the wake needs (2 for 96 states, else 1)
  long_step_threshold_deg: 5.5     # rotor steps of more azimuth take the long-step scheme (quasi-static fast modes + implicit wake coupling): the explicit one is bounded to 5.75 deg, diverges at 6 (docs/rotor.md); 2 ms = 5.09 deg here
  tension_from_loads: true         # the loads' radial tension (centrifugal on the deflected blade, Coriolis of the elastic rates) on the flap and lag modes (docs/rotor.md "The tension of the loads")
  inflow_forcing_extrapolated: true  # the lift that drives the wake extrapolated to mid-frame, L_n + (L_n - L_n-1)/2: the lift-wake loop second order in the step (docs/rotor.md "The lift extrapolated to mid-frame")
  inflow_forcing_extrapolated_max_radial_index: 5  # only the wake states (r, j) with j <= 5 take it; the faster ones keep the held lift (all of them extrapolated, 62 and 96 states diverge at 2 ms)
  root_inertia_points: 4           # inertia-only points between the blade root and root_cutout_m (0..50; 0 = their mass in no load): eq 80 from eR

inflow:                            # Peters–He dynamic wake + Zhao–Prasad wake distortion (src/inflow, paper §2.4)
  states: 62                       # paper: 62 states in most results = (M, P) = (8, 10) (peters_he_inflow.md §3); or give max_harmonic + max_power
  wake_distortion: on              # on | off (off = the paper's "(nwd)" runs)
  curvature_gain:                  # K_Re of paper eq. 16 -- ASSUMPTION: the paper's value is not public
    schedule_airspeed_kt: [0.0, 20.0, 40.0, 160.0]   # [E] J-GenHel H60_constants.jl KRsched (UH-60), not a Bo105 value
    schedule_k_re: [1.5, 1.5, 0.0, 0.0]              # [E] J-GenHel: 1.5 to 20 kt, linear to 0 at 40 kt, 0 above
  time_constants:                  # paper eq. 19 in units of 1/Omega -- ASSUMPTION: Zhao's tau_X, tau_S, tau_R are not public
    skew_coefficient: 0.6790635     # [E] tau_X = 32/(15 pi V), J-GenHel GenHel.jl (its authors flag this law "a bit off")
    spacing_coefficient: 0.6790635  # [E] tau_S = 32/(15 pi V_T): no public source at all; taken equal to the curvature lag
    curvature_coefficient: 0.6790635  # [E] tau_R = 32/(15 pi V_T), J-GenHel GenHel.jl
  curvature_denominator_min: 0.001 # floor of lambda_m + lambda_f in eqs 17-18, as J-GenHel (counted when hit)
  skew_refresh_tolerance: 0.005    # [E] refactor L(X) when X moved more than this (rotorsim choice: the 4/rev ripple of X at mu = 0.2 without distortion is ~2e-3; 0.005 shifts skew-coupling gains by <= 0.5 %/X)
  mass_flow_floor: 1.0e-6          # floor of V_T and V, as AeroDyn v14 (counted when hit)

fuselage_mesh:                     # source-panel fuselage model (src/panel, paper §2.3 eqs 8-12)
  mesh: ../meshes/bo105_fuselage.obj   # relative to this file; [E] the ROBIN shape scaled to a Bo105 (see meshes/README.md)
  scale: 1.0                       # the mesh is already in metres
  rotation_deg: {x: 0.0, y: 0.0, z: 0.0}      # the mesh is already in body axes (x fwd, y stbd, z down)
  translation_m: {x: 0.0, y: 0.0, z: 0.0}     # origin at the CG, hub at main_rotor.hub_position_m
  method: direct                   # paper eq. 8 (no solve); neumann = full no-penetration solve; off = no fuselage interaction
  warp_split_threshold: 0.02       # rotorsim choice: quads warped more than 2 % of their size become two triangles
  evaluation_grid:                 # rotor-plane operator grid (hub axes)
    n_radial: 20                   # midpoints of equal annuli from root_cutout_m to the tip
    n_azimuth: 72                  # 5 deg, about one 2 ms frame of azimuth (5.1 deg)
    n_skew: 19                     # wake-skew table 0..90 deg in 5 deg steps

aero:                              # blade section aerodynamics (src/aero, Leishman-Beddoes; paper section 2.4.3)
  blade_airfoil_file: airfoils/naca23012_lb.yaml  # NACA 23012 = the Bo105 blade section [C]; table and L-B set are ESTIMATES (tools/make_airfoil_table.py)
  lb_mode: full                    # full | attached_only | quasi_steady
  shed_wake_lag: false             # rotorsim choice: Peters-He carries the shed wake, so the L-B shed-wake lags stay off (counted once; docs/rotor.md "Decisions")
