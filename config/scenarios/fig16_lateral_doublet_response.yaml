# The paper's section 3.5 near-hover lateral doublet (Fig. 16), flown with and without fuselage interaction and
# without wake distortion (Fig. 17), for `rotorsim response --scenario` (docs/response_cli.md).
# mu ~ 0.04: 17 kt = 8.75 m/s over Omega R ~ 218 m/s.
# The size and timing are the ESTIMATE [E] of config/scenarios/fig16_lateral_doublet.yaml (the executive's copy):
# the figure's curves are not in our copy of the paper, so +-10 % lateral cyclic, 1 s each way, from t = 1 s, the
# other controls at trim; 6 s in all. Its steps are written here as two points at one time.
description: paper Fig. 16 near-hover lateral doublet [E] +-10 % lateral cyclic, 1 s pulses from t = 1 s
config: ../bo105.yaml
speed_kt: 17
duration_s: 6.0
switches: {states: 33}
controls:
  lateral: [[1.0, 0.0], [1.0, 10.0], [2.0, 10.0], [2.0, -10.0], [3.0, -10.0], [3.0, 0.0]]
