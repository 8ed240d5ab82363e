# A scenario asking for 1e12 s of simulated time (issue 18, unbounded work): refused unless --allow-long.
scenario:
  description: "1e12 s: refused (docs/errors.md)"
  duration_s: 1.0e12
  controls: relative_to_initial
  events:
    - {time_s: 0.5, collective_pct: 5.0}
