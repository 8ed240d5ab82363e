#!/usr/bin/env python3
"""Plot a `rotorsim fly --out traj.csv` trajectory to a PNG: body states, controls and rotor outputs.

Usage: /usr/bin/python3 tools/plot_fly.py traj.csv [-o traj.png]
Needs numpy and matplotlib (Debian's /usr/bin/python3 has both). The CSV's angles in rad are shown in deg.
(tools/plot_traj.py reads the same state columns, but not the controls' blade angles and the rotor outputs.)
"""
import argparse
import math
import sys

import numpy as np


def load(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size == 0:
        sys.exit(f"{path}: no rows")
    return np.atleast_1d(data)


DEG = 180.0 / math.pi

# (panel title, [(column, label, scale)])
PANELS = [
    ("body rates, deg/s", [("p_rad_s", "p", DEG), ("q_rad_s", "q", DEG), ("r_rad_s", "r", DEG)]),
    ("Euler angles, deg", [("phi_rad", "phi", DEG), ("theta_rad", "theta", DEG), ("psi_rad", "psi", DEG)]),
    ("body velocity, m/s", [("u_m_s", "u", 1), ("v_m_s", "v", 1), ("w_m_s", "w", 1)]),
    ("earth position, m", [("north_m", "north", 1), ("east_m", "east", 1), ("down_m", "down", 1)]),
    ("controls, % of travel", [("collective_pct", "collective", 1), ("longitudinal_pct", "longitudinal", 1),
                               ("lateral_pct", "lateral", 1), ("pedal_pct", "pedal", 1)]),
    ("blade angles, deg", [("theta0_deg", "theta0", 1), ("theta1s_deg", "theta1s", 1), ("theta1c_deg", "theta1c", 1),
                           ("theta0_tr_deg", "theta0 tail", 1)]),
    ("thrust, kN", [("thrust_N", "main rotor", 1e-3), ("tail_thrust_N", "tail rotor", 1e-3)]),
    ("power, kW", [("power_kW", "main rotor", 1), ("tail_power_kW", "tail rotor", 1)]),
    ("flap (tip), deg", [("beta0_deg", "beta0", 1), ("beta1c_deg", "beta1c", 1), ("beta1s_deg", "beta1s", 1)]),
    ("lag (tip), deg", [("zeta0_deg", "zeta0", 1), ("zeta1c_deg", "zeta1c", 1), ("zeta1s_deg", "zeta1s", 1)]),
]


def plot(data, out, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data["time_s"]
    fig, axes = plt.subplots(5, 2, figsize=(13, 11), sharex=True)
    for ax, (label, cols) in zip(axes.T.flat, PANELS):
        for col, name, scale in cols:
            if col in data.dtype.names:
                ax.plot(t, data[col] * scale, label=name)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("simulated time, s")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", help="traj.csv from rotorsim fly --out")
    ap.add_argument("-o", "--output", help="PNG to write (default: the CSV name with .png)")
    a = ap.parse_args()
    out = a.output or (a.csv.rsplit(".", 1)[0] + ".png")
    plot(load(a.csv), out, a.csv)


if __name__ == "__main__":
    main()
