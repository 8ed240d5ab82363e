#!/usr/bin/env python3
"""Plots a `rotorsim trim --sweep-mu ... --out F.csv` sweep (docs/trim_cli.md): the paper's Fig. 9 quantities
against the advance ratio mu = V / (Omega R) (top axis: the airspeed in kt): main-rotor power, collective theta0,
longitudinal and lateral cyclic theta1s, theta1c, tail-rotor collective, pitch and roll attitude, one line per
value of the CSV's `fuselage` column (solid: with the fuselage interaction, dashed: `off`).
Usage: plot_trim.py IN.csv OUT.png   (numpy + matplotlib)."""
import csv
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

PANELS = [
    ("power_kW", "main-rotor power (kW)"),
    ("theta0_deg", "collective theta0 (deg, 0.75 R)"),
    ("theta1s_deg", "longitudinal cyclic theta1s (deg)"),
    ("theta1c_deg", "lateral cyclic theta1c (deg)"),
    ("theta0_tr_deg", "tail-rotor collective (deg)"),
    ("pitch_deg", "pitch attitude Theta (deg, nose up +)"),
    ("roll_deg", "roll attitude Phi (deg, starboard down +)"),
]


def main(csv_path, png):
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_trim.py: {csv_path}: no rows")
    groups = {}
    for r in rows:
        groups.setdefault(r["fuselage"], []).append(r)
    fig, axes = plt.subplots(4, 2, figsize=(11, 12), sharex=True)
    axes = axes.ravel()
    kt_per_mu = None
    for name, g in groups.items():
        mu = np.array([float(r["mu"]) for r in g])
        kt = np.array([float(r["speed_kt"]) for r in g])
        if kt_per_mu is None and mu.max() > 0:
            kt_per_mu = kt.max() / mu.max()
        style = "--" if name == "off" else "-"
        label = "fuselage interaction off" if name == "off" else f"fuselage interaction {name}"
        for ax, (col, ylabel) in zip(axes, PANELS):
            ax.plot(mu, [float(r[col]) for r in g], style, marker="o", ms=3, label=label)
            ax.set_ylabel(ylabel, fontsize=9)
            ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].axis("off")
    for ax in axes[-3:-1]:
        ax.set_xlabel("advance ratio mu = V / (Omega R)")
    if kt_per_mu:
        top = axes[0].secondary_xaxis("top", functions=(lambda m: m * kt_per_mu, lambda v: v / kt_per_mu))
        top.set_xlabel("airspeed (kt)")
    fig.suptitle("rotorsim trim: trimmed level flight (cf. the paper's Fig. 9)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
