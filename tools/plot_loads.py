#!/usr/bin/env python3
"""Plots `rotorsim loads` output (docs/loads_cli.md), the paper's Figs 10-15 for one case: blade 0's flap bending
at r/R 0.144 and 0.57, chord (lag) bending at 0.144 and 0.45, torsion at 0.40 and the vibratory root flap moment
(harmonics k = m N_b at 0.144) over one revolution, every fuselage setting of the case in each panel.
Usage: plot_loads.py OUT.png TITLE LABEL=loads_<case>_<fuselage>.csv [LABEL=...]   (numpy + matplotlib)."""
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

PANELS = [
    ("flap_N_m", 0.144, "Fig. 10: flap bending, r/R = 0.144"),
    ("flap_N_m", 0.57, "Fig. 11: flap bending, r/R = 0.57"),
    ("lag_N_m", 0.144, "Fig. 12: chord bending, r/R = 0.144"),
    ("lag_N_m", 0.45, "Fig. 13: chord bending, r/R = 0.45"),
    ("torsion_N_m", 0.40, "Fig. 14: torsion, r/R = 0.40"),
    ("flap_vibratory_N_m", 0.144, "Fig. 15: vibratory flap (k = m N_b), r/R = 0.144"),
]


def main(argv):
    if len(argv) < 4 or any("=" not in a for a in argv[3:]):
        sys.exit(__doc__)
    png, title = argv[1], argv[2]
    runs = [a.split("=", 1) for a in argv[3:]]
    fig, axes = plt.subplots(3, 2, sharex=True, figsize=(11, 10))
    for label, csv in runs:
        d = np.genfromtxt(csv, delimiter=",", names=True)
        for ax, (column, station, name) in zip(axes.flat, PANELS):
            m = np.isclose(d["r_over_R"], station, atol=1e-4)
            order = np.argsort(d["psi_deg"][m])
            ax.plot(d["psi_deg"][m][order], d[column][m][order] / 1000.0, label=f"fuselage {label}")
            ax.set_title(name, fontsize=10)
    for ax in axes.flat:
        ax.set_ylabel("kN m")
        ax.grid(True, alpha=0.3)
        ax.set_xlim(0, 360)
        ax.set_xticks(range(0, 361, 90))
    for ax in axes[-1]:
        ax.set_xlabel("azimuth psi (deg, 0 downstream)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"rotorsim loads, blade 0 over one revolution: {title}")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main(sys.argv)
