# The isolated ROBIN fuselage in a free stream, paper §3.1 (Figs 1-8): `rotorsim panel --case config/cases/robin.yaml`.
# Paper frame (Fig. 1a, taken as the ROBIN axes in metres): X aft from the nose, Y starboard, Z up.
# The panel computation runs in body axes (x forward, y starboard, z down) = the mesh turned 180 deg about y.
# [E] = an ESTIMATE made for rotorsim where no public figure was found.
fuselage_mesh:
  mesh: ../../meshes/robin_900.obj   # the paper's 900 panels (ROBIN axes, lengths in units of R)
  scale: 1.014                     # R = 1.014 m (paper §3.1); ROBIN lengths are in units of R (body length 2R)
  rotation_deg: {x: 0.0, y: 180.0, z: 0.0}    # ROBIN (x aft, z up) -> body (x forward, z down)
  translation_m: {x: 0.0, y: 0.0, z: 0.0}     # body origin at the ROBIN origin (nose at X = 0)
  method: direct                   # the paper's eq. 8; the case runs both methods anyway (see methods)
  warp_split_threshold: 0.02
  evaluation_grid:
    n_radial: 20                   # annulus midpoints from root_m to R
    n_azimuth: 72
    n_skew: 2                      # isolated fuselage: no rotor wake

rotor_plane_case:
  free_stream_m_s: 28.65           # paper §3.1
  fuselage_incidence_deg: -0.5     # paper §3.1, nose down
  tip_path_plane_incidence_deg: -3.0   # paper §3.1; both angles taken against the free stream
  rotor_radius_m: 1.014            # paper §3.1
  hub_position_over_R: {x: 0.696, y: 0.0, z: 0.322}   # [E] ROBIN hub station used in the ROBIN CFD literature; paper Fig. 1: X ~ 0.7 m
  root_m: 0.0                      # the contour grid covers the whole disc
  methods: [direct, neumann]
  line_points: 81                  # per reference line: Y = 0, X = 0 and X = 1.4 m (paper Fig. 1b)
