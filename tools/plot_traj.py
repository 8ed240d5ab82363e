#!/usr/bin/env python3
"""Plot a `rotorsim run --out traj.csv` trajectory (or the CSV written by lcm_log_decode.py) to a PNG.

Usage: /usr/bin/python3 tools/plot_traj.py traj.csv [-o traj.png]
Needs numpy and matplotlib (Debian's /usr/bin/python3 has both). Units are those of the column names.
"""
import argparse
import sys

import numpy as np


def load(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size == 0:
        sys.exit(f"{path}: no rows")
    return np.atleast_1d(data)


def plot(data, out, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data["time_s"]
    groups = [
        ("body rates, rad/s", ["p_rad_s", "q_rad_s", "r_rad_s"]),
        ("Euler angles, rad", ["phi_rad", "theta_rad", "psi_rad"]),
        ("body velocity, m/s", ["u_m_s", "v_m_s", "w_m_s"]),
        ("earth position, m", ["north_m", "east_m", "down_m"]),
        ("controls applied, % of travel", ["collective_pct", "longitudinal_pct", "lateral_pct", "pedal_pct"]),
    ]
    fig, axes = plt.subplots(len(groups), 1, figsize=(9, 2.2 * len(groups)), sharex=True)
    for ax, (label, cols) in zip(axes, groups):
        for c in cols:
            if c in data.dtype.names:
                ax.plot(t, data[c], label=c)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("simulated time, s")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", help="traj.csv from rotorsim run --out (or lcm_log_decode.py --csv)")
    ap.add_argument("-o", "--output", help="PNG to write (default: the CSV name with .png)")
    a = ap.parse_args()
    out = a.output or (a.csv.rsplit(".", 1)[0] + ".png")
    plot(load(a.csv), out, a.csv)


if __name__ == "__main__":
    main()
