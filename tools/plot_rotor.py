#!/usr/bin/env python3
"""Plots `rotorsim rotor` output (docs/rotor_cli.md):
`loads`  = blade flap, lag and torsion moments vs azimuth over one revolution, per station, with their
           vibratory part (k = m N_b), from the --loads-out CSV (psi_deg,r_over_R,flap_N_m,...);
`inflow` = the time-averaged normal-flow ratios at the --points (lambda_wake, lambda_fuselage,
           lambda_freestream, lambda_total over Omega R, positive down) against the point index, with
           their standard deviation as error bars, from the --inflow-out CSV.
Usage: plot_rotor.py loads|inflow IN.csv OUT.png   (numpy + matplotlib)."""
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def loads(csv, png):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    stations = np.unique(d["r_over_R"])
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(8, 8))
    for q, (name, label) in enumerate([("flap", "flap bending"), ("lag", "lag bending"), ("torsion", "torsion")]):
        for s in stations:
            m = d["r_over_R"] == s
            order = np.argsort(d["psi_deg"][m])
            psi = d["psi_deg"][m][order]
            line, = ax[q].plot(psi, d[name + "_N_m"][m][order], label=f"r/R = {s:.3g}")
            ax[q].plot(psi, d[name + "_vibratory_N_m"][m][order], "--", color=line.get_color())
        ax[q].set_ylabel(f"{label} (N m)")
        ax[q].grid(True, alpha=0.3)
    ax[0].legend(fontsize=8)
    ax[0].set_title("blade 0 over one revolution (dashed: vibratory part, k = m N_b)")
    ax[2].set_xlabel("azimuth psi (deg, 0 downstream)")
    fig.savefig(png, dpi=120, bbox_inches="tight")


def inflow(csv, png):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    d = np.atleast_1d(d)
    i = np.arange(len(d))
    fig, ax = plt.subplots(figsize=(8, 5))
    for name in ["lambda_wake", "lambda_fuselage", "lambda_freestream", "lambda_total"]:
        ax.errorbar(i, d[name], yerr=d[name + "_std"], marker="o", capsize=3, label=name)
    ax.set_xticks(i)
    ax.set_xticklabels([f"{r:.2f}/{p:.0f}" for r, p in zip(d["r_over_R"], d["psi_deg"])], rotation=45, fontsize=8)
    ax.set_xlabel("point (r/R / psi deg)")
    ax.set_ylabel("normal flow over Omega R (down +)")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.savefig(png, dpi=120, bbox_inches="tight")


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("loads", "inflow"):
        sys.exit(__doc__)
    {"loads": loads, "inflow": inflow}[sys.argv[1]](sys.argv[2], sys.argv[3])
