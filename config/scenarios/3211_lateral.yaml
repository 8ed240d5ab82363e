# A lateral 3-2-1-1 at 80 kt: +-2 % of lateral cyclic, pulses of 3, 2, 1, 1 units of 0.3 s from t = 0.5 s
# (0.9, 0.6, 0.3, 0.3 s, alternating sign), the usual identification input; 5 s in all.
description: lateral 3-2-1-1, +-2 %, 0.3 s unit, at 80 kt
config: ../bo105.yaml
speed_kt: 80
duration_s: 5.0
switches: {states: 33}
controls:
  lateral: [[0.5, 0.0], [0.5, 2.0], [1.4, 2.0], [1.4, -2.0], [2.0, -2.0], [2.0, 2.0], [2.3, 2.0], [2.3, -2.0],
            [2.6, -2.0], [2.6, 0.0]]
