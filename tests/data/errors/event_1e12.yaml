# A scenario whose event comes at 1e12 s (issue 18, unbounded work): refused unless --allow-long.
scenario:
  description: "an event at 1e12 s: refused (docs/errors.md)"
  controls: relative_to_initial
  events:
    - {time_s: 1.0e12, collective_pct: 5.0}
