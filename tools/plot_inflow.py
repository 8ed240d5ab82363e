#!/usr/bin/env python3
"""Plots `rotorsim inflow` output: `disc` = induced inflow over the rotor disc (polar contour of the
r_over_R,psi_deg,lambda_i CSV); `step` = lambda_m and 0.7R inflow after a thrust step (t_s,... CSV).
Usage: plot_inflow.py disc|step IN.csv OUT.png   (numpy + matplotlib; psi = 0 at the tail, drawn at the bottom)."""
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def disc(csv, png):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    r = np.unique(d["r_over_R"])
    psi = np.unique(d["psi_deg"])
    lam = d["lambda_i"].reshape(len(r), len(psi))
    fig, ax = plt.subplots(subplot_kw={"projection": "polar"}, figsize=(6, 5))
    ax.set_theta_zero_location("S")  # psi = 0 over the tail
    cs = ax.contourf(np.radians(psi), r, lam, 30, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="induced inflow lambda_i (over Omega R, positive down)")
    ax.set_title("Peters-He inflow over the disc (psi = 0 at the tail)")
    fig.savefig(png, dpi=120, bbox_inches="tight")


def step(csv, png):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    fig, ax = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    ax[0].plot(d["t_s"], d["lambda_m"])
    ax[0].set_ylabel("lambda_m (over Omega R)")
    for k, lab in [("lambda_07R_psi0", "psi=0"), ("lambda_07R_psi90", "psi=90"), ("lambda_07R_psi180", "psi=180"),
                   ("lambda_07R_psi270", "psi=270")]:
        ax[1].plot(d["t_s"], d[k], label=lab)
    ax[1].set_ylabel("lambda_i at 0.7 R")
    ax[1].set_xlabel("time (s)")
    ax[1].legend()
    ax[0].set_title("Peters-He inflow after a thrust step")
    fig.savefig(png, dpi=120, bbox_inches="tight")


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("disc", "step"):
        sys.stderr.write(__doc__)
        sys.exit(2)
    (disc if sys.argv[1] == "disc" else step)(sys.argv[2], sys.argv[3])
