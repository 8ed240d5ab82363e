# A collective step in hover: +2 % of collective travel from t = 0.5 s, held; 4 s in all (the heave response).
description: collective step +2 % in hover from t = 0.5 s
config: ../bo105.yaml
speed_kt: 0
duration_s: 4.0
switches: {states: 33}
controls:
  collective: [[0.5, 0.0], [0.5, 2.0]]
