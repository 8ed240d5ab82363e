# A collective step for the demonstration models: with demo_spring_mass the response is the
# closed-form step response of executive.demo_spring_mass; with demo_rigid_body a climb.
scenario:
  description: collective step of +5 % of travel at t = 0.5 s
  duration_s: 5.0
  controls: relative_to_initial
  events:
    - {time_s: 0.5, collective_pct: 5.0}
