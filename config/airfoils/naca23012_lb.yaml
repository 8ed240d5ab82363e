# Leishman-Beddoes parameters of the NACA 23012, written by tools/make_airfoil_table.py.
# Regenerate (from the repository root; the only path that writes it): /usr/bin/python3 tools/make_airfoil_table.py --reference-dir ../shared/reference
# ESTIMATE: no published Leishman-Beddoes set for the NACA 23012 exists in the sources consulted
# (leishman_beddoes.md section 7). Derived from the estimated table by the OpenFAST default
# procedure (section 3); time constants borrowed from the NACA 0012 of section 4; K0..K2 from
# AeroBeams.jl NACA23012A (naca23012_params.yaml), the moment law of the table.
airfoil: NACA 23012
table_file: naca23012.csv
indicial:                # shed-wake indicial function; b1, b2, b5 per semichord
  form: compressible
  A1: 0.3   # OpenFAST/L-B default
  A2: 0.7   # OpenFAST/L-B default
  b1: 0.14   # OpenFAST/L-B default
  b2: 0.53   # OpenFAST/L-B default
  A5: 1.0   # pitch-rate moment lag, OpenFAST default
  b5: 5.0   # OpenFAST default
vortex:
  strouhal_shedding: 0.19      # St_sh, OpenFAST default (section 3)
  cp_travel_chord: 0.2         # x_cp bar, OpenFAST default (section 3)
unsteady_cutout_deg: 45.0      # static table beyond this |alpha| (OpenFAST UACutout default)
min_speed_m_s: 1.0             # unsteady terms use at least this speed (V -> 0 guard, not aerodynamics)
by_mach:                       # linear in Mach, held outside the first/last value
  mach: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9]
  cn_alpha_per_rad: [6.30708, 6.33885, 6.43713, 6.61161, 6.88159, 7.28279, 7.88385, 8.83167, 9.5354, 9.5354, 9.5354, 9.5354]   # fit of the polar's cn on -4..6 deg / beta (ESTIMATE)
  alpha0_deg: [-1.24255, -1.24255, -1.24255, -1.24255, -1.24255, -1.24255, -1.24255, -1.24255, -1.24255, -1.24255, -1.24255, -1.24255]   # fit of the polar (ESTIMATE)
  cn1: [1.63782, 1.64604, 1.67147, 1.71662, 1.53369, 1.4174, 1.30665, 1.0832, 0.865295, 0.45323, 0.454031, 0.445651]   # cn where f = 0.7, positive side (OpenFAST default procedure; ESTIMATE)
  cn2: [-1.61201, -1.6201, -1.64512, -1.68955, -1.51142, -1.40441, -1.29678, -1.07816, -0.863603, -0.454302, -0.456103, -0.448947]   # cn where f = 0.7, negative side (mirrored branch; ESTIMATE)
  Tp: [3, 3.86842, 3, 1.7, 1.8, 2, 2.5, 3, 3.3, 4.3, 4.3, 4.3]   # NACA 0012 values (same 12 % thickness; ESTIMATE)
  Tf: [3, 3, 3.25, 3, 2.5, 2.2, 2, 2, 2, 2, 2, 2]   # NACA 0012 values (ESTIMATE)
  Tv: [6, 6, 6, 6, 6, 6, 6, 6, 6, 4, 4, 4]   # NACA 0012 values (ESTIMATE)
  Tvl: [3.3, 4.31579, 4.35, 7, 9, 9, 9, 9, 9, 9, 9, 9]   # NACA 0012 values (ESTIMATE)
  eta: [0.965, 0.965, 0.965, 0.965, 0.96, 0.96, 0.96, 0.96, 0.955, 0.955, 0.955, 0.955]   # NACA 0012 values (ESTIMATE)
  K0: [-0.005, -0.005, -0.005, -0.005, -0.005, -0.005, -0.005, -0.005, -0.005, -0.005, -0.005, -0.005]   # AeroBeams.jl NACA23012A (Glasgow data, M ~ 0.12), the table's moment law (ESTIMATE)
  K1: [-0.17, -0.17, -0.17, -0.17, -0.17, -0.17, -0.17, -0.17, -0.17, -0.17, -0.17, -0.17]   # AeroBeams.jl NACA23012A, held at all Mach (ESTIMATE)
  K2: [0.015, 0.015, 0.015, 0.015, 0.015, 0.015, 0.015, 0.015, 0.015, 0.015, 0.015, 0.015]   # AeroBeams.jl NACA23012A, kappa = 2 assumed (ESTIMATE)
