# Leishman-Beddoes parameters of the NACA 23012, written by tools/make_airfoil_table.py.
# ESTIMATE: no published Leishman-Beddoes set for the NACA 23012 exists in the sources consulted
# (leishman_beddoes.md section 7). Derived from the estimated table by the OpenFAST default
# procedure (section 3); time constants borrowed from the NACA 0012 of section 4.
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
  cn_alpha_per_rad: [6.31379, 6.3456, 6.44398, 6.61865, 6.88891, 7.29054, 7.89224, 8.84107, 9.54555, 9.54555, 9.54555, 9.54555]   # fit of the polar's cn on -4..6 deg / beta (ESTIMATE)
  alpha0_deg: [-1.21715, -1.21715, -1.21715, -1.21715, -1.21715, -1.21715, -1.21715, -1.21715, -1.21715, -1.21715, -1.21715, -1.21715]   # fit of the polar (ESTIMATE)
  cn1: [1.63973, 1.64795, 1.67338, 1.71853, 1.53531, 1.4209, 1.30827, 1.08478, 0.867048, 0.447565, 0.449429, 0.4528]   # cn where f = 0.7, positive side (OpenFAST default procedure; ESTIMATE)
  cn2: [-1.61554, -1.62364, -1.64868, -1.69314, -1.5148, -1.40768, -1.29881, -1.08017, -0.865906, -0.457107, -0.460873, -0.456529]   # cn where f = 0.7, negative side (mirrored branch; ESTIMATE)
  Tp: [3, 3.86842, 3, 1.7, 1.8, 2, 2.5, 3, 3.3, 4.3, 4.3, 4.3]   # NACA 0012 values (same 12 % thickness; ESTIMATE)
  Tf: [3, 3, 3.25, 3, 2.5, 2.2, 2, 2, 2, 2, 2, 2]   # NACA 0012 values (ESTIMATE)
  Tv: [6, 6, 6, 6, 6, 6, 6, 6, 6, 4, 4, 4]   # NACA 0012 values (ESTIMATE)
  Tvl: [3.3, 4.31579, 4.35, 7, 9, 9, 9, 9, 9, 9, 9, 9]   # NACA 0012 values (ESTIMATE)
  eta: [0.965, 0.965, 0.965, 0.965, 0.96, 0.96, 0.96, 0.96, 0.955, 0.955, 0.955, 0.955]   # NACA 0012 values (ESTIMATE)
  K0: [0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991, 0.000587991]   # least-squares moment-arm fit (ESTIMATE)
  K1: [0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883, 0.00868883]   # least-squares fit (ESTIMATE)
  K2: [0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163, 0.0117163]   # least-squares fit (ESTIMATE)
