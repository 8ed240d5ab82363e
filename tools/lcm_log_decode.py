#!/usr/bin/env python3
"""Decode an lcm-logger log of a rotorsim session: channel summary, state messages to CSV, plots.

Usage: /usr/bin/python3 tools/lcm_log_decode.py session.lcmlog [--csv state.csv] [--plot state.png]
                                               [--types build/release/lcmtypes/python]
Reads the LCM log format directly (no `lcm` Python package needed) and decodes the messages with the
Python types lcm-gen wrote into <build>/lcmtypes/python. Channel names default to config/bo105.yaml's.
"""
import argparse
import glob
import os
import struct
import sys

MAGIC = 0xEDA1DA01
HERE = os.path.dirname(os.path.abspath(__file__))


def find_types(explicit):
    candidates = [explicit] if explicit else []
    candidates += [os.path.join(HERE, "..", "build", "release", "lcmtypes", "python")]
    candidates += sorted(glob.glob(os.path.join(HERE, "..", "build", "*", "lcmtypes", "python")))
    for c in candidates:
        if c and os.path.isdir(os.path.join(c, "rotorsim_lcm")):
            return c
    sys.exit("lcm_log_decode: no generated Python types found (build rotorsim first, or give --types DIR)")


def events(path):
    """Yields (eventnum, timestamp_us, channel, data) from an LCM log file; stops with a message on truncation."""
    with open(path, "rb") as f:
        blob = f.read()
    pos = 0
    while pos < len(blob):
        if len(blob) - pos < 28:
            sys.exit(f"{path}: truncated event header at byte {pos}")
        magic, num, ts, clen, dlen = struct.unpack_from(">IqqII", blob, pos)
        if magic != MAGIC:
            sys.exit(f"{path}: expected the LCM event magic at byte {pos}, got {magic:#x} (not an lcm-logger file?)")
        pos += 28
        if len(blob) - pos < clen + dlen:
            sys.exit(f"{path}: truncated event {num} at byte {pos - 28}")
        channel = blob[pos:pos + clen].decode("utf-8", "replace")
        data = blob[pos + clen:pos + clen + dlen]
        pos += clen + dlen
        yield num, ts, channel, data


STATE_COLUMNS = ["frame", "time_s", "u_m_s", "v_m_s", "w_m_s", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad",
                 "psi_rad", "north_m", "east_m", "down_m", "collective_pct", "longitudinal_pct", "lateral_pct",
                 "pedal_pct", "controls_sequence", "main_rotor_thrust_N", "input_stale", "held"]


def state_row(s):
    return ([s.frame, s.time_s] + list(s.velocity_body_m_s) + list(s.rates_body_rad_s) + list(s.euler_rad) +
            list(s.position_earth_m) + list(s.controls_pct) + [s.controls_sequence, s.main_rotor_thrust_N,
                                                                 s.input_stale, s.held])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("log", help="lcm-logger file (lcm-logger --lcm-url=URL -f FILE)")
    ap.add_argument("--csv", help="write the state messages as CSV (columns of traj.csv, SI units)")
    ap.add_argument("--plot", help="write a PNG of the state messages (needs matplotlib)")
    ap.add_argument("--types", help="directory holding the generated rotorsim_lcm Python package")
    ap.add_argument("--state-channel", default="ROTORSIM_STATE")
    ap.add_argument("--applied-channel", default="ROTORSIM_APPLIED")
    ap.add_argument("--stats-channel", default="ROTORSIM_EXEC_STATS")
    a = ap.parse_args()
    sys.path.insert(0, find_types(a.types))
    from rotorsim_lcm import rotorsim_controls_t, rotorsim_exec_stats_t, rotorsim_state_t

    counts, undecodable, rows, applied, last_stats = {}, {}, [], 0, None
    for _, _, ch, data in events(a.log):
        counts[ch] = counts.get(ch, 0) + 1
        try:
            if ch == a.state_channel:
                rows.append(state_row(rotorsim_state_t.decode(data)))
            elif ch == a.applied_channel:
                rotorsim_controls_t.decode(data)
                applied += 1
            elif ch == a.stats_channel:
                last_stats = rotorsim_exec_stats_t.decode(data)
        except ValueError:
            undecodable[ch] = undecodable.get(ch, 0) + 1
    print(f"{a.log}: {sum(counts.values())} events")
    for ch in sorted(counts):
        bad = f", {undecodable[ch]} undecodable" if ch in undecodable else ""
        print(f"  {ch:<24} {counts[ch]:>8}{bad}")
    print(f"  state messages {len(rows)}, applied inputs {applied}")
    if last_stats is not None:
        s = last_stats
        print(f"  last stats at frame {s.frame}: compute p99 {s.compute_p99_s * 1e6:.1f} us, lateness p99 "
              f"{s.lateness_p99_s * 1e6:.1f} us max {s.lateness_max_s * 1e6:.1f} us, overruns {s.overruns}, "
              f"time ratio {s.time_ratio:.4f}, pacing ratio {s.pacing_ratio:.4f}, malformed {s.inputs_malformed}")
    if (a.csv or a.plot) and not rows:
        sys.exit(f"{a.log}: no messages on {a.state_channel} to write")
    if a.csv:
        with open(a.csv, "w") as f:
            f.write(",".join(STATE_COLUMNS) + "\n")
            for r in rows:
                f.write(",".join(repr(float(x)) if isinstance(x, float) else str(x) for x in r) + "\n")
        print(f"wrote {a.csv}")
    if a.plot:
        import numpy as np
        sys.path.insert(0, HERE)
        import plot_traj
        arr = np.array(rows, dtype=float)
        data = np.core.records.fromarrays(arr.T, names=",".join(STATE_COLUMNS))
        plot_traj.plot(data, a.plot, a.log)


if __name__ == "__main__":
    main()
