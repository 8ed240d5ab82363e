# A lateral-stick doublet for the demonstration rigid body (executive.model: demo_rigid_body):
# +10 % right for 0.2 s, -10 % for 0.2 s, back to centre; collective stays at the hover value.
scenario:
  description: lateral doublet, 10 % of travel, 0.2 s pulses from t = 0.3 s
  duration_s: 2.0
  controls: relative_to_initial      # values are added to the model's initial (trim) controls
  events:
    - {time_s: 0.3, lateral_pct: 10.0}
    - {time_s: 0.5, lateral_pct: -10.0}
    - {time_s: 0.7, lateral_pct: 0.0}
