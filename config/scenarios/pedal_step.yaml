# A pedal step at 80 kt: +2 % of pedal travel from t = 0.5 s, held; 4 s in all.
description: pedal step +2 % at 80 kt from t = 0.5 s
config: ../bo105.yaml
speed_kt: 80
duration_s: 4.0
switches: {states: 33}
controls:
  pedal: [[0.5, 0.0], [0.5, 2.0]]
