# Leishman-Beddoes parameters of the NACA 0012, written by tools/make_airfoil_table.py.
# Regenerate (from the repository root; the only path that writes it): /usr/bin/python3 tools/make_airfoil_table.py --reference-dir ../shared/reference
# Source: leishman_beddoes.md section 4 (laurapla/BLcode2.0 input_NACA0012.m; M = 0.3 column
# matches L-B 1989 as recalled, not confirmed). Time constants in semichords. Below M = 0.3
# the static C_Nalpha and K0..K2 are the table's (held at M 0.3, see naca0012.csv) [E].
airfoil: NACA 0012
table_file: naca0012.csv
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
  mach: [0.035, 0.072, 0.11, 0.185, 0.215, 0.25, 0.28, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8]
  cn_alpha_per_rad: [6.17999, 6.19228, 6.21391, 6.28469, 6.3241, 6.37876, 6.43355, 6.47442, 6.47442, 6.47442, 6.47442, 6.47442, 6.47442, 6.47442]   # section 4 C_Nalpha (given per deg); below M 0.3 Prandtl-Glauert from M 0.3 [E]
  alpha0_deg: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]   # 0: symmetric section (section 4 offsets dropped)
  cn1: [1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.45, 1.2, 1.05, 0.92, 0.68, 0.5, 0.18]   # section 4 C_N1
  cn2: [-1.45, -1.45, -1.45, -1.45, -1.45, -1.45, -1.45, -1.45, -1.2, -1.05, -0.92, -0.68, -0.5, -0.18]   # -C_N1 (symmetric section)
  Tp: [3, 3.5, 4, 3.5, 2.5, 1.5, 1.2, 1.7, 1.8, 2, 2.5, 3, 3.3, 4.3]   # section 4, semichords
  Tf: [3, 3, 3, 3, 3.5, 3.5, 3.5, 3, 2.5, 2.2, 2, 2, 2, 2]   # section 4, semichords
  Tv: [6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 4]   # section 4, semichords
  Tvl: [3.3, 3.8, 4.5, 4, 4.7, 4.5, 4.5, 7, 9, 9, 9, 9, 9, 9]   # section 4, semichords
  eta: [0.965, 0.965, 0.965, 0.965, 0.965, 0.965, 0.965, 0.965, 0.96, 0.96, 0.96, 0.96, 0.955, 0.955]   # section 4 chord-force recovery
  K0: [0.0025, 0.0025, 0.0025, 0.0025, 0.0025, 0.0025, 0.0025, 0.0025, 0.006, 0.02, 0.038, 0.03, 0.001, -0.01]   # section 4; held at M 0.3 below it [E]
  K1: [-0.135, -0.135, -0.135, -0.135, -0.135, -0.135, -0.135, -0.135, -0.135, -0.125, -0.12, -0.09, -0.13, 0.02]   # section 4; held at M 0.3 below it [E]
  K2: [0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.05, 0.04, 0.04, 0.15, -0.02, -0.01]   # section 4; held at M 0.3 below it [E]
