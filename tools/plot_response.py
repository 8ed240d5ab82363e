#!/usr/bin/env python3
"""Plot the roll and pitch rates of `rotorsim response` variants in one figure (the paper's Fig. 17).

Usage: /usr/bin/python3 tools/plot_response.py [--title T] -o out.png NAME=traj.csv [NAME=traj.csv ...]
Each CSV has `rotorsim fly`'s columns (time_s, p_rad_s, q_rad_s, ...); the rates are shown in deg/s, with the
control columns that move (% of travel) in a third panel. Needs numpy and matplotlib.
"""
import argparse
import math
import sys

import numpy as np

DEG = 180.0 / math.pi
CONTROLS = ["collective_pct", "longitudinal_pct", "lateral_pct", "pedal_pct"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="NAME=file.csv, one per variant")
    ap.add_argument("-o", "--out", required=True, help="PNG to write")
    ap.add_argument("--title", default="control response")
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = []
    for spec in a.runs:
        name, sep, path = spec.partition("=")
        if not sep:
            sys.exit(f"expected NAME=file.csv, got '{spec}'")
        d = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))
        if d.size == 0:
            sys.exit(f"{path}: no rows")
        runs.append((name, d))

    fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for name, d in runs:
        ax[0].plot(d["time_s"], d["p_rad_s"] * DEG, label=name)
        ax[1].plot(d["time_s"], d["q_rad_s"] * DEG, label=name)
    d0 = runs[0][1]
    for c in CONTROLS:
        v = d0[c]
        if np.ptp(v) > 1e-9:
            ax[2].plot(d0["time_s"], v - v[0], label=c.replace("_pct", ""))
    ax[0].set_ylabel("roll rate p, deg/s")
    ax[1].set_ylabel("pitch rate q, deg/s")
    ax[2].set_ylabel("control from trim, % of travel")
    ax[2].set_xlabel("time, s")
    for x in ax:
        x.grid(True, alpha=0.3)
        x.legend(fontsize=8)
    fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
