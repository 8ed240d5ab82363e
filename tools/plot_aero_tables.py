#!/usr/bin/python3
"""Plots static aerofoil tables (config/airfoils/*.csv): cl, cd, cm against alpha for chosen Mach rows.

Usage: plot_aero_tables.py TABLE.csv --out table.png [--mach 0 0.3 0.6 0.8] [--range -30 30]
Needs numpy and matplotlib.
"""
import argparse
import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table")
    ap.add_argument("--out", required=True)
    ap.add_argument("--mach", type=float, nargs="+", default=[0.0, 0.3, 0.5, 0.7, 0.8])
    ap.add_argument("--range", type=float, nargs=2, default=[-180.0, 180.0], metavar=("LO_DEG", "HI_DEG"))
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    with open(args.table) as fh:
        lines = fh.readlines()
    title = args.title or lines[0].lstrip("# ").split(" aerofoil")[0] + " static table (ESTIMATE)"
    d = np.genfromtxt(io.StringIO("".join(l for l in lines if not l.startswith("#"))), delimiter=",", names=True)
    rows = np.unique(d["mach"])
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for M in args.mach:
        row = rows[np.argmin(np.abs(rows - M))]
        sel = (d["mach"] == row) & (d["alpha_deg"] >= args.range[0]) & (d["alpha_deg"] <= args.range[1])
        for ax, key in zip(axes, ["cl", "cd", "cm"]):
            ax.plot(d["alpha_deg"][sel], d[key][sel], lw=1.1, label=f"M = {row:g}")
    for ax, key in zip(axes, ["lift cl", "drag cd", "moment cm (c/4, nose up)"]):
        ax.set_xlabel("alpha (deg)")
        ax.set_ylabel(key)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
