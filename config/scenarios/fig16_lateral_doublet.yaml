# The near-hover lateral doublet of the paper's section 3.5 (Fig. 16, flown in Fig. 17), for
# `rotorsim run` with executive.model: bo105 trimmed at mu ~ 0.04 (`--speed-kt 17`: 0.04 x 218 m/s = 8.7 m/s).
# What the paper's text gives: control deflections from trim in % of full travel, predominantly lateral
# cyclic, "closely resembles a doublet", near zero over the first second (Fig. 17's rates stay at zero there).
# The figure's curves are not in our copy of the paper (the image is missing), so the size and timing here
# are an ESTIMATE [E]: a symmetric doublet of +-10 % lateral travel (1.4 deg of theta1c with the config's
# 14 deg range), 1 s each way, from t = 1 s, the other controls held at trim; 6 s in all (Fig. 17's span is
# taken to be about this long). Values are added to the trim controls.
scenario:
  description: paper Fig. 16 near-hover lateral doublet [E] +-10 % lateral cyclic, 1 s pulses from t = 1 s
  duration_s: 6.0
  controls: relative_to_initial
  events:
    - {time_s: 1.0, lateral_pct: 10.0}
    - {time_s: 2.0, lateral_pct: -10.0}
    - {time_s: 3.0, lateral_pct: 0.0}
