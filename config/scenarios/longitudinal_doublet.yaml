# A longitudinal cyclic doublet at 80 kt: +-2 % of travel, 0.5 s each way, from t = 0.5 s; 4 s in all.
# Small (2 % ~ 0.3 deg of theta1s) so the response stays near the linear range the derivatives describe.
description: longitudinal doublet +-2 % at 80 kt, 0.5 s pulses from t = 0.5 s
config: ../bo105.yaml
speed_kt: 80
duration_s: 4.0
switches: {states: 33}
controls:
  longitudinal: [[0.5, 0.0], [0.5, 2.0], [1.0, 2.0], [1.0, -2.0], [1.5, -2.0], [1.5, 0.0]]
