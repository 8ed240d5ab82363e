#!/usr/bin/env python3
"""Live text monitor of a running `rotorsim run`: one line per state message (throttled) plus the
executive statistics. Needs the `lcm` Python package (optional: pip install lcm) and the generated types.

Usage: python3 tools/lcm_monitor.py [--lcm udpm://239.255.76.67:7667?ttl=0] [--hz 5] [--types DIR]
"""
import argparse
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from lcm_log_decode import find_types  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lcm", default="udpm://239.255.76.67:7667?ttl=0", help="LCM URL of the simulation")
    ap.add_argument("--hz", type=float, default=5.0, help="lines per second (Hz)")
    ap.add_argument("--types", help="directory holding the generated rotorsim_lcm Python package")
    ap.add_argument("--state-channel", default="ROTORSIM_STATE")
    ap.add_argument("--stats-channel", default="ROTORSIM_EXEC_STATS")
    a = ap.parse_args()
    try:
        import lcm
    except ImportError:
        sys.exit("lcm_monitor: the Python `lcm` package is missing (it is optional: pip install lcm)")
    sys.path.insert(0, find_types(a.types))
    from rotorsim_lcm import rotorsim_exec_stats_t, rotorsim_state_t

    lc = lcm.LCM(a.lcm)
    last = [0.0]

    def on_state(_, data):
        s = rotorsim_state_t.decode(data)
        now = time.monotonic()
        if now - last[0] < 1.0 / a.hz:
            return
        last[0] = now
        deg = [math.degrees(x) for x in s.euler_rad]
        flags = (" STALE-INPUT" if s.input_stale else "") + (" HOLD" if s.held else "")
        print(f"t {s.time_s:9.3f} s  pqr {s.rates_body_rad_s[0]:+7.3f} {s.rates_body_rad_s[1]:+7.3f} "
              f"{s.rates_body_rad_s[2]:+7.3f} rad/s  phi/theta/psi {deg[0]:+7.2f} {deg[1]:+7.2f} {deg[2]:+7.2f} deg  "
              f"uvw {s.velocity_body_m_s[0]:+7.2f} {s.velocity_body_m_s[1]:+7.2f} {s.velocity_body_m_s[2]:+7.2f} m/s  "
              f"ctl {s.controls_pct[0]:5.1f} {s.controls_pct[1]:5.1f} {s.controls_pct[2]:5.1f} {s.controls_pct[3]:5.1f} %"
              f"{flags}", flush=True)

    def on_stats(_, data):
        s = rotorsim_exec_stats_t.decode(data)
        print(f"-- stats frame {s.frame}: compute p99 {s.compute_p99_s * 1e6:.1f} us, lateness p99 "
              f"{s.lateness_p99_s * 1e6:.1f} us max {s.lateness_max_s * 1e6:.1f} us, overruns {s.overruns}, "
              f"pacing {s.pacing_ratio:.4f}, inputs {s.inputs_received} (malformed {s.inputs_malformed})", flush=True)

    lc.subscribe(a.state_channel, on_state)
    lc.subscribe(a.stats_channel, on_stats)
    print(f"monitoring {a.state_channel} and {a.stats_channel} on {a.lcm} (Ctrl-C to stop)", flush=True)
    try:
        while True:
            lc.handle_timeout(500)
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
