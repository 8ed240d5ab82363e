#!/usr/bin/env python3
"""Fan plot of rotating-blade natural frequencies (`rotorsim modes --out` CSV): frequency per nominal rev
against rotor-speed ratio, flap / lag / torsion, with the 1P..8P excitation lines.

usage: plot_fan.py MODES.csv FAN.png
"""
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    csv_path, png_path = argv[1], argv[2]
    data = np.genfromtxt(csv_path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    if data.size == 0:
        sys.stderr.write(f"plot_fan.py: {csv_path} has no rows\n")
        return 2
    data = np.atleast_1d(data)
    styles = {"flap": ("tab:blue", "-"), "lag": ("tab:red", "--"), "torsion": ("tab:green", "-.")}
    fig, ax = plt.subplots(figsize=(7.5, 6.0))
    ratio_max = float(np.max(data["omega_ratio"]))
    x = np.array([0.0, max(ratio_max, 1e-9)])
    for p in range(1, 9):
        ax.plot(x, p * x, color="0.75", lw=0.8, zorder=0)
        ax.annotate(f"{p}P", (x[1], p * x[1]), fontsize=7, color="0.45", xytext=(2, 0), textcoords="offset points")
    for dof, (color, ls) in styles.items():
        sel = data[data["dof"] == dof]
        for mode in np.unique(sel["mode"]):
            m = sel[sel["mode"] == mode]
            order = np.argsort(m["omega_ratio"])
            ax.plot(m["omega_ratio"][order], m["frequency_per_rev"][order], color=color, ls=ls, lw=1.4,
                    label=dof if mode == 1 else None)
    ax.axvline(1.0, color="k", lw=0.6, ls=":")
    ax.set_xlim(0.0, ratio_max * 1.08 if ratio_max > 0 else 1.0)
    ax.set_ylim(0.0, 10.0)
    ax.set_xlabel("rotor speed / nominal rotor speed")
    ax.set_ylabel("natural frequency / nominal rotor speed (per rev)")
    ax.set_title("Blade fan plot (rotorsim modes)")
    ax.legend(loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png_path, dpi=130)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
