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
    deg = 180.0 / np.pi
    # (axis label, [(column, scale, legend)]): rates and attitudes in degrees (as the paper's Fig. 17).
    groups = [
        ("body rates, deg/s", [("p_rad_s", deg, "p"), ("q_rad_s", deg, "q"), ("r_rad_s", deg, "r")]),
        ("Euler angles, deg", [("phi_rad", deg, "phi"), ("theta_rad", deg, "theta"), ("psi_rad", deg, "psi")]),
        ("body velocity, m/s", [("u_m_s", 1, "u"), ("v_m_s", 1, "v"), ("w_m_s", 1, "w")]),
        ("earth position, m", [("north_m", 1, "north"), ("east_m", 1, "east"), ("down_m", 1, "down")]),
        ("controls applied, % of travel", [(c, 1, c) for c in
                                           ["collective_pct", "longitudinal_pct", "lateral_pct", "pedal_pct"]]),
    ]
    names = data.dtype.names
    if "main_rotor_thrust_N" in names and np.any(data["main_rotor_thrust_N"] != 0):
        groups.append(("main rotor: thrust kN, power 10 kW",
                       [("main_rotor_thrust_N", 1e-3, "thrust kN"), ("main_rotor_power_W", 1e-4, "power 10 kW")]))
    fig, axes = plt.subplots(len(groups), 1, figsize=(9, 2.2 * len(groups)), sharex=True)
    for ax, (label, cols) in zip(axes, groups):
        for c, scale, legend in cols:
            if c in names:
                ax.plot(t, data[c] * scale, label=legend)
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
    ap.add_argument("--title", help="figure title (default: the CSV path)")
    a = ap.parse_args()
    out = a.output or (a.csv.rsplit(".", 1)[0] + ".png")
    plot(load(a.csv), out, a.title or a.csv)


if __name__ == "__main__":
    main()
